#pragma once
// Flow fields for ParaView (VTK XML, appended raw binary, Float32): per output time a
// rectilinear grid fields/NNNNNN.vtr and the body outline body/NNNNNN.vtp; fields.pvd and
// body.pvd collect them. Everything is point data, so ParaView's Stream Tracer, Glyph and
// contour filters work without a Cell Data to Point Data step: `velocity` (3 components, the
// lab-frame velocity), `vorticity`, `p` (when the solver has a pressure field), `Q` (the
// Q-criterion, for vortex identification) and `body_mask` (1 inside the body). Names and units
// in docs/render.md.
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
  std::vector<double> x, y;     // point coordinates of the (cropped) grid
  std::vector<float> vorticity; // every array at the points, x fastest
  std::vector<float> u, v;      // velocity components
  std::vector<float> p;         // empty when the solver has no pressure field (the O-grid)
  std::vector<float> mask;      // 1 inside the body, 0 in the fluid
  std::vector<Vec2> outline;    // body polygon, in the same frame as x, y
  // O-grid runs: the wall's state at the outline's points (its wall nodes), written as the
  // body file's point data; empty for the Cartesian solver, which has no wall nodes.
  std::vector<float> wall_pressure;  // relative to its arc-length mean round the wall
  std::vector<float> wall_vorticity; // the fluid's vorticity at the wall
  std::vector<float> wall_arc;       // arc length from the trailing edge, counter-clockwise
  // Foil state for the labels (WAP runs; a generic run's body: y, angle, -CD).
  double h = 0.0, theta = 0.0, CT = 0.0;
  // Generic runs: the body's force and moment coefficients (0 for WAP runs, which have CT).
  double CD = 0.0, CL = 0.0, CM = 0.0;
  // The frame of x, y: true = the lab (inertial) frame; false = the solver's heave-following
  // frame. frame_shift_y is what was added to the solver's y to give these coordinates.
  bool lab_frame = true;
  double frame_shift_y = 0.0;
};

FieldSnapshot take_snapshot(const FlowSolver& flow, const Shape* shape, const Pose& pose,
                            const CropBox& crop);

// A snapshot of a heave-following grid moved to the lab frame: y += h, v += hdot, and the
// pressure loses the frame's fictitious ḧ y (the moving grid's pressure carries it).
void shift_to_lab_frame(FieldSnapshot& s, double h, double hdot, double hddot);

// The Q-criterion at the points, Q = (|Omega|^2 - |S|^2) / 2 = -(u_x^2 + v_y^2)/2 - u_y v_x
// (central differences on the non-uniform grid, one-sided at the edges; 0 inside the body).
std::vector<float> q_criterion(const FieldSnapshot& s);

// Writes fields/NNNNNN.vtr and body/NNNNNN.vtp under `dir` (index = their number).
void write_snapshot(const std::filesystem::path& dir, int index, const FieldSnapshot& s);

// A ParaView collection: (time, relative file) pairs, rewritten whole (atomically) each time.
void write_pvd(const std::filesystem::path& file,
               const std::vector<std::pair<double, std::string>>& entries);

// A run's series of field files: fields/NNNNNN.vtr and body/NNNNNN.vtp under `dir`, listed in
// fields.pvd and body.pvd (both rewritten after every file, so a killed run's collections
// name only complete files).
class FieldSeries {
public:
  // keep = 0: a new series (the old collections are ignored and overwritten); keep > 0: a
  // resumed one that continues after the first `keep` entries of the existing collections.
  FieldSeries(std::filesystem::path dir, std::size_t keep);
  // Writes the snapshot as file number `index` and adds it to both collections.
  void add(int index, const FieldSnapshot& s);

private:
  std::filesystem::path dir_;
  std::vector<std::pair<double, std::string>> fields_, bodies_;
};

} // namespace wap
