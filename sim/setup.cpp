#include "sim/setup.hpp"

#include <numbers>

namespace rheomap {

ActiveTerms active_terms(const Scene& s) {
  ActiveTerms t;
  t.tangential = s.contact.pair.friction > 0 || s.contact.wall.friction > 0;
  t.rolling = s.contact.pair.rolling_friction > 0 || s.contact.wall.rolling_friction > 0;
  return t;
}

System make_system(const Scene& s, const std::vector<SphereState>& spheres, double dt_s) {
  System sys;
  const Material& pm = s.material(s.particles.material);
  const Material& wm = s.material(s.container.wall_material);
  sys.pair_law = make_contact_law(effective_youngs_pa(pm, pm, s.numerics.stiffness_scale),
                                  effective_shear_pa(pm, pm, s.numerics.stiffness_scale), s.contact.pair.restitution,
                                  s.contact.pair.friction, s.contact.pair.rolling_friction);
  sys.wall_law = make_contact_law(effective_youngs_pa(pm, wm, s.numerics.stiffness_scale),
                                  effective_shear_pa(pm, wm, s.numerics.stiffness_scale), s.contact.wall.restitution,
                                  s.contact.wall.friction, s.contact.wall.rolling_friction);
  sys.terms = active_terms(s);
  sys.gravity_m_s2 = s.gravity_m_s2;
  sys.box.size_m = s.container.size_m;
  sys.box.host = s.host;
  sys.dt_s = dt_s;
  sys.nlist.skin_m = s.numerics.skin_over_d * s.particles.mean_diameter_m();
  Particles& p = sys.p;
  p.resize(spheres.size());
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const SphereState& q = spheres[k];
    const double r = 0.5 * q.diameter_m;
    p.x[k] = q.position_m.x;
    p.y[k] = q.position_m.y;
    p.z[k] = q.position_m.z;
    p.vx[k] = q.velocity_m_s.x;
    p.vy[k] = q.velocity_m_s.y;
    p.vz[k] = q.velocity_m_s.z;
    p.wx[k] = q.angular_velocity_rad_s.x;
    p.wy[k] = q.angular_velocity_rad_s.y;
    p.wz[k] = q.angular_velocity_rad_s.z;
    // No kick yet (a = 0): the first force evaluation sees the given velocities.
    p.pvx[k] = p.vx[k];
    p.pvy[k] = p.vy[k];
    p.pvz[k] = p.vz[k];
    p.pwx[k] = p.wx[k];
    p.pwy[k] = p.wy[k];
    p.pwz[k] = p.wz[k];
    p.radius[k] = r;
    p.mass[k] = pm.density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    p.inv_mass[k] = 1.0 / p.mass[k];
    p.inv_inertia[k] = 1.0 / (0.4 * p.mass[k] * r * r);
    p.id[k] = static_cast<int>(k);
  }
  return sys;
}

std::vector<SphereState> explicit_spheres(const Scene& s) {
  std::vector<SphereState> out;
  for (const auto& e : s.particles.explicit_particles)
    out.push_back({e.position_m, e.velocity_m_s, e.angular_velocity_rad_s, e.diameter_m});
  return out;
}

}  // namespace rheomap
