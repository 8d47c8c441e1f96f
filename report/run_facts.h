#pragma once
// Cells of the report's run-facts table that need more than a number from metrics.json.
#include "report_tables.h"

#include <nlohmann/json.hpp>
#include <string>

namespace wap::report {

// A body-fitted O-grid run: its spacing and its step count read differently (below).
inline bool is_ogrid(const nlohmann::json& m) {
  return m.value("solver", "") == "ogrid";
}

// The step a run's last session began at: 0 from rest. The clock starts anew on --resume, so
// a resumed run's wall time is its last part's only.
inline long long resumed_at_step(const nlohmann::json& m) {
  if (!m.contains("performance"))
    return 0;
  const auto& p = m["performance"];
  if (p.contains("steps_at_start"))
    return p["steps_at_start"].get<long long>();
  // Metrics written before steps_at_start existed: an O-grid run counts exactly this session's
  // steps in timed_steps, so the difference is where it resumed (a Cartesian run counts fluid
  // solves there, which sub-iterations multiply: no such reading).
  if (is_ogrid(m) && p.contains("timed_steps") && m.contains("steps"))
    return m["steps"].get<long long>() - p["timed_steps"].get<long long>();
  return 0;
}

// The run's wall time in seconds, marked † when it is a resumed run's last part only (the
// table's note says where each began), rather than passed off as the whole run's cost.
// `resumed_at` is resumed_at_step(m), which the table's note needs too.
inline std::string wall_time_cell(const nlohmann::json& m, long long resumed_at) {
  if (!m.contains("performance") || !m["performance"].contains("wall_s"))
    return "–";
  return fmt(m["performance"]["wall_s"].get<double>(), 4) + (resumed_at > 0 ? " †" : "");
}

// The grid spacing column: the Cartesian cell size, or for the body-fitted O-grid its first
// spacing across the wall in the elliptic coordinate ξ, which is a different thing and is marked.
inline std::string spacing_cell(const nlohmann::json& m) {
  if (!m.contains("dx"))
    return "–";
  const std::string dx = fmt(m["dx"].get<double>());
  return is_ogrid(m) ? "ξ " + dx : dx;
}

} // namespace wap::report
