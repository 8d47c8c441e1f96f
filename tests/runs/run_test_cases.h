#pragma once
// What the prescribed-run tests share: a small O-grid case and a scratch directory.
#include <filesystem>
#include <string>
#include <unistd.h>

namespace wap::test {
// The O-grid: a heaving and pitching ellipse, coarse, 0.45 time units (~480 steps).
inline const char* kOGridCase = R"(
name = "resume_ogrid"
[flow]
re = 1000
solver = "ogrid"
[body]
shape = "ellipse"
thickness = 0.12
pivot = 0.25
[ogrid]
around = 48
wall_spacing = 4e-3
growth = 1.1
far_field = 8.0
[motion]
kind = "harmonic"
y_amp = 0.3
y_freq = 0.5
angle_amp = 0.2
angle_freq = 0.5
[time]
t_end = 0.45
cfl = 0.4
u_max = 2.5
[output]
every = 3
average_from = 0.2
checkpoint_every = 70
fields_every = 0.15
)";

// A fresh directory under the temporary directory, named for the test and this process.
inline std::filesystem::path scratch_dir(const std::string& what) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (what + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

} // namespace wap::test
