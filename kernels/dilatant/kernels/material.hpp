#pragma once
// Material properties and the effective (pair) values of docs/physics.md section 1.
namespace dilatant {

struct Material {
  double youngs_modulus = 1e9;  // Pa
  double poisson_ratio = 0.5;   // -
  double restitution = 0.1;     // -
  double friction = 0.4;        // Coulomb coefficient, -
  double density = 2500.0;      // kg/m^3
};

/// Effective properties of a pair of materials, as LIGGGHTS computes them.
struct MaterialPair {
  double effective_youngs;  // Y* [Pa]
  double effective_shear;   // G* [Pa]
  double restitution;       // e
  double friction;          // mu
};

inline MaterialPair combine(const Material& a, const Material& b) {
  MaterialPair p{};
  p.effective_youngs = 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                              (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  p.effective_shear = 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                             2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
  // LIGGGHTS takes e and mu per type pair from the input; for unlike materials we
  // use the mean, which reduces to the material's own value when both are alike.
  p.restitution = 0.5 * (a.restitution + b.restitution);
  p.friction = 0.5 * (a.friction + b.friction);
  return p;
}

}  // namespace dilatant
