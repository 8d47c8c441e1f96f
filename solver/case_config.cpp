#include "case_config.h"

#include "error.h"

#include <fstream>
#include <sstream>

namespace wap {

CaseConfig parse_case(std::string_view text, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    throw InputError(origin + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": " +
                     std::string(e.description()));
  }
  TableReader top(&root, origin, "");
  CaseConfig c;
  c.name = top.text("name", c.name);
  TableReader sea = top.section("sea_state");
  TableReader waves = top.section("waves");
  c.waves = read_wave_config(sea, waves);
  for (const char* t : {"flow", "domain", "grid", "body", "motion", "time", "output"})
    if (top.has(t)) {
      c.flow = read_flow_case(top);
      break;
    }
  if (!c.flow) // mark the flow tables as known so finish() does not refuse them
    for (const char* t : {"flow", "domain", "grid", "body", "motion", "time", "output"})
      top.subtable(t);
  top.finish();
  return c;
}

CaseConfig load_case(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string() + ": cannot open the case file");
  std::ostringstream s;
  s << in.rdbuf();
  CaseConfig c = parse_case(s.str(), path.string());
  c.directory = path.parent_path().empty() ? "." : path.parent_path().string();
  return c;
}

toml::table to_toml(const CaseConfig& c) {
  toml::table root, sea, waves;
  root.insert_or_assign("name", c.name);
  write_wave_config(c.waves, sea, waves);
  root.insert_or_assign("sea_state", sea);
  root.insert_or_assign("waves", waves);
  if (c.flow)
    write_flow_case(*c.flow, root);
  return root;
}

} // namespace wap
