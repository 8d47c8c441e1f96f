#pragma once
// One simulation of a case with a prescribed body motion, into a run directory:
//   case.toml        the fully resolved case
//   timeseries.csv   one row per output step
//   metrics.json     written last (atomically): its presence with "status": "finished"
//                    marks a complete run
//   log.txt          what happened, with timings
//   checkpoint/state.bin  the flow's state and the run's counters, every checkpoint_every steps
//                    ([output]) and when stopped on request
// A resumed run continues from its checkpoint; its files are byte-identical to those of a run
// that was never interrupted (the timings in metrics.json and log.txt aside).
#include "case_config.h"
#include "foil_flow.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace wap {

struct RunProgress {
  long long step = 0, total_steps = 0;
  long long start_step = 0; // where this session began (a resumed run's checkpoint)
  double t = 0, t_end = 0, wall = 0, cd = 0, cl = 0; // wall: this session's
};

struct PrescribedControl {
  std::function<void(const RunProgress&)> progress;
  std::function<bool()> stop_requested; // polled each step (signals)
  bool resume = false;                  // continue `out` from its checkpoint
};

// Returns 0 when finished, 3 when the flow diverged (metrics.json then says so), 4 when
// stopped on request (a checkpoint written). Resuming a run whose case.toml differs from
// this case, or that has no checkpoint, is an InputError.
int run_prescribed(const CaseConfig& c, const std::filesystem::path& out,
                   const PrescribedControl& control = {});

// The O-grid flow of the prescribed run in `dir` at its last checkpoint, built from its
// case.toml (what time.start_from starts from; it is only sampled, never stepped). Throws
// InputError, prefixed by `where`, when `dir` is not an O-grid run with a checkpoint.
std::unique_ptr<FoilFlow> load_ogrid_run_flow(const std::string& where,
                                              const std::filesystem::path& dir);

} // namespace wap
