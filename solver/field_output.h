#pragma once
// Flow fields for ParaView (VTK XML, appended raw binary): per output time a rectilinear grid
// fields/NNNNNN.vtr with the stretched grid's true coordinates (point data: vorticity at the
// cell corners; cell data: u, v, p at the centres and body_mask), and the foil outline
// body/NNNNNN.vtp with h, theta, CT, time as field data; fields.pvd and body.pvd collect them.
#include "body.h"
#include "flow.h"
#include "pvd.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wap {

struct CropBox {
  double x0 = -1e300, x1 = 1e300, y0 = -1e300, y1 = 1e300;
};

// One instant, as plain arrays (what the renderer and the writers need).
struct FieldSnapshot {
  double t = 0.0;
  std::vector<double> x, y;         // point coordinates of the (cropped) grid
  std::vector<float> vorticity;     // at the points, x fastest
  std::vector<float> u, v, p, mask; // at the cells
  std::vector<Vec2> outline;        // body polygon in the lab frame
  double h = 0.0, theta = 0.0, CT = 0.0;
};

FieldSnapshot take_snapshot(const FlowSolver& flow, const Shape* shape, const Pose& pose,
                            const CropBox& crop);

// Writes fields/NNNNNN.vtr and body/NNNNNN.vtp under `dir` (index = their number).
void write_snapshot(const std::filesystem::path& dir, int index, const FieldSnapshot& s);

// A ParaView collection: (time, relative file) pairs, rewritten whole (atomically) each time.
void write_pvd(const std::filesystem::path& file,
               const std::vector<std::pair<double, std::string>>& entries);

} // namespace wap
