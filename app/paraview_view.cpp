#include "paraview_view.h"

#include "atomic_file.h"
#include "case_config.h"
#include "cli_util.h"
#include "error.h"
#include "field_reader.h"
#include "paraview_template.h"

#include <string>

namespace wap::cli {

namespace fs = std::filesystem;

namespace {
std::string run_title(const fs::path& run) {
  if (fs::exists(run / "case.toml")) {
    try {
      return load_case(run / "case.toml").name;
    } catch (const InputError&) {
    }
  }
  return run.filename().string();
}

void replace_all(std::string& s, const std::string& key, const std::string& value) {
  for (std::size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size()))
    s.replace(at, key.size(), value);
}
} // namespace

double default_vorticity_range(const fs::path& run) {
  return run_title(run).rfind("SS3", 0) == 0 ? 50.0 : 20.0;
}

void require_fields(const fs::path& run) {
  if (!fs::exists(run / "fields.pvd"))
    throw InputError(run.string() +
                     " has no fields (fields.pvd): a generic run writes them unless "
                     "[output] fields_every = 0; a WAP run needs simulation.fields_every > 0");
}

fs::path write_paraview_view(const fs::path& run, double range) {
  require_fields(run);
  const auto entries = render::list_fields(run);
  const render::LoadedFrame first = render::load_frame(entries.front());
  std::string title = run_title(run);
  for (char& c : title) // the title sits in a Python comment: keep it on one line
    if (c == '\n' || c == '\r')
      c = ' ';
  std::string s = kParaviewViewTemplate;
  replace_all(s, "@TITLE@", title);
  replace_all(s, "@RANGE@", num(range > 0 ? range : default_vorticity_range(run), 6));
  replace_all(s, "@X0@", num(first.frame.x.front(), 8));
  replace_all(s, "@X1@", num(first.frame.x.back(), 8));
  replace_all(s, "@Y0@", num(first.frame.y.front(), 8));
  replace_all(s, "@Y1@", num(first.frame.y.back(), 8));
  const fs::path out = run / "view.py";
  write_file_atomic(out, s);
  return out;
}

} // namespace wap::cli
