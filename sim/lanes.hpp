#pragma once
// Several contacts at once: GCC's vector type of four doubles (one AVX2 register; two SSE ones on
// older chips). Each lane does exactly the IEEE operations of the scalar code, so a contact gives the
// same bits whether it is computed alone or in a batch. The helpers below have a scalar twin each, so
// one contact law, written once, serves both.
#include <bit>
#include <cmath>
#include <cstdint>

#include "sim/vec3.hpp"

namespace rheomap {

constexpr int kLanes = 4;
using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
using LaneMask = std::int64_t __attribute__((vector_size(kLanes * sizeof(double))));

static_assert(kLanes == 4);
inline Lanes lane_splat(double v) { return Lanes{v, v, v, v}; }  // keeps -0 (0 + -0 would not)

inline double select(bool m, double a, double b) { return m ? a : b; }
inline Lanes select(LaneMask m, Lanes a, Lanes b) { return m ? a : b; }
template <class T>
inline Vec3T<T> select(auto m, Vec3T<T> a, Vec3T<T> b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

inline double lane_sqrt(double a) { return std::sqrt(a); }
inline Lanes lane_sqrt(Lanes a) {
#ifdef __AVX__
  return __builtin_ia32_sqrtpd256(a);
#else
  Lanes r;
  for (int k = 0; k < kLanes; ++k) r[k] = std::sqrt(a[k]);
  return r;
#endif
}

inline double lane_abs(double a) { return std::fabs(a); }
inline Lanes lane_abs(Lanes a) {  // clears the sign bit, like fabs (also of -0)
  const LaneMask magnitude = LaneMask{} + 0x7fffffffffffffff;
  return std::bit_cast<Lanes>(std::bit_cast<LaneMask>(a) & magnitude);
}

// True where a lane holds a nonzero flag (0 or 1 as a double).
inline bool flag_set(double a) { return a != 0; }
inline LaneMask flag_set(Lanes a) { return a != 0; }

}  // namespace rheomap
