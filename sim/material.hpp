#pragma once
// Bulk material constants and the Hertz-Mindlin effective moduli of a material pair.
#include <cmath>
#include <string>

namespace rheomap {

struct Material {
  std::string name;
  double density_kg_m3 = 0;
  double youngs_modulus_pa = 0;
  double poisson = 0;

  double shear_modulus_pa() const { return youngs_modulus_pa / (2.0 * (1.0 + poisson)); }
};

// 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j  (docs/design.md section 2).
inline double effective_youngs_pa(const Material& a, const Material& b, double stiffness_scale) {
  const double inv = (1 - a.poisson * a.poisson) / a.youngs_modulus_pa + (1 - b.poisson * b.poisson) / b.youngs_modulus_pa;
  return stiffness_scale / inv;
}

// 1/G* = 2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j.
inline double effective_shear_pa(const Material& a, const Material& b, double stiffness_scale) {
  const double inv =
      2 * (2 - a.poisson) * (1 + a.poisson) / a.youngs_modulus_pa + 2 * (2 - b.poisson) * (1 + b.poisson) / b.youngs_modulus_pa;
  return stiffness_scale / inv;
}

// Materials a scene may name without defining them.
Material builtin_material(const std::string& name, bool* found);

}  // namespace rheomap
