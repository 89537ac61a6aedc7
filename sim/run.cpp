#include "run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "checkpoint.hpp"
#include "setup.hpp"

namespace rheomap {

const char* const kVersion = "0.1.0";

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<std::string> active_parts(const Scene& s, const ActiveTerms& t) {
  std::vector<std::string> a = {"hertz_normal"};
  if (s.pair.restitution < 1 || s.wall.restitution < 1) a.push_back("normal_damping");
  if (t.tangential) a.insert(a.end(), {"mindlin_tangential", "coulomb_sliding"});
  if (t.rolling) a.push_back("rolling_friction");
  if (t.rotation()) a.push_back("rotation");
  if (norm2(s.gravity_m_s2) > 0) a.push_back("gravity");
  if (s.driven()) a.push_back("drive");
  if (s.fill == "random") a.push_back("settling");
  return a;
}

EnergyLedger minus(const EnergyLedger& a, const EnergyLedger& b) {
  EnergyLedger d = a;
  d.wall_work_J -= b.wall_work_J;
  d.normal_damping_J -= b.normal_damping_J;
  d.tangential_damping_J -= b.tangential_damping_J;
  d.sliding_J -= b.sliding_J;
  d.rolling_J -= b.rolling_J;
  d.tangential_stiffening_J -= b.tangential_stiffening_J;
  for (int w = 0; w < kWalls; ++w) {
    d.wall_work_by_wall_J[w] -= b.wall_work_by_wall_J[w];
    d.wall_impulse_Ns[w] -= b.wall_impulse_Ns[w];
  }
  return d;
}

// A state that no further step can mend: NaN or a sphere outside the box.
std::string broken_state(const System& sys) {
  const double zb = sys.box.z_m(sys.t_s);
  for (std::size_t k = 0; k < sys.p.n; ++k) {
    const double x = sys.p.x[k], y = sys.p.y[k], z = sys.p.z[k] - zb;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(sys.p.vx[k]) ||
        !std::isfinite(sys.p.vy[k]) || !std::isfinite(sys.p.vz[k]))
      return "a sphere's state became NaN at t = " + std::to_string(sys.t_s) +
             " s; use a smaller time step (numerics.step_scale) or stiffer spheres (numerics.stiffness_scale)";
    const Vec3 L = sys.box.size_m;
    if (x < 0 || y < 0 || z < 0 || x > L.x || y > L.y || z > L.z)
      return "a sphere left the box at t = " + std::to_string(sys.t_s) +
             " s; use a smaller time step or stiffer walls (numerics.stiffness_scale)";
  }
  return "";
}
}  // namespace

double balance_residual(const StoredEnergy& a, const StoredEnergy& b, const EnergyLedger& L, double scale_J) {
  const double scale = std::max(std::fabs(L.wall_work_J), scale_J);
  if (scale <= 0) return 0;
  return std::fabs(b.total_J() - a.total_J() - L.wall_work_J + L.dissipated_J() - L.tangential_stiffening_J) / scale;
}

RunResult run_scene(const Scene& s, const RunOptions& opt) {
  RunResult r;
  const auto wall_t0 = Clock::now();
  r.time_step = choose_time_step(s, drive_impact_speed_m_s(s));
  const double dt = r.time_step.dt_s;
  const double period = 1.0 / s.frequency_hz;
  const long n_steps = std::max(1L, std::lround(s.cycles * period / dt));
  // The drive starts at top dead centre (z = A, velocity 0) with the bed lifted by A: switching
  // it on is then a jump in acceleration, not a velocity shock into the resting bed.
  const double t_start = s.driven() ? 0.25 * period : 0.0;
  const double record_start = t_start + (s.cycles - s.record_cycles) * period;
  auto step_at = [&](double t) { return std::lround((t - t_start) / dt); };
  const std::string checkpoint = opt.out_dir.empty() ? "" : opt.out_dir + "/checkpoint.bin";

  DriveLoop loop;
  System sys;
  if (opt.resume) {
    sys = read_checkpoint(checkpoint, s, dt, loop, r);
  } else {
    FillOptions fill_opt = opt.fill;
    if (opt.progress && !fill_opt.progress)
      fill_opt.progress = [&](double t, double ratio) {
        opt.progress({"settling", t, s.settle_max_s, seconds_since(wall_t0), seconds_since(wall_t0), 0, ratio,
                      s.settle_energy_ratio, settle_min_time_s(s)});
      };
    fill_opt.threads = opt.threads;
    sys = make_system(s, initial_spheres(s, fill_opt, r.fill), dt);
    sys.threads = opt.threads;
  }
  r.threads = sys.threads;
  sys.box.amplitude_m = s.amplitude_m;
  sys.box.frequency_hz = s.frequency_hz;
  if (!opt.resume) {
    sys.t_s = t_start;
    for (std::size_t k = 0; k < sys.p.n; ++k) sys.p.z[k] += sys.box.z_m(t_start);
    loop.next_frame = s.record_cycles > 0 ? step_at(record_start + period / s.frames_per_cycle) : -1;
    loop.next_cycle = step_at(t_start + period);
  }
  r.particles = sys.p.n;
  r.total_mass_kg = sys.total_mass_kg();
  r.active = active_parts(s, sys.terms);
  const std::size_t n = sys.p.n;

  std::unique_ptr<RunFileWriter> file;
  if (!opt.out_dir.empty()) {
    // Created only now: bad input (the fill included) leaves no folder behind.
    std::filesystem::create_directories(opt.out_dir);
    std::filesystem::remove(opt.out_dir + "/summary.json");  // a run in progress has none
    if (opt.resume) {
      file = std::make_unique<RunFileWriter>(opt.out_dir + "/run.h5", sys.terms.rotation(), loop.rows);
    } else {
      std::filesystem::remove(checkpoint);  // another run's
      RunFileHeader h{s.text, s.source, s.file_text, s.overrides, kVersion, dt, s.amplitude_m, s.frequency_hz, s.frames_per_cycle, record_start,
                      t_start, sys.terms.rotation(), {}};
      h.radius_m.resize(n);
      for (std::size_t k = 0; k < n; ++k) h.radius_m[sys.p.id[k]] = sys.p.radius[k];
      file = std::make_unique<RunFileWriter>(opt.out_dir + "/run.h5", h);
    }
  }

  // The ledger's scale is at least the work of lifting the bed by a diameter: a bed at rest or
  // riding the floor has little net wall work or kinetic energy to compare with.
  const double lift_one_diameter_J = r.total_mass_kg * norm(s.gravity_m_s2) * s.mean_diameter_m();
  const long frames_total = static_cast<long>(s.record_cycles) * s.frames_per_cycle;
  auto& [first_step, next_sample, sample_index, frame_index, next_frame, cycle, next_cycle, at_cycle_start,
         frame_times, rows, wall_before_s, drive_wall_before_s] = loop;
  std::vector<float> pos(3 * n), vel(3 * n), ang(sys.terms.rotation() ? 3 * n : 0);
  const auto t_drive = Clock::now();
  auto last_report = t_drive, last_checkpoint = t_drive;
  const long resumed_at = first_step;

  for (long step = first_step; step <= n_steps; ++step) {
    sys.forces_and_kick();
    if (sys.ledger.max_overlap_over_d > s.max_overlap_over_d) {
      char b[400];
      std::snprintf(b, sizeof b,
                    "an overlap reached %.2f %% of d at t = %.6f s, beyond numerics.max_overlap_over_d = %g %%: the "
                    "contacts are too soft for this drive; raise numerics.stiffness_scale (or leave it automatic, "
                    "0) or use a smaller numerics.overlap_target_over_d",
                    100 * sys.ledger.max_overlap_over_d, sys.t_s, 100 * s.max_overlap_over_d);
      r.status = "failed";
      r.error = b;
      break;
    }
    const bool sample = step == next_sample || step == n_steps;
    if (sample) {
      const StoredEnergy e = sys.stored_energy();
      if (step == 0) r.stored_start = e;
      r.stored_end = e;
      r.max_kinetic_J = std::max(r.max_kinetic_J, e.kinetic_J + e.rotational_J);
      if (file) file->append_energy({sys.t_s, sys.box.z_m(sys.t_s), sys.box.vz_m_s(sys.t_s), e, sys.ledger});
      next_sample = step_at(t_start + ++sample_index * period / s.energy_samples_per_cycle);
      std::string broken = broken_state(sys);
      const double running = balance_residual(r.stored_start, e, sys.ledger, std::max(r.max_kinetic_J, lift_one_diameter_J));
      if (running > r.max_running_residual) r.max_running_residual = running, r.max_running_residual_t_s = sys.t_s;
      if (broken.empty() && running > s.max_energy_residual) {
        char b[320];
        std::snprintf(b, sizeof b,
                      "the energy ledger no longer closes at t = %.6f s: residual %.3g, above numerics.max_energy_residual = %g; "
                      "the contacts are not resolved: use a smaller time step (numerics.step_scale, or numerics.dt_s "
                      "where it is set)",
                      sys.t_s, running, s.max_energy_residual);
        broken = b;
      }
      if (!broken.empty()) {
        r.status = "failed";
        r.error = broken;
        break;
      }
    }
    if (step == next_frame && frame_index <= frames_total) {
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t o = 3 * static_cast<std::size_t>(sys.p.id[k]);
        const Vec3 v = sys.synced_velocity(k);
        pos[o] = static_cast<float>(sys.p.x[k]);
        pos[o + 1] = static_cast<float>(sys.p.y[k]);
        pos[o + 2] = static_cast<float>(sys.p.z[k]);
        vel[o] = static_cast<float>(v.x);
        vel[o + 1] = static_cast<float>(v.y);
        vel[o + 2] = static_cast<float>(v.z);
        if (!ang.empty()) {
          const Vec3 w = sys.synced_angular_velocity(k);
          ang[o] = static_cast<float>(w.x);
          ang[o + 1] = static_cast<float>(w.y);
          ang[o + 2] = static_cast<float>(w.z);
        }
      }
      if (file) file->append_frame(sys.t_s, sys.box.z_m(sys.t_s), sys.box.vz_m_s(sys.t_s), pos, vel, ang);
      frame_times.push_back(sys.t_s);
      ++frame_index;
      next_frame = step_at(record_start + frame_index * period / s.frames_per_cycle);
    }
    if (step == next_cycle && cycle < s.cycles) {
      const EnergyLedger d = minus(sys.ledger, at_cycle_start);
      CycleRecord c{cycle, t_start + cycle * period, d.wall_work_J, d.normal_damping_J, d.tangential_damping_J, d.sliding_J,
                    d.rolling_J, sys.ledger.max_overlap_over_d};
      r.cycles.push_back(c);
      if (file) file->append_cycle(c);
      r.max_overlap_over_d = std::max(r.max_overlap_over_d, sys.ledger.max_overlap_over_d);
      r.max_wall_overlap_over_d = std::max(r.max_wall_overlap_over_d, sys.ledger.max_wall_overlap_over_d);
      sys.ledger.max_overlap_over_d = 0;  // per-cycle maxima
      r.max_pair_overlap_over_d = std::max(r.max_pair_overlap_over_d, sys.ledger.max_pair_overlap_over_d);
      sys.ledger.max_wall_overlap_over_d = 0;
      sys.ledger.max_pair_overlap_over_d = 0;
      at_cycle_start = sys.ledger;
      next_cycle = step_at(t_start + ++cycle * period + period);
    }
    if (step == n_steps) break;
    sys.drift();
    if (opt.progress && (step & 1023) == 0 && seconds_since(last_report) > 1.0) {
      last_report = Clock::now();
      const double w = seconds_since(t_drive);
      opt.progress({"driving", sys.t_s, n_steps * dt, wall_before_s + seconds_since(wall_t0), drive_wall_before_s + w,
                    w > 0 ? n * double(step - resumed_at) / w : 0});
    }
    if (file && opt.checkpoint_every_s > 0 && (step & 255) == 0 && seconds_since(last_checkpoint) > opt.checkpoint_every_s) {
      last_checkpoint = Clock::now();
      DriveLoop at = loop;
      at.step = step + 1;
      at.rows = file->rows();
      at.wall_s = wall_before_s + seconds_since(wall_t0);
      at.drive_wall_s = drive_wall_before_s + seconds_since(t_drive);
      file->flush();  // the checkpoint never counts rows the file may not hold
      write_checkpoint(checkpoint, s, sys, at, r);
    }
  }
  r.steps = sys.steps;
  r.neighbour_list_builds = sys.nlist.builds;
  r.drive_wall_s = drive_wall_before_s + seconds_since(t_drive);
  r.wall_s = wall_before_s + seconds_since(wall_t0);
  r.particle_steps_per_s = r.drive_wall_s > 0 ? double(n) * r.steps / r.drive_wall_s : 0;
  r.totals = sys.ledger;
  r.max_overlap_over_d = std::max(r.max_overlap_over_d, sys.ledger.max_overlap_over_d);
  r.max_wall_overlap_over_d = std::max(r.max_wall_overlap_over_d, sys.ledger.max_wall_overlap_over_d);
  r.totals.max_overlap_over_d = r.max_overlap_over_d;
  r.totals.max_wall_overlap_over_d = r.max_wall_overlap_over_d;
  r.max_pair_overlap_over_d = std::max(r.max_pair_overlap_over_d, sys.ledger.max_pair_overlap_over_d);
  r.totals.max_pair_overlap_over_d = r.max_pair_overlap_over_d;
  r.energy_balance_residual =
      balance_residual(r.stored_start, r.stored_end, r.totals, std::max(r.max_kinetic_J, lift_one_diameter_J));
  r.frames = static_cast<long>(frame_times.size());

  // Mean wall work over the recorded cycles.
  double w = 0;
  int nc = 0;
  for (const auto& c : r.cycles)
    if (c.index >= s.cycles - s.record_cycles) {
      w += c.wall_work_J;
      ++nc;
    }
  r.dissipated_per_cycle_J = nc ? w / nc : 0;

  // Hertz's largest overlap at the largest impact speeds seen, scaled and real moduli.
  // Each kind of contact at its own largest impact speed (a binary-impact check, strict) ...
  const HertzOverlap own = hertz_overlap_over_d(s, s.stiffness_scale, r.totals.max_pair_impact_m_s, r.totals.max_wall_impact_m_s);
  r.hertz_pair_overlap_over_d = own.pair_over_d;
  r.hertz_wall_overlap_over_d = own.wall_over_d;
  // ... and the bound the summary states: the scene's materials (the softer pairing) at the
  // largest impact speed any contact saw. A landing bed presses its bottom layer into the floor
  // with the momentum of the column above, which no binary impact at the wall's own speed gives.
  const double fastest = std::max(r.totals.max_pair_impact_m_s, r.totals.max_wall_impact_m_s);
  r.hertz_overlap_over_d = hertz_overlap_over_d(s, s.stiffness_scale, fastest, fastest).largest();
  r.hertz_overlap_real_over_d = hertz_overlap_over_d(s, 1.0, fastest, fastest).largest();

  if (file) {
    file->flush();
    file.reset();
    std::filesystem::remove(checkpoint);  // the run is over: nothing to resume
    write_xdmf(opt.out_dir + "/run.xdmf", "run.h5", frame_times, n, sys.terms.rotation());
  }
  return r;
}

}  // namespace rheomap
