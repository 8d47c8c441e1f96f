# The 2D incompressible flow past a moving body: the immersed boundary on a stretched
# Cartesian grid and the body-fitted O-grid, their Poisson solvers, forces, motion tables,
# field files, and the generic flow case ([flow], [body], [motion]). Knows nothing of waves.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMP)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
add_library(wap_flow STATIC
  body.cpp
  control_volume.cpp
  field_output.cpp
  flow.cpp
  flow_case.cpp
  foil_flow.cpp
  forces.cpp
  grid.cpp
  immersed_boundary.cpp
  motion_path.cpp
  multigrid.cpp
  ogrid.cpp
  ogrid_flow.cpp
  ogrid_poisson.cpp
  poisson.cpp
  vortex.cpp
)
target_include_directories(wap_flow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CHOLMOD_INCLUDE_DIR})
target_include_directories(wap_flow PRIVATE ${FFTW3_INCLUDE_DIR})
target_link_libraries(wap_flow PUBLIC wap_core nlohmann_json::nlohmann_json Eigen3::Eigen
  ${CHOLMOD_LIBRARY} ${FFTW3_LIBRARY})
if(OpenMP_CXX_FOUND)
  target_link_libraries(wap_flow PUBLIC OpenMP::OpenMP_CXX)
else() # serial build (e.g. clang without libomp): the pragmas are ignored
  target_compile_options(wap_flow PUBLIC -Wno-unknown-pragmas)
endif()
# The O-grid's advection loops select between two upwinded face values; GCC turns such
# floating-point selects into branch-free code, and so vectorizes the loops (1.3-1.4x a koren3
# step, docs/performance.md), only where it may assume that no floating-point operation traps.
# No result changes: it allows no reassociation and no contraction (runs were compared bit
# for bit with and without it, eighteenth session). -ffp-contract=off keeps the AVX2 clones of
# the hot loops (simd_dispatch.h) bit for bit with the baseline build: no multiply-add is ever
# fused, whatever the CPU.
set_source_files_properties(ogrid_flow.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-trapping-math;-ffp-contract=off")
set_source_files_properties(ogrid_poisson.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
