// rheomap analyze DIR
#include "analyze_command.hpp"

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "run_analysis.hpp"
#include "summary_json.hpp"

namespace rheomap {
namespace {
nlohmann::json mean_spread(const MeanSpread& m) { return {{"mean", m.mean}, {"spread", m.spread}, {"cycles", m.cycles}}; }
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
}  // namespace

int analyze_run_dir(const std::string& dir, const std::vector<std::string>& fields, bool quiet) {
  namespace fs = std::filesystem;
  auto fail = [](const std::string& m) {
    std::fprintf(stderr, "rheomap analyze: %s\n", m.c_str());
    return 2;
  };
  for (const auto& f : fields)
    if (std::find(kFieldNames.begin(), kFieldNames.end(), f) == kFieldNames.end()) {
      std::string known;
      for (const auto& k : kFieldNames) known += (known.empty() ? "" : ", ") + k;
      return fail("--fields: unknown field \"" + f + "\" (known: " + known + ")");
    }
  const fs::path summary_path = fs::path(dir) / "summary.json";
  nlohmann::json j;
  if (std::ifstream in(summary_path); in) {
    try {
      j = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      return fail(summary_path.string() + ": not valid JSON");
    }
  } else {
    return fail(summary_path.string() + ": missing (the run did not finish)");
  }
  RunAnalysis a;
  AnalysisOptions opt;
  try {
    const RunReader run((fs::path(dir) / "run.h5").string());
    a = analyse_run(run, opt);
    write_fields_h5((fs::path(dir) / "fields.h5").string(), a, opt);
  } catch (const h5::Error& e) {
    return fail(dir + ": " + e.what());
  }
  const DampingMeasures& d = a.damping;
  j["dissipated_per_cycle_J"] = d.dissipated_per_cycle_J.mean;
  j["damping"] = {{"cycles_used", {d.first_cycle, d.last_cycle}},
                  {"dissipated_per_cycle_J", mean_spread(d.dissipated_per_cycle_J)},
                  {"channels_per_cycle_J", mean_spread(d.channels_per_cycle_J)},
                  {"channels_vs_wall_work", d.channels_vs_work},
                  {"reference_energy_J", d.reference_energy_J},
                  {"equivalent_viscous_damping_N_s_m", d.equivalent_viscous_damping_N_s_m},
                  {"steady_state", d.steady},
                  {"steady_state_test", d.steady_test},
                  {"period_doubled", d.period_two},
                  {"period_doubling_test", d.period_two_test}};
  if (d.psi) {
    j["specific_damping_capacity"] = *d.psi;
    j["loss_factor"] = *d.loss_factor;
  } else {
    j["specific_damping_capacity"] = nullptr;
    j["loss_factor"] = nullptr;
    j["damping"]["specific_damping_capacity_undefined"] =
        "no drive: E_ref = 1/2 M (A omega)^2 is 0, so psi = dE / E_ref is undefined";
  }
  j["apparent_mass_kg"] = finite_or_null(d.apparent_mass_kg.mean);
  j["phase_lag_rad"] = finite_or_null(d.phase_lag_rad.mean);
  j["damping"]["apparent_mass_kg"] = mean_spread(d.apparent_mass_kg);
  j["damping"]["phase_lag_rad"] = mean_spread(d.phase_lag_rad);
  const OrderParameters& o = a.order;
  j["phase"] = a.phase;
  j["order_parameters"] = {{"gamma", o.gamma},
                           {"shaking_strength", o.shaking_strength},
                           {"flight_fraction", o.flight_fraction},
                           {"lid_contact_fraction", o.lid_contact_fraction},
                           {"phi_max", o.phi_max},
                           {"z_at_max_over_d", o.z_at_max_over_d},
                           {"phi_floor", o.phi_floor},
                           {"phi_lid", o.phi_lid},
                           {"convection", o.convection}, {"convection_noise", o.convection_noise},
                           {"undulation_over_d", o.undulation_over_d}};
  if (!fields.empty()) j["fields"] = fields;
  auto warnings = j.value("warnings", nlohmann::json::array());
  for (const auto& w : d.warnings) warnings.push_back(w);
  j["warnings"] = warnings;
  if (std::find(j["active"].begin(), j["active"].end(), "analysis") == j["active"].end()) j["active"].push_back("analysis");
  write_json_atomically(summary_path.string(), j);
  if (!quiet) {
    std::printf("%s: phase %s; dissipated %.4g +- %.2g J per cycle (cycles %d-%d, %s)", dir.c_str(), a.phase.c_str(),
                d.dissipated_per_cycle_J.mean, d.dissipated_per_cycle_J.spread, d.first_cycle, d.last_cycle,
                d.steady ? "steady" : "NOT steady");
    if (d.psi) std::printf("; psi = %.4g, eta = %.4g", *d.psi, *d.loss_factor);
    std::printf("\n  apparent mass %.4g kg (bed %.4g kg), phase lag %.3g rad\n", d.apparent_mass_kg.mean,
                j.value("total_mass_kg", 0.0), d.phase_lag_rad.mean);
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
  cmd->add_option("--fields", *fields, "Fields to list as asked for (all are written): packing_fraction, density, "
                                       "velocity_x, velocity_z, speed, temperature")->delimiter(',');
  cmd->add_flag("--quiet", *quiet, "Print nothing");
  cmd->callback([=] { set_exit_code(analyze_run_dir(*dir, *fields, *quiet)); });
}

}  // namespace rheomap
