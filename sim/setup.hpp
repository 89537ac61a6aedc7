#pragma once
// Turning a scene and a list of spheres into a ready System.
#include <vector>

#include "sim/scene.hpp"
#include "sim/system.hpp"

namespace rheomap {

struct SphereState {
  Vec3 position_m;  // container frame
  Vec3 velocity_m_s;
  Vec3 angular_velocity_rad_s;
  double diameter_m = 0;
};

ActiveTerms active_terms(const Scene& s);
// The box starts at rest at z = 0; the drive is set by the caller (Container).
System make_system(const Scene& s, const std::vector<SphereState>& spheres, double dt_s);
std::vector<SphereState> explicit_spheres(const Scene& s);

}  // namespace rheomap
