#include "sim/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "sim/checkpoint.hpp"
#include "sim/cycle_books.hpp"
#include "sim/drive.hpp"
#include "sim/drive_loop.hpp"
#include "sim/energy_watch.hpp"
#include "sim/frame_recorder.hpp"
#include "sim/process_cpu.hpp"
#include "sim/run_checks.hpp"
#include "sim/setup.hpp"

namespace rheomap {

const char* const kVersion = "0.1.0";

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<std::string> active_parts(const Scene& s, const ActiveTerms& t) {
  std::vector<std::string> a = {"hertz_normal"};
  if (s.contact.pair.restitution < 1 || s.contact.wall.restitution < 1) a.push_back("normal_damping");
  if (t.tangential) a.insert(a.end(), {"mindlin_tangential", "coulomb_sliding"});
  if (t.rolling) a.push_back("rolling_friction");
  if (t.rotation()) a.push_back("rotation");
  if (norm2(s.gravity_m_s2) > 0) a.push_back("gravity");
  if (s.drive.driven()) a.push_back("drive");
  if (s.particles.fill == "random" && s.particles.start_from.empty()) a.push_back("settling");
  return a;
}

long first_frame_step(const Scene& s, const DriveSchedule& d) {
  return s.drive.record_cycles > 0 ? d.step_at(d.record_start + d.period / s.recording.frames_per_cycle) : -1;
}

// A fresh run: the settled bed (or the cached one, or a warm start's), lifted by the drive's top dead centre.
System settled_system(const Scene& s, const RunOptions& opt, const DriveSchedule& d, DriveLoop& loop, RunResult& r,
                      Clock::time_point wall_t0) {
  FillOptions fill_opt = opt.fill;
  if (opt.progress && !fill_opt.progress)
    fill_opt.progress = [&](double t, double ratio) {
      opt.progress({"settling", t, s.particles.settle_max_s, seconds_since(wall_t0), seconds_since(wall_t0), 0, ratio,
                    s.particles.settle_energy_ratio, settle_min_time_s(s)});
    };
  fill_opt.threads = opt.threads;
  System sys = make_system(
      s, s.particles.start_from.empty() ? initial_spheres(s, fill_opt, r.fill) : warm_start_spheres(s, r.warm_start), d.dt);
  sys.threads = opt.threads;
  sys.box.amplitude_m = s.drive.amplitude_m;
  sys.box.frequency_hz = s.drive.frequency_hz;
  sys.t_s = d.t_start;
  if (s.host.present()) {  // at rest where the spring holds the bed's weight as well
    HostMotion& m = sys.box.motion;
    m = HostMotion{};
    m.z_m = m.z_before_m = sys.total_mass_kg() * s.gravity_m_s2.z / s.host.stiffness_N_m();
  }
  for (std::size_t k = 0; k < sys.p.n; ++k) sys.p.z[k] += sys.box.synced_z_m(d.t_start);
  loop.end_cycle = s.drive.cycles;
  loop.next_frame = first_frame_step(s, d);
  loop.next_cycle = d.step_at(d.t_start + d.period);
  return sys;
}

// Run control at a cycle's close: once psi is known (or the bed rests), the run records
// drive.record_cycles more cycles, inside the same stationary window, and ends.
void apply_run_control(const Scene& s, double reference_energy_J, const RunResult& r, DriveLoop& loop, DriveSchedule& d,
                       RunFileWriter* file) {
  const StopReason why =
      s.host.present() ? judge_host_stop(r.cycles, s.run_control) : judge_stop(r.cycles, reference_energy_J, s.run_control);
  if (why == StopReason::Running) return;
  loop.stop = why;
  loop.judged_at_cycle = loop.cycle;
  const int end = std::min(s.drive.cycles, loop.cycle + s.drive.record_cycles);
  if (end >= loop.end_cycle) return;  // the recording has begun: the run ends where it was to
  loop.end_cycle = end;
  d = make_schedule(s, d.dt, end);
  loop.next_frame = first_frame_step(s, d);
  if (file) file->set_record_start(d.record_start);
}

// run.h5, new or (resuming) cut back to the checkpoint's rows; none without an output folder.
std::unique_ptr<RunFileWriter> open_run_file(const Scene& s, const RunOptions& opt, const DriveSchedule& d, const System& sys,
                                             const DriveLoop& loop, const std::string& checkpoint) {
  if (opt.out_dir.empty()) return nullptr;
  // Created only now: bad input (the fill included) leaves no folder behind.
  std::filesystem::create_directories(opt.out_dir);
  for (const auto& stale : opt.stale_files) std::filesystem::remove(stale);  // a run in progress has none
  if (opt.resume) return std::make_unique<RunFileWriter>(run_file_path(opt.out_dir).string(), sys.terms.rotation(), loop.rows);
  std::filesystem::remove(checkpoint);  // another run's
  RunFileHeader h{s.text,
                  s.source,
                  s.file_text,
                  s.overrides,
                  kVersion,
                  d.dt,
                  s.drive.amplitude_m,
                  s.drive.frequency_hz,
                  s.recording.frames_per_cycle,
                  d.record_start,
                  d.t_start,
                  sys.terms.rotation(),
                  {}};
  h.radius_m.resize(sys.p.n);
  for (std::size_t k = 0; k < sys.p.n; ++k) h.radius_m[sys.p.id[k]] = sys.p.radius[k];
  return std::make_unique<RunFileWriter>(run_file_path(opt.out_dir).string(), h);
}

// The checkpoint resumed from, or (none asked for, or a damaged one, set aside) the settled bed.
System start_system(const Scene& s, RunOptions& opt, const DriveSchedule& d, DriveLoop& loop, RunResult& r,
                    Clock::time_point wall_t0, const std::string& checkpoint) {
  if (opt.resume) {
    try {
      return read_checkpoint(checkpoint, s, d.dt, loop, r);
    } catch (const CheckpointDamaged& e) {
      const TimeStep step = r.time_step;  // what the partial read filled in goes
      loop = DriveLoop{}, r = RunResult{}, r.time_step = step;
      std::error_code ec;
      std::filesystem::rename(checkpoint, checkpoint + ".damaged", ec);
      r.checkpoint_set_aside = std::string(e.what()) + ": set aside as " + checkpoint + ".damaged, the run started afresh";
      opt.resume = false, opt.recording_extension_cycles = 0;
    }
  }
  return settled_system(s, opt, d, loop, r, wall_t0);
}
}  // namespace

RunResult run_scene(const Scene& s, const RunOptions& given) {
  RunOptions opt = given;  // a damaged checkpoint turns a resumed run into a fresh one
  RunResult r;
  const auto wall_t0 = Clock::now();
  r.time_step = choose_time_step(s, drive_impact_speed_m_s(s));
  DriveSchedule d = make_schedule(s, r.time_step.dt_s, s.drive.cycles);
  const std::string checkpoint = opt.out_dir.empty() ? "" : checkpoint_path(opt.out_dir).string();

  DriveLoop loop;
  System sys = start_system(s, opt, d, loop, r, wall_t0, checkpoint);
  if (opt.resume) {
    if (!s.particles.start_from.empty()) warm_start_spheres(s, r.warm_start);  // for the summary: where it began
    loop.end_cycle += opt.recording_extension_cycles;                          // the recording goes on from the run's end
    d = resumed_schedule(s, d.dt, loop);                                       // where run control had set the end
  }
  r.threads = sys.threads;
  sys.box.amplitude_m = s.drive.amplitude_m;  // a resumed System's drive (a fresh one was lifted with it)
  sys.box.frequency_hz = s.drive.frequency_hz;
  r.particles = sys.p.n;
  r.total_mass_kg = sys.total_mass_kg();
  r.active = active_parts(s, sys.terms);
  std::unique_ptr<RunFileWriter> file = open_run_file(s, opt, d, sys, loop, checkpoint);

  const double weight_N = r.total_mass_kg * norm(s.gravity_m_s2);
  const EnergyWatch watch{weight_N * s.particles.mean_diameter_m()};
  const double reference_energy_J =
      drive::reference_energy_J(r.total_mass_kg, s.drive.driven() ? s.drive.amplitude_m : 0.0, s.drive.frequency_hz);
  // A host's run is judged on the host's amplitude, which needs no bed.
  const bool controlled = s.run_control.adaptive() && (reference_energy_J > 0 || s.host.present());
  FrameRecorder frames(sys);
  const auto t_drive = Clock::now();
  auto last_report = t_drive, last_checkpoint = t_drive;
  const long resumed_at = loop.step;
  const double wall_before_s = loop.wall_s, drive_wall_before_s = loop.drive_wall_s;
  r.cpu_before_s = opt.cpu_before_s >= 0 ? opt.cpu_before_s : loop.cpu_s;

  long step = loop.step;
  for (; step <= d.n_steps; ++step) {
    sys.forces_and_kick();
    if (const std::string stop = overlap_failure(s, sys); !stop.empty()) {
      r.status = "failed", r.error = stop, r.overlap_stopped = true;
      break;
    }
    // The energy sample, false when the run must stop.
    auto sample = [&] {
      const std::string stop = watch.sample(s, sys, d, step, loop, r, file.get());
      if (!stop.empty()) r.status = "failed", r.error = stop;
      return stop.empty();
    };
    const bool sampled = step == loop.next_sample || step == d.n_steps;
    if (sampled && !sample()) break;
    if (step == loop.next_frame && loop.frame_index <= d.frames_total)
      frames.record(sys, d, s.recording.frames_per_cycle, loop, file.get());
    if (step == loop.next_cycle && loop.cycle < loop.end_cycle) {
      close_cycle(sys, d, weight_N, loop, r, file.get());
      if (controlled && loop.stop == StopReason::Running) apply_run_control(s, reference_energy_J, r, loop, d, file.get());
      // Stopped here with nothing more to record: the run's last energy sample is this step's.
      if (step == d.n_steps && !sampled && !sample()) break;
    }
    if (step == d.n_steps) break;
    sys.drift();
    if (opt.progress && (step & 1023) == 0 && seconds_since(last_report) > 1.0) {
      last_report = Clock::now();
      const double w = seconds_since(t_drive);
      opt.progress({"driving", sys.t_s - d.t_start, d.n_steps * d.dt, wall_before_s + seconds_since(wall_t0),
                    drive_wall_before_s + w, w > 0 ? sys.p.n * double(step - resumed_at) / w : 0});
    }
    if (file && opt.checkpoint_every_s > 0 && (step & 255) == 0 && seconds_since(last_checkpoint) > opt.checkpoint_every_s) {
      last_checkpoint = Clock::now();
      DriveLoop at = loop;
      at.step = step + 1;
      at.rows = file->rows();
      at.wall_s = wall_before_s + seconds_since(wall_t0);
      at.drive_wall_s = drive_wall_before_s + seconds_since(t_drive);
      at.cpu_s = r.cpu_before_s + process_cpu_s();
      file->flush();  // the checkpoint never counts rows the file may not hold
      write_checkpoint(checkpoint, s, sys, at, r);
    }
  }
  if (r.status != "ok")
    loop.stop = StopReason::Failed;
  else if (loop.stop == StopReason::Running)
    loop.stop = controlled ? StopReason::Maximum : StopReason::Fixed;
  r.stop = loop.stop;
  r.judged_at_cycle = loop.judged_at_cycle;
  r.steps = sys.steps;
  r.neighbour_list_builds = sys.nlist.builds;
  r.drive_wall_s = drive_wall_before_s + seconds_since(t_drive);
  r.wall_s = wall_before_s + seconds_since(wall_t0);
  r.particle_steps_per_s = r.drive_wall_s > 0 ? double(sys.p.n) * r.steps / r.drive_wall_s : 0;
  finish_result(s, sys, watch.lift_one_diameter_J, static_cast<long>(loop.frame_times.size()), r);

  if (file) {
    file->flush();
    if (opt.keep_final_checkpoint && r.status == "ok") {
      // The state a step later, as a checkpoint written while driving holds it; a resumed run that
      // had nothing left to drive keeps the final checkpoint it was resumed from.
      if (resumed_at <= d.n_steps) {
        sys.drift();
        DriveLoop at = loop;
        at.step = step + 1;
        at.rows = file->rows();
        at.wall_s = r.wall_s;
        at.drive_wall_s = r.drive_wall_s;
        at.cpu_s = r.cpu_before_s + process_cpu_s();
        write_checkpoint(checkpoint, s, sys, at, r);
      }
    } else {
      std::filesystem::remove(checkpoint);  // the run is over: nothing to resume
    }
    file.reset();
    write_xdmf(xdmf_path(opt.out_dir).string(), run_file_path("").string(), loop.frame_times, sys.p.n, sys.terms.rotation());
  }
  return r;
}

}  // namespace rheomap
