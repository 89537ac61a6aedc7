#include "sim/particles.hpp"

namespace rheomap {
namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<int>& order, std::vector<T>& scratch) {
  scratch.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}
}  // namespace

void Particles::resize(std::size_t count) {
  n = count;
  for (auto* v :
       {&x,   &y,   &z,   &vx,  &vy, &vz, &ax, &ay, &az, &wx, &wy,  &wz,  &bx,  &by,     &bz,   &pvx,      &pvy,
        &pvz, &pwx, &pwy, &pwz, &fx, &fy, &fz, &tx, &ty, &tz, &rtx, &rty, &rtz, &radius, &mass, &inv_mass, &inv_inertia})
    v->assign(count, 0.0);
  id.assign(count, 0);
  wall_touching.assign(count, 0);
  wall_spring.assign(count * kWalls, TangentialSpring{});
}

void Particles::permute(const std::vector<int>& order) {
  // The force accumulators are 0 here and need no permuting.
  for (auto* v : {&x,  &y,  &z,   &vx,  &vy,  &vz,  &ax,  &ay,  &az,     &wx,   &wy,       &wz,         &bx,
                  &by, &bz, &pvx, &pvy, &pvz, &pwx, &pwy, &pwz, &radius, &mass, &inv_mass, &inv_inertia})
    apply(*v, order, scratch_);
  apply(id, order, id_scratch_);
  apply(wall_touching, order, touching_scratch_);
  spring_scratch_.resize(wall_spring.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int w = 0; w < kWalls; ++w) spring_scratch_[k * kWalls + w] = wall_spring[order[k] * kWalls + w];
  wall_spring.swap(spring_scratch_);
}

}  // namespace rheomap
