#include "case_config.h"
#include "config_reader.h"
#include "error.h"
#include "ogrid_flow.h"
#include "study.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <sstream>

using namespace wap;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_case(text, "x.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(ConfigReader, SuggestsTheNearestKey) {
  const std::string e = error_of("[sea_state]\nhs_wnd = 0.5\n");
  EXPECT_NE(e.find("x.toml:2: sea_state.hs_wnd is not a known key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'hs_wind'"), std::string::npos) << e;
}

TEST(ConfigReader, NamesFileLineKeyAndRange) {
  const std::string e = error_of("name = 'a'\n[sea_state]\n\nhs_wind = -0.5\n");
  EXPECT_NE(e.find("x.toml:4: sea_state.hs_wind = -0.5 is out of range [0, inf)"),
            std::string::npos)
      << e;
  EXPECT_NE(error_of("[sea_state]\ngamma_wind = 0.5\n").find("[1, inf)"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nfp_wind = 0\n").find("(0, inf)"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nhs_wind = 'big'\n").find("must be a number"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nhs_wind = nan\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nhs_wind = inf\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("[waves]\nrealization = 0\n").find("waves.realization"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nforcing = 'tri'\n").find("allowed: bimodal"), std::string::npos);
}

TEST(ConfigReader, ReportsTomlSyntaxErrorsWithPosition) {
  const std::string e = error_of("[sea_state\nhs = 1\n");
  EXPECT_EQ(e.rfind("x.toml:1:", 0), 0u) << e;
}

TEST(ConfigReader, ResolvedCaseRoundTrips) {
  CaseConfig c = parse_case("name = 'SS2'\n[sea_state]\nhs_wind = 1.5\n", "x.toml");
  std::ostringstream s;
  s << to_toml(c);
  const CaseConfig d = parse_case(s.str(), "resolved.toml");
  EXPECT_EQ(d.name, "SS2");
  EXPECT_EQ(d.waves.hs_wind, 1.5);
  EXPECT_EQ(d.waves.df, c.waves.df);
  EXPECT_EQ(d.waves.seed, c.waves.seed);
}

TEST(ConfigReader, ShippedSeaStateCasesLoad) {
  const std::filesystem::path dir = std::filesystem::path(WAP_SOURCE_DIR) / "cases";
  for (const char* name : {"ss1a", "ss1b", "ss1c", "ss2", "ss3"}) {
    const CaseConfig c = load_case(dir / (std::string(name) + ".toml"));
    EXPECT_EQ(c.waves.forcing, "bimodal") << name;
    EXPECT_EQ(c.waves.hs_swell, 1.5) << name;
  }
}

// Every case file shipped (cases/*.toml but the studies, cases/validation/*.toml) loads: a
// renamed key or a motion table left behind fails here, not in a user's hands.
TEST(ConfigReader, EveryShippedCaseLoads) {
  const std::filesystem::path root = std::filesystem::path(WAP_SOURCE_DIR) / "cases";
  int n = 0;
  for (const auto& dir : {root, root / "validation"})
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() != ".toml")
        continue;
      std::ifstream in(e.path());
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      if (text.find("[study]") != std::string::npos)
        continue; // a study file (docs/study.md), not a case
      EXPECT_NO_THROW(load_case(e.path())) << e.path();
      ++n;
    }
  EXPECT_GE(n, 15);
}

TEST(ConfigReader, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(nearest_key("gama_wind", {"gamma_wind", "hs_wind"}), "gamma_wind");
  EXPECT_EQ(nearest_key("zzzzzzzz", {"hs"}), "");
}

TEST(ConfigReader, MotionTableIsReadAgainstTheCaseFolder) {
  const auto dir = std::filesystem::temp_directory_path() / "wap_motion_case";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "path.txt");
    for (int k = 0; k <= 10; ++k)
      f << k << " 0 " << 0.1 * k << " 0\n";
  }
  const std::string flow = "[flow]\nre = 100\n[body]\nshape = 'circle'\n[motion]\nkind = 'table'\n";
  const CaseConfig c =
      parse_case(flow + "file = 'path.txt'\n[time]\nt_end = 10.0\n", (dir / "c.toml").string());
  ASSERT_TRUE(c.flow && c.flow->path);
  EXPECT_NEAR(prescribed_pose(*c.flow, 2.5).position.y, 0.25, 1e-12);
  EXPECT_EQ(c.flow->motion_file, (dir / "path.txt").string()); // resolved, absolute
  std::string e;
  try {
    parse_case(flow + "file = 'path.txt'\n[time]\nt_end = 12.0\n", (dir / "c.toml").string());
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("time.t_end = 12"), std::string::npos) << e;
  EXPECT_NE(e.find("beyond the motion file's last time 10"), std::string::npos) << e;
  EXPECT_NE(error_of(flow).find("motion.file is needed"), std::string::npos) << error_of(flow);
}

namespace {
// The keys docs/cases.md documents: the backticked names in the first cell of each table
// row, `table.key` or, under a "## `[table]`" heading or after a `table.key` in the same
// cell, a bare `key`; `{a,b}` groups expand.
std::set<std::string> documented_keys() {
  std::ifstream in(std::filesystem::path(WAP_SOURCE_DIR) / "docs" / "cases.md");
  std::set<std::string> keys;
  std::string line, heading_table;
  auto expand = [](std::string name) {
    std::vector<std::string> out{""};
    std::size_t k = 0;
    while (k < name.size()) {
      if (name[k] == '{') {
        const std::size_t close = name.find('}', k);
        std::vector<std::string> next;
        std::stringstream alts(name.substr(k + 1, close - k - 1));
        std::string alt;
        while (std::getline(alts, alt, ','))
          for (const std::string& o : out)
            next.push_back(o + alt);
        out = next;
        k = close + 1;
      } else {
        for (std::string& o : out)
          o += name[k];
        ++k;
      }
    }
    return out;
  };
  while (std::getline(in, line)) {
    if (line.rfind("## `[", 0) == 0 && line.find("`, `[") == std::string::npos)
      heading_table = line.substr(5, line.find(']') - 5);
    else if (line.rfind("## ", 0) == 0)
      heading_table.clear();
    if (line.rfind("| `", 0) != 0)
      continue;
    const std::string cell = line.substr(1, line.find('|', 1) - 1);
    std::string table = heading_table;
    for (std::size_t a = cell.find('`'); a != std::string::npos; a = cell.find('`', a + 1)) {
      const std::size_t b = cell.find('`', a + 1);
      if (b == std::string::npos)
        break;
      std::string name = cell.substr(a + 1, b - a - 1);
      a = b;
      const std::size_t dot = name.find('.');
      if (dot != std::string::npos && name.find('{') > dot)
        table = name.substr(0, dot);
      else if (!table.empty())
        name = table + "." + name;
      for (const std::string& k : expand(name))
        keys.insert(k);
    }
  }
  return keys;
}

void collect_keys(const toml::table& t, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& [k, node] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table())
      collect_keys(*sub, key, out);
    else
      out.insert(key);
  }
}
} // namespace

// Every key a resolved case writes (so every key the reader takes) has its row in
// docs/cases.md.
TEST(ConfigReader, EveryCaseKeyIsDocumented) {
  const std::set<std::string> documented = documented_keys();
  ASSERT_GT(documented.size(), 50u);
  std::set<std::string> used;
  const std::string generic = "[flow]\nre = 100\n[body]\nshape = 'circle'\n[control_volume]\n"
                              "x_min = -2.0\nx_max = 2.0\ny_min = -2.0\ny_max = 2.0\n";
  for (const std::string& text :
       {generic, std::string("[flow]\nsolver = 'ogrid'\n[body]\nshape = 'ellipse'\n"),
        std::string("[pitch]\nf_ratio = 5.0\n"),
        std::string("[sea_state]\nforcing = 'unimodal'\n[pitch]\nf_ratio = 5.0\n"),
        std::string("[sea_state]\nforcing = 'sinusoid'\n[pitch]\nf_ratio = 5.0\n")})
    collect_keys(to_toml(parse_case(text, "x.toml")), "", used);
  for (const std::string& key : used)
    EXPECT_TRUE(documented.count(key)) << key << " is read from case files but has no row in "
                                       << "docs/cases.md";
}

// [ogrid] advection sets both index directions; advection_across / advection_along override one
// each, in any order; the resolved case keeps the pair.
TEST(ConfigReader, OGridAdvectionPerDirection) {
  const std::string head = "[flow]\nsolver = 'ogrid'\n[body]\nshape = 'ellipse'\n[ogrid]\n";
  auto orders = [&](const std::string& keys) {
    const CaseConfig c = parse_case(head + keys, "x.toml");
    return std::pair{ogrid_upwind_order(c.flow->ogrid_advection_across),
                     ogrid_upwind_order(c.flow->ogrid_advection_along)};
  };
  EXPECT_EQ(orders(""), std::pair(kOGridKoren, kOGridKoren)); // the default since session 16
  EXPECT_EQ(orders("advection = 'upwind2'\n"), std::pair(2, 2));
  EXPECT_EQ(orders("advection_across = 'upwind2'\n"), std::pair(2, kOGridKoren));
  EXPECT_EQ(orders("advection_along = 'upwind2'\n"), std::pair(kOGridKoren, 2));
  EXPECT_EQ(orders("advection_along = 'upwind3'\nadvection = 'upwind2'\n"), std::pair(2, 3));
  const CaseConfig c = parse_case(head + "advection = 'upwind3'\nadvection_across = 'upwind2'\n"
                                         "advection_form = 'advective'\n",
                                  "x.toml");
  std::ostringstream resolved;
  resolved << to_toml(c);
  const CaseConfig again = parse_case(resolved.str(), "resolved.toml");
  EXPECT_EQ(again.flow->ogrid_advection_across, "upwind2");
  EXPECT_EQ(again.flow->ogrid_advection_along, "upwind3");
  EXPECT_EQ(again.flow->ogrid_advection_form, "advective"); // the resolved case keeps the form
  const std::string e = error_of(head + "advection_along = 'upwind1'\n");
  EXPECT_NE(e.find("ogrid.advection_along"), std::string::npos) << e;
  EXPECT_NE(e.find("upwind2"), std::string::npos) << e;
  // the limited scheme limits face values: the advective form has none
  EXPECT_EQ(orders("advection = 'koren3'\n"), std::pair(kOGridKoren, kOGridKoren));
  const std::string k = error_of(head + "advection = 'koren3'\nadvection_form = 'advective'\n");
  EXPECT_NE(k.find("ogrid.advection_form"), std::string::npos) << k;
  EXPECT_NE(k.find("koren3"), std::string::npos) << k;
}

// The WAP case's and the study's readers refuse koren3 with the advective form as the flow
// case's does, each naming its own key (one check, ogrid_scheme_conflict, behind all three).
TEST(ConfigReader, EveryReaderNeedsTheFluxFormForKoren3) {
  const std::string wap = "[sea_state]\nhs_wind = 1.5\n[pitch]\nf_ratio = 5.0\n[simulation]\n"
                          "solver = 'ogrid'\nadvection_along = 'koren3'\n";
  EXPECT_EQ(error_of(wap), "");
  const std::string e = error_of(wap + "advection_form = 'advective'\n");
  EXPECT_NE(e.find("simulation.advection_form"), std::string::npos) << e;
  EXPECT_NE(e.find("koren3"), std::string::npos) << e;

  const std::string study = "[study]\nf_ratios = [5.0]\nrealizations = [1]\nsolver = 'ogrid'\n"
                            "advection_across = 'koren3'\n";
  const std::string seas = "[[sea_state]]\nname = 'SS2'\nhs_wind = 1.5\n";
  auto study_error = [](const std::string& text) -> std::string {
    try {
      parse_study(text, "study.toml");
    } catch (const InputError& err) {
      return err.what();
    }
    return "";
  };
  EXPECT_EQ(study_error(study + seas), "");
  const std::string s = study_error(study + "advection_form = 'advective'\n" + seas);
  EXPECT_NE(s.find("study.advection_form"), std::string::npos) << s;
  EXPECT_NE(s.find("koren3"), std::string::npos) << s;
}

// One mapping between the scheme names of case files and the solver's parameters.
TEST(ConfigReader, OGridSchemeNamesMapOneToOne) {
  for (const std::string& name : ogrid_upwind_names())
    EXPECT_EQ(ogrid_upwind_name(ogrid_upwind_order(name)), name);
  EXPECT_EQ(ogrid_advection_form(ogrid_form_names().front()), OGridAdvectionForm::flux);
  EXPECT_EQ(ogrid_advection_form("advective"), OGridAdvectionForm::advective);
  EXPECT_THROW(ogrid_upwind_order("upwind1"), std::invalid_argument);
  EXPECT_THROW(ogrid_upwind_name(5), std::invalid_argument);
  EXPECT_THROW(ogrid_advection_form("conservative"), std::invalid_argument);
}

// The default scheme is chosen once, in OGridFlowParams; the flow-case and WAP readers (and
// so the study's cases) start from it, so changing it there changes every case file's default.
TEST(ConfigReader, ReadersDefaultToTheSolversScheme) {
  const OGridFlowParams solver;
  const CaseConfig flow =
      parse_case("[flow]\nsolver = 'ogrid'\n[body]\nshape = 'ellipse'\n", "x.toml");
  ASSERT_TRUE(flow.flow.has_value());
  EXPECT_EQ(ogrid_upwind_order(flow.flow->ogrid_advection_across), solver.advection_across);
  EXPECT_EQ(ogrid_upwind_order(flow.flow->ogrid_advection_along), solver.advection_along);
  EXPECT_EQ(ogrid_advection_form(flow.flow->ogrid_advection_form), solver.advection_form);
  const CaseConfig wap = parse_case("[simulation]\nsolver = 'ogrid'\n", "x.toml");
  ASSERT_TRUE(wap.wap.has_value());
  EXPECT_EQ(ogrid_upwind_order(wap.wap->advection_across), solver.advection_across);
  EXPECT_EQ(ogrid_upwind_order(wap.wap->advection_along), solver.advection_along);
  EXPECT_EQ(ogrid_advection_form(wap.wap->advection_form), solver.advection_form);
  EXPECT_EQ(ogrid_upwind_names().front(), ogrid_default_upwind_name()); // the default first
  EXPECT_EQ(ogrid_form_names().front(), ogrid_default_form_name());
}

// The readings of the paper's model (issue 14) are pitch keys with the paper's values by
// default; the resolved case keeps them.
TEST(ConfigReader, PitchReadingsRoundTrip) {
  const CaseConfig d = parse_case("[pitch]\nf_ratio = 5\n", "x.toml");
  ASSERT_TRUE(d.wap.has_value());
  EXPECT_EQ(d.wap->moment_scale, 1.0);
  EXPECT_EQ(d.wap->static_moment, 0.0);
  const CaseConfig c = parse_case("[pitch]\nmoment_scale = 0.5\nstatic_moment = -0.02\n", "x.toml");
  std::ostringstream resolved;
  resolved << to_toml(c);
  const CaseConfig again = parse_case(resolved.str(), "resolved.toml");
  EXPECT_EQ(again.wap->moment_scale, 0.5);
  EXPECT_EQ(again.wap->static_moment, -0.02);
  const std::string e = error_of("[pitch]\nmoment_scale = 0\n");
  EXPECT_NE(e.find("pitch.moment_scale"), std::string::npos) << e;
}

// The domain reading (issue 14): the O-grid's outer boundary is a WAP key whose default keeps
// the 20 C the solver was validated with; the resolved case keeps it and the grid gets it.
TEST(ConfigReader, OGridFarFieldReachesTheGrid) {
  const CaseConfig d = parse_case("[simulation]\nsolver = 'ogrid'\n", "x.toml");
  ASSERT_TRUE(d.wap.has_value());
  EXPECT_EQ(d.wap->far_field, 20.0);
  EXPECT_EQ(make_wap_setup(d.waves, *d.wap).flow.ogrid.far_field, 20.0);
  const CaseConfig c = parse_case("[simulation]\nsolver = 'ogrid'\nfar_field = 5.5\n", "x.toml");
  std::ostringstream resolved;
  resolved << to_toml(c);
  const CaseConfig again = parse_case(resolved.str(), "resolved.toml");
  EXPECT_EQ(again.wap->far_field, 5.5);
  EXPECT_EQ(make_wap_setup(again.waves, *again.wap).flow.ogrid.far_field, 5.5);
  const std::string e = error_of("[simulation]\nfar_field = 1\n");
  EXPECT_NE(e.find("simulation.far_field"), std::string::npos) << e;
  EXPECT_NE(e.find("[2, 1000]"), std::string::npos) << e;
}

// The O-grid's spacing across (in the thirty-ninth session the growth across set wap's error in
// a leading-edge event) is a WAP and a study key too: 0 keeps the preset's, a value reaches the
// grid and survives the resolved case, and a growth below 1 is refused with the key named.
TEST(ConfigReader, OGridGrowthAcrossReachesTheGrid) {
  const CaseConfig d = parse_case("[simulation]\nsolver = 'ogrid'\npreset = 'medium'\n", "x.toml");
  ASSERT_TRUE(d.wap.has_value());
  const PresetOGrid po = preset_ogrid("medium");
  // the growth across that converged in the leading-edge event from t = 42.3 (forty-first
  // session; 1.03 before)
  EXPECT_EQ(po.growth, 1.015);
  EXPECT_EQ(po.outer_growth, 1.0);
  const OGridSpec preset = make_wap_setup(d.waves, *d.wap).flow.ogrid;
  EXPECT_EQ(preset.growth, po.growth);
  EXPECT_EQ(preset.outer_growth, po.outer_growth);
  const CaseConfig c = parse_case("[simulation]\nsolver = 'ogrid'\nwall_spacing = 2.5e-4\n"
                                  "growth = 1.0075\nouter_growth = 1.04\n",
                                  "x.toml");
  std::ostringstream resolved;
  resolved << to_toml(c);
  const CaseConfig again = parse_case(resolved.str(), "resolved.toml");
  const OGridSpec g = make_wap_setup(again.waves, *again.wap).flow.ogrid;
  EXPECT_EQ(g.wall_spacing, 2.5e-4);
  EXPECT_EQ(g.growth, 1.0075);
  EXPECT_EQ(g.outer_growth, 1.04);
  for (const char* key : {"growth", "outer_growth"}) {
    const std::string e = error_of(std::string("[simulation]\n") + key + " = 0.9\n");
    EXPECT_NE(e.find(std::string("simulation.") + key), std::string::npos) << e;
    EXPECT_NE(e.find("[1, 1.5]"), std::string::npos) << e;
  }
  const std::string seas = "[[sea_state]]\nname = 'SS2'\nhs_wind = 1.5\n";
  const StudyConfig study = parse_study("[study]\nf_ratios = [5.0]\nsolver = 'ogrid'\n"
                                        "wall_spacing = 5e-4\ngrowth = 1.015\n" +
                                            seas,
                                        "study.toml");
  EXPECT_EQ(study.run.wall_spacing, 5e-4);
  EXPECT_EQ(study.run.growth, 1.015);
  EXPECT_EQ(study.run.outer_growth, 0.0);
  EXPECT_THROW(parse_study("[study]\nf_ratios = [5.0]\ngrowth = 0.5\n" + seas, "study.toml"),
               InputError);
}
