// summary.json as someone else may have written it: read, and every accessor the maps, the report
// and sweep.csv use asked once. A summary of the wrong shape must read as missing values, never
// throw or crash.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "maps/analysis/run_summary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const fs::path file = fs::temp_directory_path() / ("rheomap_fuzz_summary_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  const auto s = rheomap::RunSummary::read(file);
  if (!s) return 0;
  (void)s->failed(), (void)s->error(), (void)s->status(), (void)s->analysed(), (void)s->phase(), (void)s->lid_contact();
  (void)s->psi(), (void)s->psi_half_width(), (void)s->psi_upper_bound(), (void)s->psi_reported(), (void)s->stop_reason();
  (void)s->cycles_run(), (void)s->judged_at_cycle(), (void)s->loss_factor(), (void)s->dissipated_per_cycle_J();
  (void)s->dissipated_over_cycles(), (void)s->gamma(), (void)s->shaking_strength(), (void)s->amplitude_m(), (void)s->frequency_hz();
  (void)s->energy_balance_residual(), (void)s->max_overlap_over_d(), (void)s->wall_s(), (void)s->drive_wall_s(), (void)s->dt_s();
  (void)s->total_mass_kg(), (void)s->process_cpu_s(), (void)s->started_from(), (void)s->warnings(), (void)s->stiffness_scale();
  (void)s->cycle_series(), (void)s->switches_level();
  for (const auto& name : rheomap::RunSummary::order_parameter_names()) (void)s->order_parameter(name);
  return 0;
}
