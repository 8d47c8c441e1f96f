#include "atomic_file.h"
#include "error.h"
#include "file_text.h"
#include "pvd.h"
#include "wap_case.h"
#include "wap_run.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLRectilinearGridReader.h>

using namespace wap;
using wap::test::slurp;
namespace fs = std::filesystem;

namespace {
const char* kShortCase = R"(
name = "ss2_short"
[sea_state]
hs_wind = 1.5
[waves]
realization = 2
[pitch]
f_ratio = 5.0
[coupling]
scheme = "iterative"
[simulation]
preset = "coarse"
dx = 0.05
ramp_time = 0.5
t_end = 1.5
checkpoint_every = 40
)";

// The rows of a run's timeseries.csv after its header, as numbers.
std::vector<std::vector<double>> timeseries_rows(const fs::path& dir) {
  std::ifstream in(dir / "timeseries.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double>& v = rows.emplace_back();
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');)
      v.push_back(std::stod(cell));
  }
  return rows;
}

// kShortCase on a small O-grid (64 round), for the body-fitted runs' tests.
std::string short_ogrid_case() {
  return std::string(kShortCase) + "solver = 'ogrid'\naround = 64\nwall_spacing = 0.01\n"
                                   "advection_across = 'upwind2'\ncfl = 0.3\n";
}

// The case as `to_toml` writes it.
std::string toml_text(const CaseConfig& c) {
  std::ostringstream t;
  t << to_toml(c);
  return t.str();
}

nlohmann::json results(const fs::path& dir) {
  nlohmann::json m = nlohmann::json::parse(slurp(dir / "metrics.json"));
  m.erase("performance"); // wall time differs between sessions, by nature
  return m;
}
} // namespace

TEST(WapRun, ResumeAfterAStopIsByteIdentical) {
  const CaseConfig c = parse_case(kShortCase, "short.toml");
  const fs::path base = fs::temp_directory_path() / ("wap_resume_" + std::to_string(::getpid()));
  fs::remove_all(base);
  ASSERT_EQ(run_wap(c, base / "whole", {}), 0);

  RunControl stop;
  int polls = 0;
  stop.stop_requested = [&] { return ++polls == 101; }; // stops between checkpoints
  ASSERT_EQ(run_wap(c, base / "split", stop), 4);
  EXPECT_TRUE(fs::exists(base / "split/checkpoint/state.bin"));
  EXPECT_FALSE(fs::exists(base / "split/metrics.json"));
  RunControl resume;
  resume.resume = true;
  ASSERT_EQ(run_wap(c, base / "split", resume), 0);

  EXPECT_EQ(slurp(base / "whole/timeseries.csv"), slurp(base / "split/timeseries.csv"));
  EXPECT_EQ(results(base / "whole"), results(base / "split"));
  EXPECT_EQ(slurp(base / "whole/case.toml"), slurp(base / "split/case.toml"));
  const nlohmann::json m = results(base / "whole");
  EXPECT_EQ(m["status"], "finished");
  EXPECT_GT(m["steps"].get<int>(), 100);
  fs::remove_all(base);
}

TEST(WapRun, ResumeRefusesADifferentCase) {
  const CaseConfig c = parse_case(kShortCase, "short.toml");
  const fs::path dir = fs::temp_directory_path() / ("wap_refuse_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunControl stop;
  stop.stop_requested = [] { return true; };
  ASSERT_EQ(run_wap(c, dir, stop), 4);
  CaseConfig other = c;
  other.wap->f_ratio = 6.0;
  RunControl resume;
  resume.resume = true;
  EXPECT_THROW(run_wap(other, dir, resume), InputError);
  fs::remove_all(dir);
}

TEST(WapRun, FreelyPitchingFoilInAUniformStreamGainsNoEnergy) {
  // No heave, the foil released at 0.1 rad on its spring: the fluid can only take energy.
  const CaseConfig c = parse_case(R"(
name = "free_pitch"
[sea_state]
forcing = "none"
[pitch]
K = 2.76
initial_angle = 0.1
[simulation]
preset = "coarse"
dx = 0.05
re = 1000
ramp_time = 0
t_end = 6.0
)",
                                  "free.toml");
  const fs::path dir = fs::temp_directory_path() / ("wap_free_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(run_wap(c, dir, {}), 0);
  const double I = 0.28, K = 2.76, E0 = 0.5 * K * 0.01;
  double e_late = 0, theta_min = 1, theta_max = -1;
  int rows = 0;
  for (const std::vector<double>& v : timeseries_rows(dir)) {
    const double e = 0.5 * I * v[5] * v[5] + 0.5 * K * v[4] * v[4];
    if (v[0] > 3.0)
      e_late = std::max(e_late, e);
    theta_min = std::min(theta_min, v[4]);
    theta_max = std::max(theta_max, v[4]);
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_LT(e_late, E0);      // no gain
  EXPECT_LT(theta_min, 0.05); // it did swing back
  EXPECT_LE(theta_max, 0.1 + 1e-6);
  fs::remove_all(dir);
}

TEST(AtomicFile, StaleTemporariesOfAKilledWriteAreRemovedAndNothingElse) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("wap_stale_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* name : {"000003.vtr.tmp.30639", "000003.vtr", "notes.tmp.x1", "a.tmp."})
    std::ofstream(dir / name) << "x";
  remove_stale_temporaries(dir);
  EXPECT_FALSE(std::filesystem::exists(dir / "000003.vtr.tmp.30639"));
  EXPECT_TRUE(std::filesystem::exists(dir / "000003.vtr"));
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.tmp.x1"));
  EXPECT_TRUE(std::filesystem::exists(dir / "a.tmp."));
  remove_stale_temporaries(dir / "missing"); // no folder: nothing to do, no error
  std::filesystem::remove_all(dir);
}

namespace {
// Columns theta and CL of a WAP run's timeseries.csv, t >= from: their rms values.
std::pair<double, double> theta_and_lift_rms(const fs::path& dir, double from) {
  double th2 = 0, cl2 = 0;
  int n = 0;
  for (const std::vector<double>& v : timeseries_rows(dir)) {
    if (v[0] < from)
      continue;
    th2 += v[4] * v[4];
    cl2 += v[7] * v[7];
    ++n;
  }
  return {std::sqrt(th2 / n), std::sqrt(cl2 / n)};
}
} // namespace

// The heave-following frame (free stream (1, -hdot), lift and moment corrected for the
// frame's acceleration) gives the pitch response and lift of the inertial frame on a
// grid with fewer cells.
TEST(WapRun, HeaveFrameAgreesWithTheInertialFrame) {
  const std::string base = R"(
name = "ss2_frames"
[sea_state]
hs_wind = 1.5
[pitch]
f_ratio = 5.0
[simulation]
preset = "coarse"
dx = 0.05
ramp_time = 1.0
t_end = 8.0
)";
  const fs::path root = fs::temp_directory_path() / ("wap_frames_" + std::to_string(::getpid()));
  fs::remove_all(root);
  std::pair<double, double> rms[2];
  long long cells[2];
  for (int k = 0; k < 2; ++k) {
    const std::string frame = k == 0 ? "inertial" : "heave";
    const CaseConfig c = parse_case(base + "frame = '" + frame + "'\n", frame + ".toml");
    ASSERT_EQ(run_wap(c, root / frame, {}), 0);
    rms[k] = theta_and_lift_rms(root / frame, 3.0);
    cells[k] = results(root / frame)["cells"].get<long long>();
  }
  std::printf("theta rms %.4f / %.4f, C_L rms %.4f / %.4f, cells %lld / %lld (inertial / heave)\n",
              rms[0].first, rms[1].first, rms[0].second, rms[1].second, cells[0], cells[1]);
  EXPECT_NEAR(rms[1].first, rms[0].first, 0.08 * rms[0].first);
  EXPECT_NEAR(rms[1].second, rms[0].second, 0.05 * rms[0].second);
  EXPECT_LT(cells[1], cells[0]);
  fs::remove_all(root);
}

// A heave-frame run's field files are in the lab by default (the body outline and the grid
// move with h(t), FieldData says so), and in the solver's frame when asked.
TEST(WapRun, HeaveFrameFieldsAreWrittenInTheLab) {
  const std::string base = R"(
name = "ss2_heave_fields"
[sea_state]
hs_wind = 1.5
[pitch]
f_ratio = 5.0
[simulation]
preset = "coarse"
dx = 0.05
ramp_time = 0.5
t_end = 4.0
frame = "heave"
fields_every = 2.0
)";
  const fs::path root = fs::temp_directory_path() / ("wap_hfields_" + std::to_string(::getpid()));
  fs::remove_all(root);
  for (const std::string frame : {"lab", "moving"}) {
    const CaseConfig c = parse_case(base + "fields_frame = '" + frame + "'\n", frame + ".toml");
    ASSERT_EQ(run_wap(c, root / frame, {}), 0);
    const auto fields = read_pvd(root / frame / "fields.pvd");
    ASSERT_EQ(fields.size(), 3u);
    const double h = timeseries_rows(root / frame).back()[1]; // the last file's heave (t = 4)
    ASSERT_GT(std::abs(h), 0.05);
    vtkNew<vtkXMLPolyDataReader> b;
    b->SetFileName((root / frame / "body" / "000002.vtp").c_str());
    b->Update();
    double y_mean = 0.0;
    const vtkIdType n = b->GetOutput()->GetNumberOfPoints();
    for (vtkIdType k = 0; k < n; ++k)
      y_mean += b->GetOutput()->GetPoint(k)[1] / n;
    vtkNew<vtkXMLRectilinearGridReader> g;
    g->SetFileName((root / frame / "fields" / "000002.vtr").c_str());
    g->Update();
    const double lab = g->GetOutput()->GetFieldData()->GetArray("lab_frame")->GetTuple1(0);
    const double shift = g->GetOutput()->GetFieldData()->GetArray("frame_shift_y")->GetTuple1(0);
    // the outline's mean is the centroid's height: the pivot's plus at most 0.4 sin(theta)
    if (frame == "lab") {
      EXPECT_EQ(lab, 1.0);
      EXPECT_NEAR(shift, h, 0.01); // the file is written within a step of t = 4
      EXPECT_NEAR(y_mean, h, 0.25);
    } else {
      EXPECT_EQ(lab, 0.0);
      EXPECT_EQ(shift, 0.0);
      EXPECT_NEAR(y_mean, 0.0, 0.25);
    }
  }
  fs::remove_all(root);
}

// The body-fitted solver in a WAP run: resumes bit for bit, and its metrics say which solver.
TEST(WapRun, BodyFittedRunResumesByteIdentical) {
  const std::string text = short_ogrid_case();
  CaseConfig c = parse_case(text, "short_ogrid.toml");
  c.wap->t_end = 0.6;
  c.wap->checkpoint_every = 500;
  const fs::path base = fs::temp_directory_path() / ("wap_og_" + std::to_string(::getpid()));
  fs::remove_all(base);
  ASSERT_EQ(run_wap(c, base / "whole", {}), 0);
  RunControl stop;
  int polls = 0;
  stop.stop_requested = [&] { return ++polls == 701; };
  ASSERT_EQ(run_wap(c, base / "split", stop), 4);
  RunControl resume;
  resume.resume = true;
  ASSERT_EQ(run_wap(c, base / "split", resume), 0);
  EXPECT_EQ(slurp(base / "whole/timeseries.csv"), slurp(base / "split/timeseries.csv"));
  const nlohmann::json m = results(base / "whole");
  EXPECT_EQ(m["status"], "finished");
  EXPECT_EQ(m["solver"], "ogrid");
  EXPECT_EQ(m["convection"],
            "upwind2-across/koren3-along flux"); // the case's scheme reaches the run
  EXPECT_EQ(m["nx"], 64);
  // The performance block times this session's steps: the resumed run's are those after the
  // step it resumed at (its log says which), not all of them.
  const auto perf = [&](const char* run) {
    return nlohmann::json::parse(slurp(base / run / "metrics.json"))["performance"];
  };
  const long long whole = perf("whole")["timed_steps"], split = perf("split")["timed_steps"];
  EXPECT_EQ(whole, m["steps"].get<long long>());
  const std::string log = slurp(base / "split/log.txt");
  const auto at = log.find("resumed at step ");
  ASSERT_NE(at, std::string::npos) << log;
  const long long resumed = std::stoll(log.substr(at + 16));
  EXPECT_GT(resumed, 0);
  EXPECT_EQ(split, whole - resumed);
  // and says where it began, for the report's wall-time cell; a run from rest began at 0
  EXPECT_EQ(perf("split")["steps_at_start"].get<long long>(), resumed);
  EXPECT_EQ(perf("whole")["steps_at_start"].get<long long>(), 0);
  const auto rows = timeseries_rows(base / "whole");
  ASSERT_FALSE(rows.empty());
  for (const auto& r : rows)
    for (double v : r)
      ASSERT_TRUE(std::isfinite(v));
  fs::remove_all(base);
}

// The iterative coupling accepts a step when the moment it drove the pitch with is within
// the tolerance of the flow's. Started from the lagged moment, every accepted step carried a
// lag of one step in its moment; started from the moment extrapolated from the last two
// steps, a run at the default tolerance (1e-3) follows the fully converged coupling (1e-10)
// 40 times more closely than the lag allowed.
TEST(WapRun, IterativeCouplingAtItsToleranceFollowsTheConvergedCoupling) {
  const std::string text = short_ogrid_case();
  CaseConfig c = parse_case(text, "coupling.toml");
  c.wap->t_end = 1.0;
  const fs::path base = fs::temp_directory_path() / ("wap_cpl_" + std::to_string(::getpid()));
  fs::remove_all(base);
  ASSERT_EQ(run_wap(c, base / "default", {}), 0);
  CaseConfig tight = c;
  tight.wap->tolerance = 1e-10;
  ASSERT_EQ(run_wap(tight, base / "tight", {}), 0);
  const auto a = timeseries_rows(base / "default"), b = timeseries_rows(base / "tight");
  ASSERT_EQ(a.size(), b.size());
  double dtheta = 0.0, theta = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    dtheta = std::max(dtheta, std::abs(a[k][4] - b[k][4]));
    theta = std::max(theta, std::abs(b[k][4]));
  }
  EXPECT_GT(theta, 1e-3); // the foil did pitch
  // (measured: 1.5e-6 of 0.19 rad; the lagged start gave 6.4e-5)
  EXPECT_LT(dtheta, 5e-5 * theta) << "largest theta difference " << dtheta << " of " << theta;
  const nlohmann::json m = results(base / "tight");
  EXPECT_GT(m["coupling"]["mean_iterations"].get<double>(), 2.0); // it did iterate
  fs::remove_all(base);
}

// A checkpoint written before the coupling kept the previous step's moment (version 1: the
// tag's last character '1', two head values fewer) still resumes: its first step starts from
// the lagged moment, so it finishes within the coupling's tolerance of the uninterrupted run.
TEST(WapRun, VersionOneCheckpointStillResumes) {
  const std::string text = short_ogrid_case();
  CaseConfig c = parse_case(text, "v1.toml");
  c.wap->t_end = 0.6;
  c.wap->checkpoint_every = 500;
  const fs::path base = fs::temp_directory_path() / ("wap_v1_" + std::to_string(::getpid()));
  fs::remove_all(base);
  ASSERT_EQ(run_wap(c, base / "whole", {}), 0);
  RunControl stop;
  int polls = 0;
  stop.stop_requested = [&] { return ++polls == 701; };
  ASSERT_EQ(run_wap(c, base / "split", stop), 4);
  const fs::path state = base / "split/checkpoint/state.bin";
  std::string bytes = slurp(state);
  ASSERT_EQ(bytes[7], '2');
  bytes[7] = '1';
  bytes.erase(8 + 11 * sizeof(double), 2 * sizeof(double)); // head values 11 and 12
  std::ofstream(state, std::ios::binary | std::ios::trunc) << bytes;
  RunControl resume;
  resume.resume = true;
  ASSERT_EQ(run_wap(c, base / "split", resume), 0);
  const auto a = timeseries_rows(base / "whole"), b = timeseries_rows(base / "split");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NEAR(a.back()[4], b.back()[4], 1e-5);
  EXPECT_EQ(results(base / "split")["status"], "finished");
  fs::remove_all(base);
}

// The O-grid presets' growth across changed (1.03 -> 1.015, forty-first session). A run made
// before then from a preset has `growth = 0` in its case.toml (binaries of that time wrote the
// preset's zeros) and a state on the 1.03 grid: resuming it on the new preset is refused with
// the way out named, and with the growth it was made with written into its case.toml it
// resumes and ends as a whole run on that grid.
TEST(WapRun, RunFromTheOldGrowthPresetResumesWithItsGrowthWrittenIn) {
  const std::string text = short_ogrid_case();
  CaseConfig preset = parse_case(text, "preset.toml");
  preset.wap->t_end = 0.6;
  preset.wap->checkpoint_every = 500;
  CaseConfig old = preset;
  old.wap->growth = 1.03;
  const fs::path base = fs::temp_directory_path() / ("wap_oldg_" + std::to_string(::getpid()));
  fs::remove_all(base);
  ASSERT_EQ(run_wap(old, base / "whole", {}), 0);
  int polls = 0;
  RunControl stop;
  stop.stop_requested = [&] { return ++polls == 701; };
  ASSERT_EQ(run_wap(old, base / "split", stop), 4);
  // The case.toml such a binary wrote: the preset's zeros, not the grid they gave.
  const std::string made_with_preset =
      "# resolved by wap: every default written out\n" + toml_text(preset) + "\n";
  std::ofstream(base / "split/case.toml", std::ios::trunc) << made_with_preset;
  RunControl resume;
  resume.resume = true;
  try {
    run_wap(preset, base / "split", resume);
    ADD_FAILURE() << "a state of another grid resumed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.growth = 1.03"), std::string::npos)
        << e.what();
  }
  // As the refusal says: growth = 1.03 written into that case.toml, the rest left as it was.
  std::ofstream(base / "split/case.toml", std::ios::trunc)
      << "# resolved by wap: every default written out\n" + toml_text(old) + "\n";
  ASSERT_EQ(run_wap(old, base / "split", resume), 0);
  EXPECT_EQ(slurp(base / "whole/timeseries.csv"), slurp(base / "split/timeseries.csv"));
  fs::remove_all(base);
}

// A run from a preset writes the O-grid it got into its case.toml (cells round, first spacing,
// growths), so that its run directory keeps its grid whatever later presets say; resumed from
// that file, as `wap run --resume` reads it, it ends bit for bit as the whole run.
TEST(WapRun, PresetRunWritesItsGridAndResumesFromIt) {
  CaseConfig c = parse_case(std::string(kShortCase) + "solver = 'ogrid'\ncfl = 0.3\n"
                                                      "advection_across = 'upwind2'\n",
                            "preset.toml");
  c.wap->t_end = 0.15;
  c.wap->checkpoint_every = 100;
  ASSERT_EQ(c.wap->around, 0);
  ASSERT_EQ(c.wap->growth, 0.0);
  const PresetOGrid po = preset_ogrid(c.wap->preset);
  const fs::path base = fs::temp_directory_path() / ("wap_grid_" + std::to_string(::getpid()));
  fs::remove_all(base);
  ASSERT_EQ(run_wap(c, base / "whole", {}), 0);
  RunControl stop;
  int polls = 0;
  stop.stop_requested = [&] { return ++polls == 151; };
  ASSERT_EQ(run_wap(c, base / "split", stop), 4);
  const CaseConfig written = load_case(base / "split/case.toml");
  EXPECT_EQ(written.wap->around, po.around);
  EXPECT_EQ(written.wap->wall_spacing, po.wall_spacing);
  EXPECT_EQ(written.wap->growth, po.growth);
  EXPECT_EQ(written.wap->outer_growth, po.outer_growth);
  RunControl resume;
  resume.resume = true;
  ASSERT_EQ(run_wap(written, base / "split", resume), 0);
  EXPECT_EQ(slurp(base / "whole/timeseries.csv"), slurp(base / "split/timeseries.csv"));
  EXPECT_EQ(slurp(base / "whole/case.toml"), slurp(base / "split/case.toml"));
  fs::remove_all(base);
}
