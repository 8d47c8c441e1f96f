#pragma once
// A run's checkpoint file (RUN/checkpoint/state.bin), shared by WAP runs and prescribed-motion
// runs: an 8-byte tag naming the kind of run, that run's own numbers (a fixed count of
// doubles), then the flow solver's state (FoilFlow::save) with its length. Written atomically,
// so that a kill at any moment leaves the previous checkpoint or the new one.
#include "foil_flow.h"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace wap {

using CheckpointTag = std::array<char, 8>;

// `scratch` holds the flow's state between calls, so that a run does not reallocate it.
void write_checkpoint_file(const std::filesystem::path& file, const CheckpointTag& tag,
                           const std::vector<double>& head, const FoilFlow& flow,
                           std::vector<double>& scratch);

// Whether run_dir/case.toml holds exactly `resolved` (the case as the run writes it).
bool same_case(const std::filesystem::path& run_dir, const std::string& resolved);
// A run resumes only with the case it was started with: throws InputError unless
// run_dir/case.toml holds exactly `resolved`.
void require_same_case(const std::filesystem::path& run_dir, const std::string& resolved);

// The tag a checkpoint file starts with (all zero when it cannot be read), so that a run can
// read the older versions of its own kind.
CheckpointTag read_checkpoint_tag(const std::filesystem::path& file);

// Loads the flow's state into `flow` and returns the head (head_size doubles). Throws
// InputError naming the file when it is missing, of another kind, truncated, or from a
// different grid.
std::vector<double> read_checkpoint_file(const std::filesystem::path& file,
                                         const CheckpointTag& tag, std::size_t head_size,
                                         FoilFlow& flow);

} // namespace wap
