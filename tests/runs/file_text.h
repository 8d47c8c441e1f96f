#pragma once
// A file's bytes as a string, for the run tests' byte-for-byte comparisons ("" if missing).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace wap::test {
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
} // namespace wap::test
