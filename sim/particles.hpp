#pragma once
// Particle state as structure of arrays, kept sorted by neighbour cell; id[k] is the
// input index of the sphere stored at k (outputs are written in input order).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/contact_law.hpp"
#include "sim/vec3.hpp"

namespace rheomap {

constexpr int kWalls = 6;  // x=0, x=Lx, y=0, y=Ly, floor, lid
constexpr int kFloorWall = 4, kLidWall = 5;

struct Particles {
  std::size_t n = 0;
  std::vector<double> x, y, z;     // lab frame, m
  std::vector<double> vx, vy, vz;  // at half steps (leapfrog)
  std::vector<double> ax, ay, az;  // acceleration of the last kick
  std::vector<double> wx, wy, wz;  // angular velocity, half steps
  std::vector<double> bx, by, bz;  // angular acceleration of the last kick
  // v and omega predicted for the next force evaluation, set by the kick (it knows both
  // accelerations the prediction needs).
  std::vector<double> pvx, pvy, pvz, pwx, pwy, pwz;
  std::vector<double> fx, fy, fz, tx, ty, tz;  // force and torque accumulators (0 between steps)
  std::vector<double> rtx, rty, rtz;           // the rolling-friction part of t (0 between steps), for its work
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  std::vector<int> id;
  std::vector<TangentialSpring> wall_spring;  // per (particle, wall): [k * kWalls + w]
  // Bit w set while wall w's spring is live, so the wall loop reads springs only in contact.
  std::vector<std::uint8_t> wall_touching;

  void resize(std::size_t count);
  // Reorder every per-particle array: new slot k takes old slot order[k].
  void permute(const std::vector<int>& order);

 private:
  // permute's buffers, kept so that a re-sort (every neighbour-list build) allocates and clears nothing.
  std::vector<double> scratch_;
  std::vector<int> id_scratch_;
  std::vector<std::uint8_t> touching_scratch_;
  std::vector<TangentialSpring> spring_scratch_;
};

}  // namespace rheomap
