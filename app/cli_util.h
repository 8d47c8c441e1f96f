#pragma once
// Small helpers shared by the subcommands: range validators whose message names the range,
// and number formatting for tables.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

namespace wap::cli {

// A validator that accepts lo <= x (or lo < x when open) and x <= hi, finite.
inline CLI::Validator in_range(double lo, double hi, bool lo_open = false) {
  std::ostringstream d;
  d << (lo_open ? "(" : "[") << lo << ", " << (std::isinf(hi) ? std::string("inf)") : "");
  if (!std::isinf(hi))
    d << hi << "]";
  const std::string desc = d.str();
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double x = 0.0;
        try {
          std::size_t used = 0;
          x = std::stod(s, &used);
          if (used != s.size())
            return "'" + s + "' is not a number";
        } catch (...) {
          return "'" + s + "' is not a number";
        }
        const bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi;
        return ok ? std::string() : "value " + s + " is out of range " + desc;
      },
      "in " + desc);
}

// The path of the running wap binary, for starting sub-processes (study cases, demo steps).
// If the file was replaced while running (a rebuild), /proc says "... (deleted)": the new
// file at the same path is the one to start.
inline std::string self_exe() {
  std::string p = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string tag = " (deleted)";
  if (p.size() > tag.size() && p.compare(p.size() - tag.size(), tag.size(), tag) == 0)
    p.resize(p.size() - tag.size());
  return p;
}

inline std::string num(double x, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << x;
  return s.str();
}

} // namespace wap::cli
