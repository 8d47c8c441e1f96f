#pragma once
// RUN/view.py: a pvpython script that opens a run's fields the way the report shows them
// (assets/paraview_view.py.in, embedded at build time so the binary runs from anywhere).
#include <filesystem>

namespace wap::cli {

// The colormap range when none is given: +-50 C/U for SS3 (as the paper's movies), else +-20.
double default_vorticity_range(const std::filesystem::path& run);

// Throws InputError (exit 2) naming the run and the keys when it has no fields.pvd.
void require_fields(const std::filesystem::path& run);

// Writes RUN/view.py for the run's fields.pvd (range <= 0: the default range) and returns its
// path. Throws InputError if the run has no fields.
std::filesystem::path write_paraview_view(const std::filesystem::path& run, double range);

} // namespace wap::cli
