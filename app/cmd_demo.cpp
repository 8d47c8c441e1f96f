// wap demo: the embedded default job. For now (no flow solver yet) it reproduces the
// paper's Table 1 and the LEV-model predictions for the five sea states and writes their
// spectra and R1-R3 heave signals as CSV into --out.
#include "atomic_file.h"
#include "cli_util.h"
#include "commands.h"
#include "lev_model.h"
#include "wave_forcing.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace wap::cli {

namespace {
struct DemoOptions {
  std::string out = "demo-out";
};

struct PaperSeaState {
  const char* name;
  double hs_wind;
};
constexpr PaperSeaState kTable1[] = {
    {"SS1a", 0.5}, {"SS1b", 0.672}, {"SS1c", 0.993}, {"SS2", 1.5}, {"SS3", 3.0}};
} // namespace

Action add_demo(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "The embedded default job: Table 1, LEV-model predictions, spectra and heave CSVs");
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  return [o]() {
    namespace fs = std::filesystem;
    fs::create_directories(o->out);
    std::ostringstream table;
    table << std::setprecision(8)
          << "case,Hs_S,Hs_W,E_total,lambda_E,f_eff,St_w,theta0_opt,CT_opt,CT_opt_ueff2\n";
    std::cout << "case   Hs_W    E_total  lambda_E  f_eff    St_w    theta0_opt  CT_opt  CT_ueff2\n";
    for (const auto& ss : kTable1) {
      WaveConfig c;
      c.hs_wind = ss.hs_wind;
      const WaveForcing w = make_wave_forcing(c);
      const LevPrediction lev = lev_model(w.St_w);
      table << ss.name << "," << c.hs_swell << "," << c.hs_wind << "," << w.E_total << ","
            << *w.lambda_E << "," << w.f_eff << "," << w.St_w << "," << lev.theta0_opt << ","
            << lev.CT_opt << "," << lev.CT_opt_ueff2 << "\n";
      std::cout << std::left << std::setw(7) << ss.name << std::setw(8) << num(c.hs_wind, 4)
                << std::setw(9) << num(w.E_total, 3) << std::setw(10) << num(*w.lambda_E, 3)
                << std::setw(9) << num(w.f_eff, 4) << std::setw(8) << num(w.St_w, 3)
                << std::setw(12) << num(lev.theta0_opt, 4) << std::setw(8) << num(lev.CT_opt, 3)
                << num(lev.CT_opt_ueff2, 3) << "\n";
      std::ostringstream spec;
      spec << std::setprecision(10) << "f,S_swell,S_wind,S_total\n";
      for (int i = 1; i <= 1000; ++i) {
        const double f = i / 1000.0;
        spec << f << "," << w.sea->find("swell")->density(f) << ","
             << w.sea->find("wind")->density(f) << "," << w.sea->density(f) << "\n";
      }
      write_file_atomic(fs::path(o->out) / ("spectrum_" + std::string(ss.name) + ".csv"),
                        spec.str());
      std::ostringstream heave;
      heave << std::setprecision(10) << "t,h_R1,h_R2,h_R3\n";
      std::vector<WaveForcing> r;
      for (int k = 1; k <= 3; ++k) {
        c.realization = k;
        r.push_back(make_wave_forcing(c));
      }
      for (int i = 0; i <= 3750; ++i) {
        const double t = 0.01 * i;
        heave << t;
        for (const auto& rk : r)
          heave << "," << rk.heave.at(t).h;
        heave << "\n";
      }
      write_file_atomic(fs::path(o->out) / ("heave_" + std::string(ss.name) + ".csv"),
                        heave.str());
    }
    std::cout << std::right;
    write_file_atomic(fs::path(o->out) / "table1.csv", table.str());
    std::cout << "wrote " << (fs::path(o->out) / "table1.csv").string()
              << " and the spectra and R1-R3 heave signals beside it\n";
    return 0;
  };
}

} // namespace wap::cli
