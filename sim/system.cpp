#include "sim/system.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace rheomap {
namespace {
struct Xyz {
  double *x, *y, *z;
};
Xyz xyz(std::vector<double>& x, std::vector<double>& y, std::vector<double>& z) { return {x.data(), y.data(), z.data()}; }

// f(t, lo, hi) over [0, n) cut into one contiguous range t per thread (the whole of it on one
// thread): each range's loop stays the plain loop the compiler vectorises.
template <class F>
void for_ranges(int threads, std::size_t n, F&& f) {
  if (threads <= 1) return f(std::size_t{0}, std::size_t{0}, n);
#pragma omp parallel num_threads(threads)
  {
#ifdef _OPENMP
    const std::size_t t = omp_get_thread_num(), T = omp_get_num_threads();
#else
    const std::size_t t = 0, T = 1;
#endif
    f(t, n * t / T, n * (t + 1) / T);
  }
}

// The kick, all three components in one pass: v(t+dt/2) = v(t-dt/2) + a(t) dt with a = F/m + g;
// F is cleared for the next step, and v(t+dt) is predicted as v(t+dt/2) + (2 a(t) - a(t-dt)) dt/2
// while both accelerations are at hand. The arrays never overlap (ivdep lets the loop vectorise).
void kick(std::size_t lo, std::size_t hi, double dt, Vec3 g, const double* inv_m, Xyz f, Xyz a, Xyz v, Xyz v_next) {
  const double half = 0.5 * dt;
  auto one = [&](double* fc, double gc, double* ac, double* vc, double* nc, std::size_t i) {
    const double a_old = ac[i];
    ac[i] = fc[i] * inv_m[i] + gc;
    vc[i] += ac[i] * dt;
    nc[i] = vc[i] + half * (2 * ac[i] - a_old);
    fc[i] = 0;
  };
#pragma GCC ivdep
  for (std::size_t i = lo; i < hi; ++i) {
    one(f.x, g.x, a.x, v.x, v_next.x, i);
    one(f.y, g.y, a.y, v.y, v_next.y, i);
    one(f.z, g.z, a.z, v.z, v_next.z, i);
  }
}

// The work of the rolling torques r over the step just kicked, r . (omega(t-dt/2) + omega(t+dt/2))/2 dt:
// exactly their share of the change of rotational energy. r is cleared for the next step. The sum
// runs in vector lanes: its order is fixed by the build, so a run is still repeatable.
double rolling_work(std::size_t lo, std::size_t hi, double dt, Xyz r, Xyz w, Xyz b) {
  const double half = 0.5 * dt;
  double work = 0;
#pragma omp simd reduction(+ : work)
  for (std::size_t i = lo; i < hi; ++i) {
    work += r.x[i] * (w.x[i] - half * b.x[i]) + r.y[i] * (w.y[i] - half * b.y[i]) + r.z[i] * (w.z[i] - half * b.z[i]);
    r.x[i] = r.y[i] = r.z[i] = 0;
  }
  return work * dt;
}
}  // namespace

// The contacts of the particles in slots [lo, hi): pairs (i, j > i) and walls. Forces on i < hi go
// to the accumulators (this range's own); on j >= hi, to the range's overflow, summed in later.
template <bool Tangential, bool Rolling>
void System::forces_on_range(std::size_t lo, std::size_t hi, ForcePartial& part) {
  constexpr bool Rotation = Tangential || Rolling;
  const double dt = dt_s;
  // The accumulators are 0 here (the kick clears them) and p.pv*, p.pw* hold v(t), omega(t).
  ContactPower<double> power;  // sums kept local (in registers), handed to part at the end
  double wall_work = 0, wall_force_z = 0, wall_work_by_wall[kWalls] = {};
  Vec3 wall_impulse[kWalls] = {};
  std::size_t overflow_end = 0;
  double elastic = 0, max_ov = ledger.max_pair_overlap_over_d, max_wall_ov = ledger.max_wall_overlap_over_d;
  double max_pair_v = ledger.max_pair_impact_m_s, max_wall_v = ledger.max_wall_impact_m_s;

  // Plain pointers, none aliasing another: a store to a live byte (a char type may alias anything)
  // would otherwise make the compiler reload every vector's base after it (~50 instructions a contact).
  using In = const double* __restrict;
  using Out = double* __restrict;
  In x = p.x.data(), y = p.y.data(), z = p.z.data(), radius = p.radius.data();
  In mass = p.mass.data(), inv_mass = p.inv_mass.data();
  In pvx = p.pvx.data(), pvy = p.pvy.data(), pvz = p.pvz.data(), pwx = p.pwx.data(), pwy = p.pwy.data(), pwz = p.pwz.data();
  In vx = p.vx.data(), vy = p.vy.data(), vz = p.vz.data(), wx = p.wx.data(), wy = p.wy.data(), wz = p.wz.data();
  Out fx = p.fx.data(), fy = p.fy.data(), fz = p.fz.data(), tx = p.tx.data(), ty = p.ty.data(), tz = p.tz.data();
  Out rtx = p.rtx.data(), rty = p.rty.data(), rtz = p.rtz.data();
  Out ofx = part.fx.data(), ofy = part.fy.data(), ofz = part.fz.data();
  Out otx = part.tx.data(), oty = part.ty.data(), otz = part.tz.data();
  Out ortx = part.rtx.data(), orty = part.rty.data(), ortz = part.rtz.data();
  const int* __restrict list_start = nlist.start.data();
  const int* __restrict list_j = nlist.j.data();
  std::uint8_t* __restrict live = nlist.live.data();
  std::uint8_t* __restrict wall_touching = p.wall_touching.data();
  TangentialSpring* __restrict pair_spring = nlist.spring.data();
  TangentialSpring* __restrict wall_spring = p.wall_spring.data();

  // The motion of sphere i: v, omega at t (predicted), and the leapfrog ones at t - dt/2.
  auto motion = [&](std::size_t i) {
    BodyMotion<double> m;
    m.v = {pvx[i], pvy[i], pvz[i]};
    if constexpr (Rotation) m.w = {pwx[i], pwy[i], pwz[i]};
    if constexpr (Tangential) m.v_half = {vx[i], vy[i], vz[i]}, m.w_half = {wx[i], wy[i], wz[i]};
    return m;
  };
  auto add = [](Out ax, Out ay, Out az, std::size_t i, Vec3 v) {
    ax[i] += v.x;
    ay[i] += v.y;
    az[i] += v.z;
  };
  const bool own_all = hi == p.n;  // the last range: every partner j > i is its own
  auto add_partner = [&](std::size_t j, Vec3 f, Vec3 t, Vec3 r) {
    if (own_all || j < hi) {
      add(fx, fy, fz, j, f);
      if constexpr (Rotation) add(tx, ty, tz, j, t);
      if constexpr (Rolling) add(rtx, rty, rtz, j, r);
    } else {
      add(ofx, ofy, ofz, j, f);
      if constexpr (Rotation) add(otx, oty, otz, j, t);
      if constexpr (Rolling) add(ortx, orty, ortz, j, r);
      overflow_end = std::max(overflow_end, j + 1);
    }
  };

  // A contact that ends takes its spring's energy with it (S_t drops to 0); that is booked too.
  auto release = [&](TangentialSpring& sp) {
    if (sp.stiffness > 0) {
      power.stiffening -= 0.5 * sp.stiffness * norm2(sp.xi);
      sp = TangentialSpring{};
    }
  };

  // Contacts go through the law a batch at a time; what comes back is applied in the order found.
  ContactBatch& batch = part.batch;
  using B = ContactBatch;
  auto apply = [&](int c, Vec3& f) {
    const std::size_t i = batch.who_i[c];
    elastic += batch.out[B::kElastic][c];
    f = batch.out3(B::kForce, c);
    add(fx, fy, fz, i, f);
    if constexpr (Rotation) add(tx, ty, tz, i, batch.out3(B::kTorqueI, c));
    if constexpr (Rolling) add(rtx, rty, rtz, i, batch.out3(B::kRollingI, c));
    batch.add_power<Tangential, Rolling>(c, power);
    if constexpr (Tangential) batch.spring_back(c);
  };
  auto apply_pair = [&](int c) {
    Vec3 f;
    apply(c, f);
    add_partner(batch.who_j[c], -f, batch.out3(B::kTorqueJ, c), Rolling ? batch.out3(B::kRollingJ, c) : Vec3{});
    max_pair_v = std::max(max_pair_v, batch.out[B::kImpact][c]);
    max_ov = std::max(max_ov, batch.out[B::kOverlapOverD][c]);
  };
  auto flush_pairs = [&] { batch.flush<Tangential, Rolling, Partner::sphere>(pair_law, dt, apply_pair, release); };

  // Particle-particle.
  for (std::size_t i = lo; i < hi; ++i) {
    const double xi_ = x[i], yi = y[i], zi = z[i], ri = radius[i];
    BodyMotion<double> motion_i;  // read at i's first contact, once (the batch's stores might alias it, to GCC)
    bool have_motion_i = false;
    for (int k = list_start[i]; k < list_start[i + 1]; ++k) {
      const int jj = list_j[k];
      const Vec3 d{xi_ - x[jj], yi - y[jj], zi - z[jj]};
      const double rs = ri + radius[jj];
      if (norm2(d) >= rs * rs) {
        if constexpr (Tangential)
          if (live[k]) [[unlikely]] {
            batch.release_next(&pair_spring[k]);
            live[k] = 0;
            if (batch.full()) flush_pairs();
          }
        continue;
      }
      if constexpr (Tangential) live[k] = 1;
      if (!have_motion_i) motion_i = motion(i), have_motion_i = true;
      batch.put_sphere<Tangential, Rolling>(i, jj, d, ri, radius[jj], inv_mass[i], inv_mass[jj], motion_i, motion(jj),
                                            Tangential ? &pair_spring[k] : nullptr);
      if (batch.full()) flush_pairs();
    }
  }
  flush_pairs();

  // Particle-wall: the same law, partner of infinite radius and mass moving with the box.
  const Container::Walls walls = box.walls(t_s, dt);
  const double zb = walls.z_m;
  const Vec3 v_wall{0, 0, walls.vz_m_s}, v_wall_half{0, 0, (zb - walls.z_before_m) / dt};  // at t, and t - dt/2
  const Vec3 normals[kWalls] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  auto apply_wall = [&](int c) {
    Vec3 f;
    apply(c, f);
    const std::size_t w = batch.who_j[c];
    const double work = dot(f, v_wall) * dt;
    wall_work += work;
    wall_force_z += f.z;
    wall_work_by_wall[w] += work;
    wall_impulse[w] += dt * f;
    max_wall_v = std::max(max_wall_v, batch.out[B::kImpact][c]);
    max_wall_ov = std::max(max_wall_ov, batch.out[B::kOverlapOverD][c]);
  };
  auto flush_walls = [&] {
    batch.flush<Tangential, Rolling, Partner::wall>(wall_law, dt, apply_wall, release, v_wall, v_wall_half);
  };
  for (std::size_t i = lo; i < hi; ++i) {
    const double ri = radius[i];
    const double gap[kWalls] = {x[i], box.size_m.x - x[i], y[i], box.size_m.y - y[i], z[i] - zb, zb + box.size_m.z - z[i]};
    // Most spheres touch no wall and hold no wall spring: one test for all six.
    const double nearest = std::min({gap[0], gap[1], gap[2], gap[3], gap[4], gap[5]});
    if (nearest >= ri && (!Tangential || wall_touching[i] == 0)) continue;
    for (int w = 0; w < kWalls; ++w) {
      const double delta = ri - gap[w];
      const std::uint8_t bit = 1u << w;
      if (delta <= 0) {
        if constexpr (Tangential)
          if (wall_touching[i] & bit) {
            batch.release_next(&wall_spring[i * kWalls + w]);
            wall_touching[i] &= ~bit;
            if (batch.full()) flush_walls();
          }
        continue;
      }
      if constexpr (Tangential) wall_touching[i] |= bit;
      batch.put_wall<Tangential, Rolling>(i, w, normals[w], delta, ri, mass[i], motion(i),
                                          Tangential ? &wall_spring[i * kWalls + w] : nullptr);
      if (batch.full()) flush_walls();
    }
  }
  flush_walls();
  part.power = power;
  part.wall_work_J = wall_work;
  part.wall_force_z_N = wall_force_z;
  for (int w = 0; w < kWalls; ++w) part.wall_work_by_wall_J[w] = wall_work_by_wall[w], part.wall_impulse_Ns[w] = wall_impulse[w];
  part.overflow_end = overflow_end;
  part.elastic_J = elastic;
  part.max_pair_overlap_over_d = max_ov;
  part.max_wall_overlap_over_d = max_wall_ov;
  part.max_pair_impact_m_s = max_pair_v;
  part.max_wall_impact_m_s = max_wall_v;
}

// Particles split into one contiguous range per thread, of about equal work, at each list build.
// A sphere costs about as much as 4 list entries that do not touch, a contact 12 (callgrind): a
// dense floor layer and a dilute top weigh very differently. The ranges depend only on the state
// and the count, so a run is repeatable.
void System::split_ranges() {
  const std::size_t n = p.n, T = static_cast<std::size_t>(std::max(1, threads));
  thread_bounds.assign(T + 1, n);
  thread_bounds[0] = 0;
  if (T > 1) {
    std::vector<double> upto(n + 1, 0.0);  // work of slots [0, i)
    for (std::size_t i = 0; i < n; ++i) {
      double w = 4 + (nlist.start[i + 1] - nlist.start[i]) + 12 * std::popcount(p.wall_touching[i]);
      for (int k = nlist.start[i]; k < nlist.start[i + 1]; ++k) {
        const std::size_t j = nlist.j[k];
        const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j], rs = p.radius[i] + p.radius[j];
        if (dx * dx + dy * dy + dz * dz < rs * rs) w += 12;
      }
      upto[i + 1] = upto[i] + w;
    }
    std::size_t t = 1;
    for (std::size_t i = 0; i < n && t < T; ++i)
      while (t < T && upto[i + 1] >= upto[n] * t / T) thread_bounds[t++] = i + 1;
  }
  thread_bounds_build = nlist.builds;
  size_parts();
}

void System::size_parts() {
  const std::size_t n = p.n, T = thread_bounds.size() - 1;
  parts_.resize(T);
  for (std::size_t k = 0; k < T; ++k) {
    ForcePartial& part = parts_[k];
    const std::size_t size = k + 1 < T ? n : 0;  // the last range has no slots past it
    for (auto* v : {&part.fx, &part.fy, &part.fz, &part.tx, &part.ty, &part.tz, &part.rtx, &part.rty, &part.rtz})
      v->assign(size, 0.0);
    part.overflow_end = 0;
  }
}

template <bool Tangential, bool Rolling>
void System::compute_forces() {
  if (thread_bounds_build != nlist.builds || thread_bounds.size() != static_cast<std::size_t>(std::max(1, threads)) + 1)
    split_ranges();
  else if (parts_.size() + 1 != thread_bounds.size())
    size_parts();  // ranges restored from a checkpoint
  const int T = static_cast<int>(parts_.size());
#pragma omp parallel num_threads(T) if (T > 1)
  {
#ifdef _OPENMP
    const int t = omp_get_thread_num();
#else
    const int t = 0;
#endif
    forces_on_range<Tangential, Rolling>(thread_bounds[t], thread_bounds[t + 1], parts_[t]);
  }
  // In range order, so the sums are repeatable: overflow forces, then the energy channels.
  EnergyLedger& L = ledger;
  double elastic = 0;
  wall_force_z_N_ = 0;
  for (int t = 0; t < T; ++t) {
    ForcePartial& part = parts_[t];
    for (std::size_t j = thread_bounds[t + 1]; j < part.overflow_end; ++j) {
      p.fx[j] += part.fx[j], p.fy[j] += part.fy[j], p.fz[j] += part.fz[j];
      p.tx[j] += part.tx[j], p.ty[j] += part.ty[j], p.tz[j] += part.tz[j];
      part.fx[j] = part.fy[j] = part.fz[j] = part.tx[j] = part.ty[j] = part.tz[j] = 0;
      if constexpr (Rolling) {
        p.rtx[j] += part.rtx[j], p.rty[j] += part.rty[j], p.rtz[j] += part.rtz[j];
        part.rtx[j] = part.rty[j] = part.rtz[j] = 0;
      }
    }
    part.overflow_end = 0;
    L.normal_damping_J += part.power.normal_damping;
    L.tangential_damping_J += part.power.tangential_damping;
    L.sliding_J += part.power.sliding;
    L.tangential_stiffening_J += part.power.stiffening;
    L.wall_work_J += part.wall_work_J;
    wall_force_z_N_ += part.wall_force_z_N;
    for (int w = 0; w < kWalls; ++w) {
      L.wall_work_by_wall_J[w] += part.wall_work_by_wall_J[w];
      L.wall_impulse_Ns[w] += part.wall_impulse_Ns[w];
    }
    elastic += part.elastic_J;
    L.max_wall_overlap_over_d = std::max(L.max_wall_overlap_over_d, part.max_wall_overlap_over_d);
    L.max_pair_overlap_over_d = std::max(L.max_pair_overlap_over_d, part.max_pair_overlap_over_d);
    L.max_pair_impact_m_s = std::max(L.max_pair_impact_m_s, part.max_pair_impact_m_s);
    L.max_wall_impact_m_s = std::max(L.max_wall_impact_m_s, part.max_wall_impact_m_s);
  }
  L.max_overlap_over_d = std::max(L.max_pair_overlap_over_d, L.max_wall_overlap_over_d);
  elastic_J_ = elastic;
}

void System::forces_and_kick() {
  const double zb = box.walls(t_s, dt_s).z_m;
  // drift() already knows whether any particle moved half a skin; stale() also checks the list's size.
  if (check_list_ && nlist.stale(p, zb)) nlist.build(p, box.size_m, zb, terms.tangential);
  check_list_ = true;
  if (terms.tangential)
    terms.rolling ? compute_forces<true, true>() : compute_forces<true, false>();
  else
    terms.rolling ? compute_forces<false, true>() : compute_forces<false, false>();

  const bool rotation = terms.rotation(), rolling = terms.rolling;
  std::vector<double>& work = range_rolling_work_;
  work.assign(std::max(1, threads), 0.0);  // allocates at the first step only
  for_ranges(threads, p.n, [&](std::size_t t, std::size_t lo, std::size_t hi) {
    kick(lo, hi, dt_s, gravity_m_s2, p.inv_mass.data(), xyz(p.fx, p.fy, p.fz), xyz(p.ax, p.ay, p.az), xyz(p.vx, p.vy, p.vz),
         xyz(p.pvx, p.pvy, p.pvz));
    if (rotation)
      kick(lo, hi, dt_s, Vec3{}, p.inv_inertia.data(), xyz(p.tx, p.ty, p.tz), xyz(p.bx, p.by, p.bz), xyz(p.wx, p.wy, p.wz),
           xyz(p.pwx, p.pwy, p.pwz));
    if (rolling) work[t] = rolling_work(lo, hi, dt_s, xyz(p.rtx, p.rty, p.rtz), xyz(p.wx, p.wy, p.wz), xyz(p.bx, p.by, p.bz));
  });
  for (double w : work) ledger.rolling_J -= w;  // in range order: repeatable
  // The host, kicked by the particles' force on the walls (the walls' on them, reversed).
  if (box.host.present()) box.motion.kick(box.host, box.omega(), t_s, dt_s, -wall_force_z_N_);
}

// x(t+dt) = x(t) + v(t+dt/2) dt, and, in the same pass, whether the neighbour list has gone stale.
void System::drift() {
  const double dt = dt_s;
  const std::size_t n = p.n;
  t_s += dt;
  ++steps;
  if (box.host.present()) box.motion.drift(dt);
  if (nlist.x0.size() != n) {  // no list yet
    for (std::size_t i = 0; i < n; ++i) p.x[i] += p.vx[i] * dt, p.y[i] += p.vy[i] * dt, p.z[i] += p.vz[i] * dt;
    check_list_ = true;
    return;
  }
  // The list's own test (NeighbourList::moved_beyond_skin), fused with the drift to read x once.
  const double zb = box.walls(t_s, dt).z_m, limit2 = 0.25 * nlist.skin_m * nlist.skin_m;
  const Xyz x = xyz(p.x, p.y, p.z), v = xyz(p.vx, p.vy, p.vz), x0 = xyz(nlist.x0, nlist.y0, nlist.z0);
  std::atomic<int> any_moved{0};
  for_ranges(threads, n, [&](std::size_t, std::size_t lo, std::size_t hi) {
    // Locals: the closure escapes to the threads, so stores into the arrays could alias it.
    double *px = x.x, *py = x.y, *pz = x.z;
    const double *vx = v.x, *vy = v.y, *vz = v.z, *ox = x0.x, *oy = x0.y, *oz = x0.z;
    const double h = dt, z_box = zb, lim2 = limit2;
    int moved = 0;  // an integer OR, so the loop vectorises and needs no early exit
#pragma GCC ivdep
    for (std::size_t i = lo; i < hi; ++i) {
      px[i] += vx[i] * h;
      py[i] += vy[i] * h;
      pz[i] += vz[i] * h;
      const double dx = px[i] - ox[i], dy = py[i] - oy[i], dz = pz[i] - z_box - oz[i];
      moved |= dx * dx + dy * dy + dz * dz > lim2;
    }
    any_moved |= moved;
  });
  check_list_ = any_moved != 0;
}

int available_cores() {
#ifdef _OPENMP
  return omp_get_num_procs();
#else
  return 1;
#endif
}

int automatic_threads(std::size_t particles) { return particles >= kThreadedParticles ? available_cores() : 1; }

Vec3 System::synced_velocity(std::size_t k) const {
  const double h = 0.5 * dt_s;
  return {p.vx[k] - h * p.ax[k], p.vy[k] - h * p.ay[k], p.vz[k] - h * p.az[k]};
}

Vec3 System::synced_angular_velocity(std::size_t k) const {
  const double h = 0.5 * dt_s;
  return {p.wx[k] - h * p.bx[k], p.wy[k] - h * p.by[k], p.wz[k] - h * p.bz[k]};
}

StoredEnergy System::stored_energy() const {
  StoredEnergy e;
  for (std::size_t k = 0; k < p.n; ++k) {
    e.kinetic_J += 0.5 * p.mass[k] * norm2(synced_velocity(k));
    if (terms.rotation()) e.rotational_J += 0.5 / p.inv_inertia[k] * norm2(synced_angular_velocity(k));
    e.gravitational_J -= p.mass[k] * dot(gravity_m_s2, Vec3{p.x[k], p.y[k], p.z[k]});
  }
  e.elastic_J = elastic_J_;
  return e;
}

double System::total_mass_kg() const {
  double m = 0;
  for (double x : p.mass) m += x;
  return m;
}

}  // namespace rheomap
