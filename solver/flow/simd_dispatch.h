#pragma once

// WAP_SIMD_CLONES on a hot loop's function makes GCC compile it twice, for AVX2 and for the
// baseline x86-64 the build targets (SSE2), and pick one at load time by the CPU it runs on
// (an ifunc). The O-grid's loops vectorize; with AVX2 a vector holds four doubles instead of
// two, and a koren3 step is about 1.25x faster (docs/performance.md, forty-first session).
//
// The results are bit for bit the same on either path: the clones run the same operations in
// the same order, the files that use this are compiled with -ffp-contract=off (AVX2 does not
// bring FMA, and no multiply-add may be fused on any path), and their loops reduce only by
// max, which does not depend on the order. Runs were compared file by file.
//
// The whole file is not compiled with -mavx2: Eigen's alignment would then differ between
// translation units, and the first such build freed memory twice. AVX-512 is not cloned: on
// this project's machines its clone of the same loops ran three times slower.
//
// Elsewhere (clang, other architectures) it is empty and the one baseline build is used.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define WAP_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define WAP_SIMD_CLONES
#endif
