#include "checkpoint.h"

#include "atomic_file.h"
#include "error.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wap {

namespace {
void put(std::string& b, const void* p, std::size_t n) {
  b.append(static_cast<const char*>(p), n);
}
} // namespace

void write_checkpoint_file(const std::filesystem::path& file, const CheckpointTag& tag,
                           const std::vector<double>& head, const FoilFlow& flow,
                           std::vector<double>& scratch) {
  flow.save(scratch);
  std::string b;
  b.reserve(tag.size() + 8 * (head.size() + 1 + scratch.size()));
  put(b, tag.data(), tag.size());
  put(b, head.data(), head.size() * sizeof(double));
  const std::uint64_t n = scratch.size();
  put(b, &n, sizeof n);
  put(b, scratch.data(), scratch.size() * sizeof(double));
  std::filesystem::create_directories(file.parent_path());
  write_file_atomic(file, b);
}

bool same_case(const std::filesystem::path& run_dir, const std::string& resolved) {
  std::ifstream in(run_dir / "case.toml", std::ios::binary);
  std::ostringstream was;
  was << in.rdbuf();
  return in && was.str() == resolved;
}

void require_same_case(const std::filesystem::path& run_dir, const std::string& resolved) {
  if (!same_case(run_dir, resolved))
    throw InputError("cannot resume " + run_dir.string() +
                     ": its case.toml differs from this case (or is missing)");
}

CheckpointTag read_checkpoint_tag(const std::filesystem::path& file) {
  CheckpointTag tag{};
  std::ifstream in(file, std::ios::binary);
  in.read(tag.data(), tag.size());
  return in ? tag : CheckpointTag{};
}

std::vector<double> read_checkpoint_file(const std::filesystem::path& file,
                                         const CheckpointTag& tag, std::size_t head_size,
                                         FoilFlow& flow) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError("cannot resume: " + file.string() + " does not exist");
  CheckpointTag found{};
  std::vector<double> head(head_size);
  std::uint64_t n = 0;
  in.read(found.data(), found.size());
  in.read(reinterpret_cast<char*>(head.data()),
          static_cast<std::streamsize>(head_size * sizeof(double)));
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || found != tag || n > (1ULL << 34))
    throw InputError("cannot resume: " + file.string() +
                     " is not a checkpoint of this kind of run");
  std::vector<double> data(n);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(n * sizeof(double)));
  if (!in)
    throw InputError("cannot resume: " + file.string() + " is truncated");
  try {
    flow.load(data);
  } catch (const std::exception& e) { // the solvers name what does not match
    throw InputError("cannot resume: " + file.string() + ": " + e.what());
  }
  return head;
}

} // namespace wap
