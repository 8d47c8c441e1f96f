#pragma once
// What a run needs of a flow solver round one rigid body, so that a run (run.cpp, wap_run.cpp)
// does not care which method computes the flow:
//   cartesian — FlowSolver, the immersed boundary on the stretched Cartesian grid, forces by
//               SurfaceForces (any shape);
//   ogrid     — OGridFlow, the body-fitted grid that moves with an elliptic body.
// The case file chooses ([flow] solver, [simulation] solver); docs/cases.md.
#include "field_output.h"
#include "flow.h"
#include "forces.h"
#include "ogrid_flow.h"

#include <memory>
#include <string>
#include <vector>

namespace wap {

class FoilFlow {
public:
  virtual ~FoilFlow() = default;
  // Advances by dt with the body at `pose` at the new time.
  virtual StepStats step(const Pose& pose) = 0;
  // The last step again with another end pose (the coupling's sub-iterations). Cartesian:
  // restores the state before the step and repeats it (needs `redoable` at construction);
  // O-grid: only the streamfunction is solved again.
  virtual void redo(const Pose& pose) = 0;
  // Force on the body (lab frame) and moment about the pivot, at the current time and `pose`.
  virtual Forces forces(const Pose& pose) const = 0;
  virtual double time() const = 0;
  virtual long long steps() const = 0;
  virtual long long cells() const = 0;
  // The fields in the crop box on a rectilinear grid (the Cartesian grid itself, or a uniform
  // grid of spacing `sample_dx` sampled from the O-grid).
  virtual FieldSnapshot snapshot(const Shape* shape, const Pose& pose,
                                 const CropBox& crop) const = 0;
  virtual void save(std::vector<double>& out) const = 0;
  virtual void load(const std::vector<double>& in) = 0;
  // Pressure-solver iterations so far (multigrid; 0 for direct solves).
  virtual long long pressure_iterations() const = 0;
  // The Cartesian solver underneath, for what only it has (control volume, initial field).
  virtual FlowSolver* cartesian() { return nullptr; }
  // The body-fitted solver underneath (initial vorticity).
  virtual OGridFlow* body_fitted() { return nullptr; }
};

// The immersed-boundary solver; `redoable`: keep a snapshot before every step for redo().
std::unique_ptr<FoilFlow> make_cartesian_flow(Grid grid, FlowParams params, const Shape* shape,
                                              bool redoable);
// The body-fitted solver, starting impulsively round the body at `initial`; snapshots sample
// the flow every `sample_dx`.
std::unique_ptr<FoilFlow> make_ogrid_flow(const OGridSpec& spec, OGridFlowParams params,
                                          const Pose& initial, double sample_dx);

// The flow's lab velocity (absolute) and vorticity at lab point `lab`, `place` being the flow's
// own pose; false (u and w untouched) inside the body or beyond the far field.
bool ogrid_lab_sample(const OGridFlow& flow, const Placement& place, Vec2 lab, Vec2& u, double& w);

// A snapshot of an O-grid flow on a uniform lab-frame grid over `crop` (lab velocity, the
// vorticity, mask 1 inside the body, all at the points; no pressure field: p is empty), with the
// wall's nodes as the outline and the wall's pressure and vorticity at them.
FieldSnapshot ogrid_snapshot(const OGridFlow& flow, const Pose& pose, const CropBox& crop,
                             double dx);

} // namespace wap
