#pragma once
// Cells of the report's run-facts table that need more than a number from metrics.json.
#include "report_tables.h"

#include <nlohmann/json.hpp>
#include <string>

namespace wap::report {

// The run's wall time in seconds. A resumed run's metrics hold only its last part's (the clock
// starts anew on --resume), so the cell says where that part began rather than pass it off
// as the whole run's cost.
inline std::string wall_time_cell(const nlohmann::json& m) {
  if (!m.contains("performance") || !m["performance"].contains("wall_s"))
    return "–";
  const auto& p = m["performance"];
  long long start = p.value("steps_at_start", 0LL);
  // Metrics written before steps_at_start existed: an O-grid run counts exactly this session's
  // steps in timed_steps, so the difference is where it resumed (a Cartesian run counts fluid
  // solves there, which sub-iterations multiply: no such reading).
  if (!p.contains("steps_at_start") && m.value("solver", "") == "ogrid" &&
      p.contains("timed_steps") && m.contains("steps"))
    start = m["steps"].get<long long>() - p["timed_steps"].get<long long>();
  std::string cell = fmt(p["wall_s"].get<double>(), 4);
  if (start > 0)
    cell += " (resumed at step " + std::to_string(start) + ")";
  return cell;
}

// The grid spacing column: the Cartesian cell size, or for the body-fitted O-grid its first
// spacing across the wall in the elliptic coordinate, which is a different thing and is named.
inline std::string spacing_cell(const nlohmann::json& m) {
  if (!m.contains("dx"))
    return "–";
  const std::string dx = fmt(m["dx"].get<double>());
  return m.value("solver", "") == "ogrid" ? "wall " + dx + " (xi)" : dx;
}

} // namespace wap::report
