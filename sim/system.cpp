#include "system.hpp"

#include <algorithm>

namespace rheomap {

template <bool Tangential, bool Rolling>
void System::compute_forces() {
  constexpr bool Rotation = Tangential || Rolling;
  const std::size_t n = p.n;
  const double dt = dt_s, half = 0.5 * dt;
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.fz.begin(), p.fz.end(), 0.0);
  if constexpr (Rotation) {
    std::fill(p.tx.begin(), p.tx.end(), 0.0);
    std::fill(p.ty.begin(), p.ty.end(), 0.0);
    std::fill(p.tz.begin(), p.tz.end(), 0.0);
  }
  ContactPower power;
  double elastic = 0, max_ov = ledger.max_overlap_over_d;
  double max_pair_v = ledger.max_pair_impact_m_s, max_wall_v = ledger.max_wall_impact_m_s;

  auto vel = [&](std::size_t i) {
    return Vec3{p.vx[i] + half * p.ax[i], p.vy[i] + half * p.ay[i], p.vz[i] + half * p.az[i]};
  };
  auto ang = [&](std::size_t i) {
    if constexpr (Rotation)
      return Vec3{p.wx[i] + half * p.bx[i], p.wy[i] + half * p.by[i], p.wz[i] + half * p.bz[i]};
    else
      return Vec3{};
  };
  auto add = [](std::vector<double>& ax, std::vector<double>& ay, std::vector<double>& az,
                std::size_t i, Vec3 v) {
    ax[i] += v.x;
    ay[i] += v.y;
    az[i] += v.z;
  };

  // Particle-particle.
  Vec3 no_spring{};
  for (std::size_t i = 0; i < n; ++i) {
    const double xi_ = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i];
    for (int k = nlist.start[i]; k < nlist.start[i + 1]; ++k) {
      const int jj = nlist.j[k];
      const Vec3 d{xi_ - p.x[jj], yi - p.y[jj], zi - p.z[jj]};
      const double rs = ri + p.radius[jj];
      const double dist2 = norm2(d);
      if (dist2 >= rs * rs) {
        if constexpr (Tangential) nlist.xi[k] = Vec3{};
        continue;
      }
      const double dist = std::sqrt(dist2);
      const Vec3 nrm = (1.0 / dist) * d;
      const double delta = rs - dist;
      const double rj = p.radius[jj];
      ContactGeometry g{nrm, delta, ri * rj / rs, 1.0 / (p.inv_mass[i] + p.inv_mass[jj]),
                        ri - 0.5 * delta, rj - 0.5 * delta};
      const Vec3 wi = ang(i), wj = ang(jj);
      Vec3 v_rel = vel(i) - vel(jj);
      if constexpr (Rotation) v_rel += cross(wi, (-g.lever_i_m) * nrm) - cross(wj, g.lever_j_m * nrm);
      max_pair_v = std::max(max_pair_v, -dot(v_rel, nrm));
      max_ov = std::max(max_ov, delta / (2 * std::min(ri, rj)));
      Vec3& spring = Tangential ? nlist.xi[k] : no_spring;
      const ContactOutput c = hertz_mindlin<Tangential, Rolling>(pair_law, g, v_rel, wi, wj, spring, dt, power);
      elastic += c.elastic_J;
      add(p.fx, p.fy, p.fz, i, c.force_i);
      add(p.fx, p.fy, p.fz, jj, -c.force_i);
      if constexpr (Rotation) {
        add(p.tx, p.ty, p.tz, i, c.torque_i);
        add(p.tx, p.ty, p.tz, jj, c.torque_j);
      }
    }
  }

  // Particle-wall: the same law, partner of infinite radius and mass moving with the box.
  const double zb = box.z_m(t_s), vzb = box.vz_m_s(t_s);
  const Vec3 v_wall{0, 0, vzb};
  const Vec3 normals[kWalls] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  EnergyLedger& L = ledger;
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = p.radius[i];
    const double gap[kWalls] = {p.x[i], box.size_m.x - p.x[i], p.y[i], box.size_m.y - p.y[i],
                                p.z[i] - zb, zb + box.size_m.z - p.z[i]};
    for (int w = 0; w < kWalls; ++w) {
      const double delta = ri - gap[w];
      Vec3& spring = Tangential ? p.wall_xi[i * kWalls + w] : no_spring;
      if (delta <= 0) {
        if constexpr (Tangential) spring = Vec3{};
        continue;
      }
      const Vec3 nrm = normals[w];
      ContactGeometry g{nrm, delta, ri, p.mass[i], ri - delta, 0.0};
      const Vec3 wi = ang(i);
      Vec3 v_rel = vel(i) - v_wall;
      if constexpr (Rotation) v_rel += cross(wi, (-g.lever_i_m) * nrm);
      max_wall_v = std::max(max_wall_v, -dot(v_rel, nrm));
      max_ov = std::max(max_ov, delta / (2 * ri));
      const ContactOutput c = hertz_mindlin<Tangential, Rolling>(wall_law, g, v_rel, wi, Vec3{}, spring, dt, power);
      elastic += c.elastic_J;
      add(p.fx, p.fy, p.fz, i, c.force_i);
      if constexpr (Rotation) add(p.tx, p.ty, p.tz, i, c.torque_i);
      const double work = dot(c.force_i, v_wall) * dt;
      L.wall_work_J += work;
      L.wall_work_by_wall_J[w] += work;
      L.wall_impulse_Ns[w] += dt * c.force_i;
    }
  }
  L.normal_damping_J += power.normal_damping;
  L.tangential_damping_J += power.tangential_damping;
  L.sliding_J += power.sliding;
  L.rolling_J += power.rolling;
  L.tangential_stiffening_J += power.stiffening;
  L.max_overlap_over_d = max_ov;
  L.max_pair_impact_m_s = max_pair_v;
  L.max_wall_impact_m_s = max_wall_v;
  elastic_J_ = elastic;
}

void System::forces_and_kick() {
  const double zb = box.z_m(t_s);
  if (nlist.stale(p, zb)) nlist.build(p, box.size_m, zb, terms.tangential);
  if (terms.tangential)
    terms.rolling ? compute_forces<true, true>() : compute_forces<true, false>();
  else
    terms.rolling ? compute_forces<false, true>() : compute_forces<false, false>();

  const double dt = dt_s;
  for (std::size_t i = 0; i < p.n; ++i) {
    p.ax[i] = p.fx[i] * p.inv_mass[i] + gravity_m_s2.x;
    p.ay[i] = p.fy[i] * p.inv_mass[i] + gravity_m_s2.y;
    p.az[i] = p.fz[i] * p.inv_mass[i] + gravity_m_s2.z;
    p.vx[i] += p.ax[i] * dt;
    p.vy[i] += p.ay[i] * dt;
    p.vz[i] += p.az[i] * dt;
  }
  if (terms.rotation()) {
    for (std::size_t i = 0; i < p.n; ++i) {
      p.bx[i] = p.tx[i] * p.inv_inertia[i];
      p.by[i] = p.ty[i] * p.inv_inertia[i];
      p.bz[i] = p.tz[i] * p.inv_inertia[i];
      p.wx[i] += p.bx[i] * dt;
      p.wy[i] += p.by[i] * dt;
      p.wz[i] += p.bz[i] * dt;
    }
  }
}

void System::drift() {
  const double dt = dt_s;
  for (std::size_t i = 0; i < p.n; ++i) {
    p.x[i] += p.vx[i] * dt;
    p.y[i] += p.vy[i] * dt;
    p.z[i] += p.vz[i] * dt;
  }
  t_s += dt;
  ++steps;
}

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
