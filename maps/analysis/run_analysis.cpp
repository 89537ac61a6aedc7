#include "maps/analysis/run_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "maps/analysis/analysis_request.hpp"
#include "maps/analysis/body_order.hpp"
#include "maps/analysis/roll_modes.hpp"
#include "maps/analysis/surface_waves.hpp"
#include "sim/drive.hpp"
#include "sim/h5.hpp"
#include "sim/particles.hpp"
#include "sim/run_control.hpp"
#include "sim/scene_schema.hpp"

namespace rheomap {

const std::vector<std::string> kFieldNames = {"packing_fraction", "density", "velocity_x", "velocity_z", "speed", "temperature"};

namespace {

std::vector<double> speed_of(const cg::Fields& f) {
  std::vector<double> s(f.vx_m_s.size());
  for (std::size_t k = 0; k < s.size(); ++k) s[k] = std::hypot(f.vx_m_s[k], f.vz_m_s[k]);
  return s;
}
}  // namespace

int phase_bin(double phase_rad, int bins, int frames_per_cycle) {
  // Frames sit at phases pi/2 + 2 pi j / fpc, on the bins' edges when fpc is a multiple of the bin
  // count, where rounding puts two frames in one bin and none in the next; edges shifted by half a
  // frame spacing put every frame inside a bin.
  const double shift = 0.5 * bins / std::max(1, frames_per_cycle);
  const double u = phase_rad / (2 * std::numbers::pi) * bins + shift;
  return ((static_cast<int>(std::floor(u)) % bins) + bins) % bins;
}

const std::vector<double>& field_by_name(const cg::Fields& f, const std::string& name) {
  static thread_local std::vector<double> derived;
  if (name == "packing_fraction") return f.packing_fraction;
  if (name == "density") return f.density_kg_m3;
  if (name == "velocity_x") return f.vx_m_s;
  if (name == "velocity_z") return f.vz_m_s;
  if (name == "temperature") return f.temperature_m2_s2;
  if (name == "speed") return derived = speed_of(f);
  throw std::invalid_argument("unknown field \"" + name + "\"");
}

namespace {
// The surface along x (bins of 2 d) of one frame: the height under which 90 % of a bin's spheres
// lie, about its mean over x.
std::vector<double> surface_heights(const RunFrame& f, std::size_t particles, double box_x_m, int hx) {
  std::vector<std::vector<double>> heights(hx);
  for (std::size_t p = 0; p < particles; ++p) {
    const int i = std::clamp(static_cast<int>(f.position[3 * p] / box_x_m * hx), 0, hx - 1);
    heights[i].push_back(f.position[3 * p + 2] - f.box_z_m);
  }
  std::vector<double> h(hx, 0.0);
  double mean = 0;
  for (int i = 0; i < hx; ++i) {
    auto& v = heights[i];
    if (!v.empty()) {
      std::nth_element(v.begin(), v.begin() + static_cast<long>(0.9 * (v.size() - 1)), v.end());
      h[i] = v[static_cast<std::size_t>(0.9 * (v.size() - 1))];
    }
    mean += h[i] / hx;
  }
  for (double& x : h) x -= mean;
  return h;
}

// The packing-fraction profile phi(z): its peak from the time average; its lowest height from the
// bins over the period, because a bouncing bed's time average also floats while the bed itself
// touches down once a cycle (or once in two). A Leidenfrost cluster floats at every phase. And the
// granular temperature's trend towards the lid: a gas heated by the lid is hotter there than in the
// cluster, one that only rises from the floor cools on its way up.
void profile_order(const cg::PlaneCells& cells, const cg::Fields& time_averaged, const std::vector<cg::FieldSums>& period_bins,
                   double d, double box_z_m, OrderParameters& o) {
  const auto profile = cg::profile_over_x(cells, time_averaged.packing_fraction);
  int kmax = 0;
  for (int k = 0; k < cells.nz; ++k)
    if (profile[k] > profile[kmax]) kmax = k;
  o.phi_max = profile[kmax];
  o.z_at_max_over_d = cells.z_m(kmax) / d;
  for (const auto& sums : period_bins) {
    if (sums.frames == 0) continue;  // a bin the recording did not reach
    const auto prof = cg::profile_over_x(cells, cg::fields_from(cells, sums).packing_fraction);
    if (std::isnan(prof[0]) && std::isnan(prof[cells.nz - 1])) continue;  // an empty bin
    int kb = 0;
    for (int k = 0; k < cells.nz; ++k)
      if (prof[k] > prof[kb]) kb = k;
    o.z_at_max_over_d = std::min(o.z_at_max_over_d, cells.z_m(kb) / d);
  }
  const auto temperature = cg::profile_over_x(cells, time_averaged.temperature_m2_s2, &time_averaged.density_kg_m3);
  const auto density = cg::profile_over_x(cells, time_averaged.density_kg_m3);
  double lid_t = 0, lid_w = 0;
  for (int k = 0; k < cells.nz; ++k)
    if (cells.z_m(k) > box_z_m - d && !std::isnan(temperature[k]) && density[k] > 0)
      lid_t += temperature[k] * density[k], lid_w += density[k];
  const double peak_t = temperature[kmax];
  o.lid_temperature_ratio = lid_w > 0 && peak_t > 0 ? lid_t / lid_w / peak_t : 0.0;
}

// Rolls: horizontal Fourier modes of the mean vertical velocity in the dense rows, against the
// thermal speed (after Rivas et al.).
void roll_order(const cg::PlaneCells& cells, const RunAnalysis& a, const std::vector<std::vector<cg::FieldSums>>& part_bins,
                double d, const AnalysisOptions& opt, OrderParameters& o) {
  // Each mode is taken within each drive-phase bin (its row mean removed) and averaged over the bins
  // with equal weight: rolls persist at every phase and survive the average, while a bouncing bed's
  // edges, which fill some bins' cells and not others', would pass for rolls in one average of all frames. Only the interior counts (>= 3 d from the side walls): friction at the side walls drives a
  // down-flow along them in every shaken bed, which is not buoyancy convection.
  const int i_lo = std::min(cells.nx / 4, static_cast<int>(std::ceil(3 * d / cells.dx)));
  const int i_hi = cells.nx - i_lo;
  // And only rows inside the dense cluster at every drive phase (phi >= 0.8 of each bin's peak):
  // the cluster's edges move with the bounce and their mean flow is not rolls.
  constexpr double kBulk = 0.8;
  std::vector<char> bulk_row(cells.nz, 1);
  for (const auto& b : a.phase_binned) {
    const auto prof = cg::profile_over_x(cells, b.packing_fraction);
    double peak = 0;
    for (double v : prof)
      if (v > peak) peak = v;
    for (int k = 0; k < cells.nz; ++k) bulk_row[k] &= prof[k] >= kBulk * peak;
  }
  // Eroded by the kernel's reach: even inside that band, within one phase bin the rows next to its
  // edges fill while spheres rain onto the cluster or drop from it, which biases their mean velocity.
  const int erode = static_cast<int>(std::ceil(opt.kernel_width_over_d * 3 * d / cells.dz));
  std::vector<char> eroded(cells.nz, 0);
  for (int k = 0; k < cells.nz; ++k) {
    bool all = true;
    for (int q = k - erode; q <= k + erode && all; ++q) all = q >= 0 && q < cells.nz && bulk_row[q];
    eroded[k] = all;
  }
  bulk_row.swap(eroded);
  std::vector<std::array<std::complex<double>, 5>> parts;
  for (const auto& pb : part_bins) {
    std::vector<cg::Fields> f;
    for (const auto& b : pb) f.push_back(cg::fields_from(cells, b));
    parts.push_back(roll_modes(f, bulk_row, i_lo, i_hi));
  }
  double temp = 0, wsum = 0;
  for (int k = 0; k < cells.nz; ++k)
    for (int i = 0; i < cells.nx; ++i) {
      const double t = a.time_averaged.temperature_m2_s2[k * cells.nx + i], w = a.time_averaged.density_kg_m3[k * cells.nx + i];
      if (bulk_row[k] && !std::isnan(t)) temp += t * w, wsum += w;
    }
  const RollEstimate rolls = roll_estimate(parts);
  // Persistent rolls are the same pattern in both halves of the recording; noise is not.
  std::array<std::complex<double>, 5> first{}, second{};
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (int q = 1; q <= 4; ++q) (2 * p < parts.size() ? first : second)[q] += parts[p][q];
  double cross = 0, n1 = 0, n2 = 0;
  for (int q = 1; q <= 4; ++q)
    cross += std::real(first[q] * std::conj(second[q])), n1 += std::norm(first[q]), n2 += std::norm(second[q]);
  o.convection_persistence = n1 > 0 && n2 > 0 ? cross / std::sqrt(n1 * n2) : 0.0;
  const double thermal = wsum > 0 && temp > 0 ? std::sqrt(temp / wsum) : 0.0;
  o.convection = thermal > 0 ? rolls.amplitude_m_s / thermal : 0.0;
  o.convection_noise = thermal > 0 ? rolls.noise_m_s / thermal : 0.0;
}

// Flight and lid contact from the walls' impulses over the cycles analysed.
void flight_and_lid(const RunReader& run, const DampingMeasures& damping, double g, OrderParameters& o) {
  const Scene& s = run.scene();
  const auto t = run.energy("time_s");
  const auto imp = run.energy("wall_impulse_Ns");
  const double M = run.total_mass_kg(), period = 1.0 / s.drive.frequency_hz;
  const double t0 = run.drive_start_s() + damping.first_cycle * period,
               t1 = run.drive_start_s() + (damping.last_cycle + 1) * period;
  const auto work = run.energy("wall_work_by_wall_J");  // samples x 6, cumulative
  int off = 0, samples = 0;
  double lid_work = 0, wall_work = 0;
  std::vector<double> lid_per_cycle(damping.last_cycle - damping.first_cycle + 1, 0.0);
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double tm = 0.5 * (t[k] + t[k - 1]);
    if (tm < t0 || tm >= t1) continue;
    const double floor_f =
        (imp[(k * kWalls + kFloorWall) * 3 + 2] - imp[((k - 1) * kWalls + kFloorWall) * 3 + 2]) / (t[k] - t[k - 1]);
    off += floor_f < kFlightForceOverWeight * M * g;
    ++samples;
    const int c = std::min(static_cast<int>((tm - t0) / period), static_cast<int>(lid_per_cycle.size()) - 1);
    lid_per_cycle[c] += std::fabs(imp[(k * kWalls + kLidWall) * 3 + 2] - imp[((k - 1) * kWalls + kLidWall) * 3 + 2]);
    for (int w = 0; w < kWalls; ++w) {
      const double dw = work[k * kWalls + w] - work[(k - 1) * kWalls + w];
      wall_work += dw;
      if (w == kLidWall) lid_work += dw;
    }
  }
  // The lid's impulse against the impulse that would stop the bed at the box's peak speed: a slab
  // that strikes the lid takes ~1 of it, a gas tail ~0.01.
  const double m_a_omega = M * s.drive.amplitude_m * drive::omega_rad_s(s.drive.frequency_hz);
  double lid_sum = 0;
  for (double x : lid_per_cycle) lid_sum += x;
  o.lid_impulse = m_a_omega > 0 && !lid_per_cycle.empty() ? lid_sum / lid_per_cycle.size() / m_a_omega : 0.0;
  o.lid_power_share = std::fabs(wall_work) > 0 ? lid_work / wall_work : 0.0;
  o.flight_fraction = samples ? static_cast<double>(off) / samples : 0;
  int lid_cycles = 0;
  for (double x : lid_per_cycle) lid_cycles += x > 0.01 * M * g * period;
  o.lid_contact_fraction = lid_per_cycle.empty() ? 0 : static_cast<double>(lid_cycles) / lid_per_cycle.size();
}

}  // namespace

RunAnalysis analyse_run(const RunReader& run, const AnalysisOptions& opt) {
  RunAnalysis a;
  const Scene& s = run.scene();
  if (run.frames() == 0 || s.drive.record_cycles == 0) throw h5::Error("the run has no recorded cycles to analyse");
  a.damping = damping_measures(run, opt.judged_cycles);
  if (s.host.present()) a.host_response = measure_host_response(run, opt.judged_cycles);
  const double d = s.particles.mean_diameter_m();
  const cg::PlaneCells cells =
      cg::cells_for_box(s.container.size_m.x, s.container.size_m.y, s.container.size_m.z, opt.cell_over_d * d);
  const cg::CoarseGrainer<cg::GaussianKernel> cg(cells, cg::GaussianKernel{opt.kernel_width_over_d * d});
  cg::FieldSums all;
  all.resize(cells.cells());
  std::vector<cg::FieldSums> bins(opt.phase_bins);
  for (auto& b : bins) b.resize(cells.cells());
  // The same bins for each quarter of the recording: independent estimates of the mean flow.
  constexpr int kParts = 4;
  std::vector<std::vector<cg::FieldSums>> part_bins(kParts, bins);
  // And bins over the motion's period, for where the bed comes to the floor and lid: a bed that
  // lands every second cycle is over a dilute floor in every bin of one cycle's phase. Two cycles
  // only where the wall work says so: the bins' noise doubles, and a floating cluster's floor
  // layer sits near the threshold.
  const int period_cycles = a.damping.motion_period_cycles();
  BodyOrderSums body(run.radius_m(), s.container.size_m.x, s.container.size_m.z, s.container.size_m.x * s.container.size_m.y,
                     period_cycles * opt.phase_bins);
  std::vector<cg::FieldSums> period_bins(static_cast<std::size_t>(period_cycles) * opt.phase_bins, bins[0]);
  const double omega = drive::omega_rad_s(s.drive.frequency_hz);
  const double rho = s.material(s.particles.material).density_kg_m3;
  // Surface heights along x, in bins of 2 d.
  const int hx = std::max(4, static_cast<int>(s.container.size_m.x / (2 * d)));
  std::vector<std::vector<double>> surface;  // h(x) of each frame, about its mean over x
  for (std::size_t k = 0; k < run.frames(); ++k) {
    const RunFrame f = run.frame(k);
    const cg::SphereFrame sf{f.position.data(), f.velocity.data(), run.radius_m().data(), run.particles(), f.box_z_m, rho, f.box_vz_m_s};
    cg::FieldSums one;
    one.resize(cells.cells());
    cg.accumulate(sf, one);
    all.add(one);
    const int b = phase_bin(std::fmod(omega * f.t_s, 2 * std::numbers::pi), opt.phase_bins, run.frames_per_cycle());
    bins[b].add(one);
    part_bins[std::min<std::size_t>(kParts - 1, kParts * k / run.frames())][b].add(one);
    const double period_phase = std::fmod(omega * f.t_s, 2 * std::numbers::pi * period_cycles) / period_cycles;
    const int period_bin = phase_bin(period_phase, period_cycles * opt.phase_bins, period_cycles * run.frames_per_cycle());
    period_bins[period_bin].add(one);
    body.add(f, period_bin);
    surface.push_back(surface_heights(f, run.particles(), s.container.size_m.x, hx));
  }
  a.time_averaged = cg::fields_from(cells, all);
  for (const auto& b : bins) a.phase_binned.push_back(cg::fields_from(cells, b));
  for (const auto& b : period_bins) a.period_binned.push_back(cg::fields_from(cells, b));

  // Order parameters.
  OrderParameters& o = a.order;
  const double g = norm(s.gravity_m_s2);
  o.gamma = s.drive.driven() ? drive::gamma(s.drive.amplitude_m, s.drive.frequency_hz, g) : 0.0;
  o.shaking_strength = s.drive.driven() ? drive::shaking_strength(s.drive.amplitude_m, s.drive.frequency_hz, g, d) : 0.0;
  o.box_height_over_d = s.container.size_m.z / d;
  o.undulation_over_d = wave_amplitude(std::move(surface)) / d;
  profile_order(cells, a.time_averaged, period_bins, d, s.container.size_m.z, o);
  o.period_cycles = period_cycles;
  o.collective_motion = body.collective_motion();
  const double box_speed_m_s = s.drive.amplitude_m * drive::omega_rad_s(s.drive.frequency_hz);
  o.column_wave = box_speed_m_s > 0 ? body.column_wave_m_s() / box_speed_m_s : 0.0;
  o.phi_floor = body.floor_layer_phi();
  o.phi_lid = body.lid_layer_phi();
  roll_order(cells, a, part_bins, d, opt, o);
  flight_and_lid(run, a.damping, g, o);
  a.phase = classify_phase(o);
  if (!(g > 0))
    a.unlabelled_why = "no gravity: the phase rules read a bed under gravity, so this bed has no label";
  else if (std::fabs(s.gravity_m_s2.z) < (1 - 1e-9) * g)
    a.unlabelled_why = "gravity is not along the drive (z): the phase rules do not describe this bed, so it has no label";
  return a;
}

AnalysisRequest analysis_request(const Scene& s) {
  AnalysisRequest r;
  r.analyze = s.request<bool>(request_keys::kAnalyze);
  r.fields = s.request<std::vector<std::string>>(request_keys::kFields);
  for (const auto& f : r.fields)
    if (std::find(kFieldNames.begin(), kFieldNames.end(), f) == kFieldNames.end())
      throw SceneError(s.source + ": " + request_keys::kFields + ": unknown field \"" + f + "\"");
  return r;
}

}  // namespace rheomap
