#pragma once
// Reads a run directory's fields (fields.pvd, body.pvd and their .vtr/.vtp files, VTK XML)
// into frames for the renderer.
#include "vorticity_scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace wap::render {

struct FieldEntry {
  double t = 0.0;
  std::filesystem::path field, body; // body may be empty
};

// The entries of RUN/fields.pvd (and the matching body.pvd), in time order. Throws
// std::runtime_error if the run has no fields.
std::vector<FieldEntry> list_fields(const std::filesystem::path& run);

struct LoadedFrame {
  VorticityFrame frame;
  double h = 0.0, theta = 0.0, CT = 0.0;
};
LoadedFrame load_frame(const FieldEntry& entry);

} // namespace wap::render
