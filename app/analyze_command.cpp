// rheomap analyze DIR: fields.h5 and the damping, order parameters and phase in summary.json.
#include "app/analyze_command.hpp"

#include <cstdio>

#include "app/commands.hpp"
#include "maps/analysis/analyse_folder.hpp"

namespace rheomap {

int analyze_run_dir(const std::string& dir, const std::vector<std::string>& fields, bool quiet, OrderParameters* order) {
  RunSummary summary;
  RunAnalysis a;
  try {
    a = analyse_run_folder(dir, fields, summary);
  } catch (const AnalysisError& e) {
    std::fprintf(stderr, "rheomap analyze: %s\n", e.what());
    return 2;
  }
  if (order) *order = a.order;
  if (!quiet) {
    const DampingMeasures& d = a.damping;
    std::printf("%s: phase %s; dissipated %.4g +- %.2g J per cycle (cycles %d-%d, %s)", dir.c_str(), a.labelled() ? phase_name(a.phase).c_str() : "none",
                d.dissipated_per_cycle_J.mean, d.dissipated_per_cycle_J.spread, d.first_cycle, d.last_cycle,
                d.steady ? "steady" : "NOT steady");
    const CycleSeries& cs = d.series;
    if (d.psi && d.resting)
      std::printf("\n  psi %s (the bed rests on the floor)", psi_text(d).c_str());
    else if (d.psi)
      std::printf("\n  psi = %s (%s), eta = %.3g", psi_text(d).c_str(), d.psi_half_width ? "95 %" : "no interval",
                  *d.loss_factor);
    if (cs.psi && cs.psi_half_width)
      std::printf(" over cycles %d-%d (%s, period %d, %d batches, %.0f effective cycles)%s", cs.stationary_from_cycle,
                  cs.cycles - 1,
                  !cs.stationarity_judged ? "too short to judge stationarity"
                  : cs.stationary         ? "stationary"
                                          : "NOT stationary",
                  cs.period_cycles, cs.wall_work_J.batches, cs.wall_work_J.effective_samples,
                  cs.levels.two_levels ? "; two levels of wall work" : "");
    std::printf("\n  apparent mass %.4g kg (bed %.4g kg), phase lag %.3g rad\n", d.apparent_mass_kg.mean,
                summary.total_mass_kg().value_or(0.0), d.phase_lag_rad.mean);
    for (const auto& w : d.warnings) std::printf("  warning: %s\n", w.c_str());
  }
  return 0;
}

void add_analyze_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto fields = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("analyze", "Analyse a finished run: DIR/fields.h5, damping and phase in summary.json");
  cmd->add_option("dir", *dir, "Run folder")->required();
  cmd->add_option("--fields", *fields,
                  "Fields to list as asked for (all are written): packing_fraction, density, "
                  "velocity_x, velocity_z, speed, temperature")
      ->delimiter(',');
  cmd->add_flag("--quiet", *quiet, "Print nothing");
  cmd->callback([=] { set_exit_code(analyze_run_dir(*dir, *fields, *quiet)); });
}

}  // namespace rheomap
