#include "sim/checkpoint.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <type_traits>

#include "sim/checksum.hpp"
#include "sim/setup.hpp"

namespace rheomap {
namespace {

constexpr char kMagic[8] = {'r', 'h', 'e', 'o', 'c', 'k', 'p', '1'};

// Appends raw bytes: the checkpoint is read back by the same build, on the same machine kind.
struct Writer {
  std::string bytes;
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(v.size());
    if (!v.empty()) bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod(s.size());
    bytes.append(s);
  }
};

struct Reader {
  const std::string& bytes;
  const std::string& path;
  std::size_t at = 0;
  void need(std::size_t n) {
    if (bytes.size() - at < n) throw CheckpointDamaged(path + ": the checkpoint is cut short");
  }
  template <class T>
  void pod(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof v);
    if constexpr (std::is_same_v<T, bool>) {  // a byte that is neither 0 nor 1 is no bool: the file is damaged
      const unsigned char b = static_cast<unsigned char>(bytes[at]);
      if (b > 1) throw CheckpointDamaged(path + ": the checkpoint is damaged (a bool that is neither 0 nor 1)");
      v = b == 1;
    } else {
      std::memcpy(&v, bytes.data() + at, sizeof v);
    }
    at += sizeof v;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::size_t n = 0;
    pod(n);
    if (n > (bytes.size() - at) / sizeof(T)) throw CheckpointDamaged(path + ": the checkpoint is cut short");  // no n * size overflow
    need(n * sizeof(T));
    v.resize(n);
    if (n) std::memcpy(v.data(), bytes.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  }
  void str(std::string& s) {
    std::size_t n = 0;
    pod(n);
    need(n);
    s.assign(bytes, at, n);
    at += n;
  }
};

// One list of what a checkpoint holds, for writing (const) and reading alike.
template <class Archive, class Sys, class Loop, class Result>
void visit(Archive& a, Sys& sys, Loop& loop, Result& r) {
  auto& p = sys.p;
  a.pod(p.n);
  // The force accumulators are 0 between steps and are not stored.
  for (auto* v :
       {&p.x,  &p.y,  &p.z,   &p.vx,  &p.vy,  &p.vz,  &p.ax,  &p.ay,  &p.az,     &p.wx,   &p.wy,       &p.wz,         &p.bx,
        &p.by, &p.bz, &p.pvx, &p.pvy, &p.pvz, &p.pwx, &p.pwy, &p.pwz, &p.radius, &p.mass, &p.inv_mass, &p.inv_inertia})
    a.vec(*v);
  a.vec(p.id);
  a.vec(p.wall_spring);
  a.vec(p.wall_touching);
  auto& nl = sys.nlist;
  a.vec(nl.start);
  a.vec(nl.j);
  a.vec(nl.spring);
  a.vec(nl.live);
  a.vec(nl.x0);
  a.vec(nl.y0);
  a.vec(nl.z0);
  a.pod(nl.skin_m);
  a.pod(nl.builds);
  a.pod(sys.ledger);
  a.pod(sys.box.motion);
  a.pod(sys.t_s);
  a.pod(sys.steps);
  a.pod(sys.threads);  // the same count and ranges again, so the resumed run equals an uninterrupted one
  a.vec(sys.thread_bounds);
  a.pod(sys.thread_bounds_build);

  a.pod(loop.step);
  a.pod(loop.next_sample);
  a.pod(loop.sample_index);
  a.pod(loop.frame_index);
  a.pod(loop.next_frame);
  a.pod(loop.cycle);
  a.pod(loop.next_cycle);
  a.pod(loop.at_cycle_start);
  a.pod(loop.floor_sample_t_s);
  a.pod(loop.floor_sample_impulse_Ns);
  a.pod(loop.floor_sampled);
  a.pod(loop.min_floor_force_N);
  a.pod(loop.host_fit);
  a.pod(loop.end_cycle);
  a.pod(loop.stop);
  a.pod(loop.judged_at_cycle);
  a.vec(loop.frame_times);
  a.pod(loop.rows);
  a.pod(loop.wall_s);
  a.pod(loop.drive_wall_s);
  a.pod(loop.cpu_s);

  a.pod(r.fill.from_cache);
  a.str(r.fill.cache_file);
  a.pod(r.fill.settle_time_s);
  a.pod(r.fill.final_energy_ratio);
  a.pod(r.fill.settled);
  a.pod(r.fill.lattice_insertion);
  a.pod(r.fill.weightless);
  a.str(r.fill.cache_set_aside);
  a.pod(r.fill.steps);
  a.pod(r.fill.dt_s);
  a.pod(r.stored_start);
  a.pod(r.stored_end);
  a.pod(r.host_stored_start_J);
  a.pod(r.host_stored_end_J);
  a.pod(r.max_kinetic_J);
  a.pod(r.max_running_residual);
  a.pod(r.max_running_residual_t_s);
  a.pod(r.max_overlap_over_d);
  a.pod(r.max_wall_overlap_over_d);
  a.pod(r.max_pair_overlap_over_d);
  a.vec(r.cycles);
}

// Raised whenever visit() changes what it stores.
constexpr int kLayout = 9;  // 9: the host's per-cycle fit; 8: the run's CPU time; 7: a checksum, a set-aside cache, the host's motion; 6: a weightless fill; 5: run control's end cycle

// What ties a checkpoint to its run: the version, the scene as loaded, and the step.
std::string identity(const Scene& s, double dt_s) {
  std::ostringstream k;
  k.precision(17);
  // The sizes of the records stored raw: a build whose layout differs refuses the file.
  k << kVersion << ' ' << kLayout << ' ' << sizeof(TangentialSpring) << ' ' << sizeof(EnergyLedger) << ' ' << sizeof(CycleRecord)
    << ' ' << sizeof(StoredEnergy) << ' ' << sizeof(RunFileRows) << ' ' << sizeof(FillInfo) << ' ' << sizeof(HostMotion) << '\n'
    << dt_s << '\n'
    << s.file_text;
  for (const auto& o : s.overrides) k << '\n' << o;
  return k.str();
}

// What a state read back must be to be stepped: every array the scene's size, the pair list and
// the threads' ranges inside it, the ids a permutation. A file that passed its checksum fails this
// only when written by something else; then it is damaged like any other.
std::string state_problem(const System& sys, std::size_t n, const DriveLoop& loop, Vec3 box, double amplitude_m) {
  const auto& p = sys.p;
  if (p.n != n) return "another number of spheres";
  for (const auto* v : {&p.x,  &p.y,  &p.z,   &p.vx,  &p.vy,  &p.vz,  &p.ax,  &p.ay,     &p.az,   &p.wx,       &p.wy,
                        &p.wz, &p.bx, &p.by,  &p.bz,  &p.pvx, &p.pvy, &p.pvz, &p.pwx,    &p.pwy,  &p.pwz,      &p.radius,
                        &p.mass, &p.inv_mass, &p.inv_inertia})
    if (v->size() != n) return "a particle array of the wrong length";
  for (const auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz})
    for (double q : *v)
      if (!std::isfinite(q)) return "a state that is not finite";
  // Far from the box is no state of the run, and would overflow the cell grid's integer indices.
  const double reach_m = 10 * (std::max({box.x, box.y, box.z}) + amplitude_m);
  for (const auto* v : {&p.x, &p.y, &p.z, &p.radius})
    for (double q : *v)
      if (std::abs(q) > reach_m) return "a sphere far outside the box";
  for (std::size_t k = 0; k < n; ++k)
    if (!(p.radius[k] > 0 && p.mass[k] > 0 && std::isfinite(p.radius[k] + p.mass[k] + p.inv_mass[k] + p.inv_inertia[k])))
      return "a sphere without size or mass";
  if (p.id.size() != n || p.wall_touching.size() != n || p.wall_spring.size() != n * kWalls)
    return "a particle array of the wrong length";
  std::vector<char> seen(n, 0);
  for (int id : p.id) {
    if (id < 0 || static_cast<std::size_t>(id) >= n || seen[id]) return "sphere ids that are not a permutation";
    seen[id] = 1;
  }
  const auto& nl = sys.nlist;
  if (nl.start.size() != n + 1 || nl.start.front() != 0 || static_cast<std::size_t>(nl.start.back()) != nl.j.size())
    return "a pair list that does not fit its spheres";
  for (std::size_t i = 0; i < n; ++i)
    if (nl.start[i] > nl.start[i + 1]) return "a pair list that does not fit its spheres";
  for (int j : nl.j)
    if (j < 0 || static_cast<std::size_t>(j) >= n) return "a pair list that does not fit its spheres";
  if (nl.spring.size() != nl.j.size() || nl.live.size() != nl.j.size() || nl.x0.size() != n || nl.y0.size() != n ||
      nl.z0.size() != n)
    return "a pair list that does not fit its spheres";
  if (sys.threads < 1 || sys.threads > 4096 || sys.thread_bounds.size() != static_cast<std::size_t>(sys.threads) + 1 || sys.thread_bounds.front() != 0 ||
      sys.thread_bounds.back() != n)
    return "threads' ranges that do not cover the spheres";
  for (std::size_t t = 0; t + 1 < sys.thread_bounds.size(); ++t)
    if (sys.thread_bounds[t] > sys.thread_bounds[t + 1]) return "threads' ranges that do not cover the spheres";
  if (loop.step < 0 || sys.steps < 0 || !std::isfinite(sys.t_s)) return "a step or time that cannot be";
  if (!(loop.cpu_s >= 0 && std::isfinite(loop.cpu_s + loop.wall_s + loop.drive_wall_s))) return "a cost that cannot be";
  return "";
}

}  // namespace

std::uint64_t checkpoint_checksum(std::string_view body) { return fnv1a64(body); }

std::string checkpoint_header(const Scene& s, double dt_s) {
  Writer w;
  w.bytes.append(kMagic, sizeof kMagic);
  w.str(identity(s, dt_s));
  return w.bytes;
}

void write_checkpoint(const std::string& path, const Scene& s, const System& sys, const DriveLoop& loop, const RunResult& r) {
  Writer w;
  w.bytes = checkpoint_header(s, sys.dt_s);
  visit(w, sys, loop, r);
  w.pod(checkpoint_checksum(w.bytes));
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out.write(w.bytes.data(), static_cast<std::streamsize>(w.bytes.size()));
    out.flush();
    if (!out) throw CheckpointError(tmp + ": cannot write the checkpoint");
  }
  std::filesystem::rename(tmp, path);
}

System read_checkpoint(const std::string& path, const Scene& s, double dt_s, DriveLoop& loop, RunResult& r) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": no checkpoint (a run writes one every --checkpoint-every seconds of wall time)");
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointDamaged(path + ": not a rheomap checkpoint");
  std::uint64_t stored = 0;
  if (bytes.size() < sizeof kMagic + sizeof stored) throw CheckpointDamaged(path + ": the checkpoint is cut short");
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  bytes.resize(bytes.size() - sizeof stored);
  if (stored != checkpoint_checksum(bytes)) throw CheckpointDamaged(path + ": the checkpoint is damaged (its checksum fails)");
  Reader rd{bytes, path, sizeof kMagic};
  std::string id;
  rd.str(id);
  if (id != identity(s, dt_s))
    throw CheckpointError(
        path + ": written by another build of rheomap or for another scene or time step; delete it to run the scene afresh");
  System sys = make_system(s, {}, dt_s);
  const std::size_t n = s.particles.fill == "explicit" ? s.particles.explicit_particles.size()
                                                       : static_cast<std::size_t>(std::max(0, s.particles.count));
  visit(rd, sys, loop, r);
  if (rd.at != bytes.size()) throw CheckpointDamaged(path + ": the checkpoint has trailing bytes");
  if (const std::string problem = state_problem(sys, n, loop, s.container.size_m, std::abs(s.drive.amplitude_m));
      !problem.empty())
    throw CheckpointDamaged(path + ": the checkpoint holds " + problem);
  for (auto* v : {&sys.p.fx, &sys.p.fy, &sys.p.fz, &sys.p.tx, &sys.p.ty, &sys.p.tz, &sys.p.rtx, &sys.p.rty, &sys.p.rtz})
    v->assign(sys.p.n, 0.0);
  return sys;
}

}  // namespace rheomap
