#pragma once
// A plain 3-vector for contact math: small, inlined, no aliasing surprises in the force loop.
// Its component type is a double, or Lanes (several contacts at once, see lanes.hpp).
#include <cmath>

namespace rheomap {

template <class T>
struct Vec3T {
  T x{}, y{}, z{};
};
using Vec3 = Vec3T<double>;

template <class T>
inline Vec3T<T> operator+(Vec3T<T> a, Vec3T<T> b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
inline Vec3T<T> operator-(Vec3T<T> a, Vec3T<T> b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
inline Vec3T<T> operator-(Vec3T<T> a) {
  return {-a.x, -a.y, -a.z};
}
template <class S, class T>
inline Vec3T<T> operator*(S s, Vec3T<T> a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
inline Vec3T<T>& operator+=(Vec3T<T>& a, Vec3T<T> b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
template <class T>
inline Vec3T<T>& operator-=(Vec3T<T>& a, Vec3T<T> b) {
  a.x -= b.x;
  a.y -= b.y;
  a.z -= b.z;
  return a;
}
template <class T>
inline T dot(Vec3T<T> a, Vec3T<T> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
inline Vec3T<T> cross(Vec3T<T> a, Vec3T<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
inline T norm2(Vec3T<T> a) {
  return dot(a, a);
}
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

}  // namespace rheomap
