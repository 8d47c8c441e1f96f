#pragma once
// A finished (or checkpointed) O-grid run's flow at arbitrary lab-frame points, at full
// resolution: the velocity and vorticity the solver itself holds, not the field files' coarser
// rectilinear sample. Used to start another solver from wap's flow (an OpenFOAM case's initial
// U: scripts/openfoam_start_from_wap.py), so that the two solvers can be compared from one
// common state.
#include "body.h"

#include <filesystem>
#include <string>
#include <vector>

namespace wap {

// How the points are given: in the lab frame, or in the body frame (origin at the pivot, axes
// turning with the body: the same material place of the body whatever its pose, so that another
// solver's grid at a slightly different time still lands outside the body).
enum class PointFrame { lab, body };

struct FlowSample {
  Vec2 point;    // as given
  Vec2 velocity; // lab frame, absolute
  double vorticity = 0.0;
  bool in_flow = true; // false inside the body (velocity: the body's own) or beyond the far
                       // field (velocity: the free stream, vorticity 0)
};

struct RunSamples {
  double time = 0.0;
  Pose pose; // the body's pose at `time`
  std::vector<FlowSample> samples;
};

// The lab-frame points of a CSV file: '#' lines skipped, one header line naming columns x and
// y (any order, other columns ignored), then one row per point. Throws InputError naming the
// file and the line for a missing column, a row that is not numbers, or no rows.
std::vector<Vec2> read_points_csv(const std::filesystem::path& file);

// The flow of the O-grid run in `run_dir` (prescribed motion: case.toml and
// checkpoint/state.bin, as `time.start_from` reads it) at `points`, placed by the run's pose
// when they are in the body frame. Throws InputError when the directory is not such a run.
RunSamples sample_run(const std::filesystem::path& run_dir, const std::vector<Vec2>& points,
                      PointFrame frame = PointFrame::lab);

// x,y,u,v,omega,in_flow with a '#' line naming the run, its time, its pose and the points'
// frame; x, y as given, u, v always lab-frame; full precision (17 digits), written atomically.
void write_samples_csv(const std::filesystem::path& file, const std::string& run_name,
                       const RunSamples& s, PointFrame frame = PointFrame::lab);

} // namespace wap
