// wap levbm: predictions of the LEV-based model (paper appendix) for given St_w.
#include "atomic_file.h"
#include "cli_util.h"
#include "commands.h"
#include "error.h"
#include "lev_model.h"

#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

namespace wap::cli {

namespace {
struct LevOptions {
  double st = 0.228;
  bool st_given = false;
  double from = 0.0, to = 0.5;
  int n = 51;
  std::string csv;
  bool json = false;
  LevModelParams params;
};
} // namespace

Action add_levbm(CLI::App& app) {
  auto o = std::make_shared<LevOptions>();
  CLI::App* cmd = app.add_subcommand(
      "levbm", "LEV-based model: theta0_opt and CT_opt (appendix form and (1 + hdot^2) weighted)");
  cmd->add_option("--st", o->st, "Irregular-wave Strouhal number St_w")
      ->check(in_range(0, 100))
      ->capture_default_str();
  cmd->add_option("--K", o->params.K, "LEV proportionality constant K")
      ->check(in_range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--theta-s", o->params.theta_s, "Leading-edge correction theta_s (rad)")
      ->check(in_range(-1.6, 1.6))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print JSON (an object, or an array with --csv range)");
  cmd->add_option("--from", o->from, "Range start St_w for --csv")
      ->check(in_range(0, 100))
      ->capture_default_str();
  cmd->add_option("--to", o->to, "Range end St_w for --csv")
      ->check(in_range(0, 100))
      ->capture_default_str();
  cmd->add_option("--n", o->n, "Points in the range (inclusive ends)")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  cmd->add_option("--csv", o->csv,
                  "Tabulate St_w from --from to --to into this CSV "
                  "(St_w, theta0_opt, CT_opt, CT_opt_ueff2)");
  return [o]() {
    auto to_json = [](const LevPrediction& p) {
      return nlohmann::json{{"St_w", p.St_w},
                            {"theta0_opt", p.theta0_opt},
                            {"CT_opt", p.CT_opt},
                            {"CT_opt_ueff2", p.CT_opt_ueff2}};
    };
    if (!o->csv.empty()) {
      if (!(o->to > o->from))
        throw InputError("--to must be greater than --from");
      std::ostringstream s;
      s << std::setprecision(10) << "St_w,theta0_opt,CT_opt,CT_opt_ueff2\n";
      nlohmann::json arr = nlohmann::json::array();
      for (int i = 0; i < o->n; ++i) {
        const double st = o->from + (o->to - o->from) * i / (o->n - 1);
        const LevPrediction p = lev_model(st, o->params);
        s << p.St_w << "," << p.theta0_opt << "," << p.CT_opt << "," << p.CT_opt_ueff2 << "\n";
        arr.push_back(to_json(p));
      }
      write_file_atomic(o->csv, s.str());
      if (o->json)
        std::cout << arr.dump(2) << "\n";
      else
        std::cout << "wrote " << o->n << " rows to " << o->csv << "\n";
      return 0;
    }
    const LevPrediction p = lev_model(o->st, o->params);
    if (o->json) {
      std::cout << to_json(p).dump(2) << "\n";
    } else {
      std::cout << "LEV-based model (K = " << num(o->params.K)
                << ", theta_s = " << num(o->params.theta_s) << ")\n"
                << "  St_w          " << num(p.St_w, 5) << "\n"
                << "  theta0_opt    " << num(p.theta0_opt, 5) << " rad ("
                << num(p.theta0_opt * 180.0 / 3.14159265358979323846, 4) << " deg)\n"
                << "  CT_opt        " << num(p.CT_opt, 4) << "   (appendix form)\n"
                << "  CT_opt_ueff2  " << num(p.CT_opt_ueff2, 4)
                << "   (weighted by 1 + hdot^2/U^2)\n";
    }
    return 0;
  };
}

} // namespace wap::cli
