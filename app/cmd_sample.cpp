// wap sample RUN --points P.csv --out S.csv: an O-grid run's flow (lab velocity and vorticity)
// at the points of a CSV, from its checkpoint at full resolution. What an OpenFOAM case needs to
// start from wap's flow (scripts/openfoam_start_from_wap.py; docs/validation.md).
#include "commands.h"
#include "flow_samples.h"

#include <iostream>
#include <memory>

namespace wap::cli {

namespace {
struct SampleOptions {
  std::string run, points, out, frame = "lab";
};
} // namespace

Action add_sample(CLI::App& app) {
  auto o = std::make_shared<SampleOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sample", "An O-grid run's flow at given points (lab velocity, vorticity), at full "
                "resolution from its checkpoint");
  cmd->add_option("RUN", o->run,
                  "Run directory of a prescribed-motion O-grid run (case.toml, "
                  "checkpoint/state.bin)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--points", o->points,
                  "CSV of lab-frame points: a header naming columns x and y, '#' lines skipped")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "CSV to write: x,y,u,v,omega,in_flow")->required();
  cmd->add_option("--frame", o->frame,
                  "Frame of the points: lab, or body (origin at the pivot, axes turning with the "
                  "body); u, v are lab-frame either way")
      ->check(CLI::IsMember({"lab", "body"}))
      ->capture_default_str();
  return [o]() {
    const PointFrame frame = o->frame == "body" ? PointFrame::body : PointFrame::lab;
    const RunSamples s = sample_run(o->run, read_points_csv(o->points), frame);
    write_samples_csv(o->out, o->run, s, frame);
    std::size_t outside = 0;
    for (const FlowSample& p : s.samples)
      outside += p.in_flow ? 0 : 1;
    std::cout << "wrote " << o->out << ": " << s.samples.size() << " points at t = " << s.time
              << " (" << outside << " inside the body or beyond the far field)\n";
    return 0;
  };
}

} // namespace wap::cli
