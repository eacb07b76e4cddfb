#pragma once
// Shared helpers for the engine's physics tests: the study's material (docs/physics.md
// section 7), a counter-based random generator, and the split of a recorded contact
// force into its normal and tangential parts.
#include <cmath>
#include <cstdint>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/counter_rng.hpp"
#include "dilatant/engine/simulation.hpp"

namespace dtest {

using dilatant::pi;

/// Table 1: e = 0.1, mu = 0.4, rho = 2500, Y = 1e9, nu = 0.5.
inline dilatant::Material table1() {
  dilatant::Material m;
  m.youngs_modulus = 1e9;
  m.poisson_ratio = 0.5;
  m.restitution = 0.1;
  m.friction = 0.4;
  m.density = 2500.0;
  return m;
}

/// hooke, V = 1 m/s, limitForce off, tangential damping off, no gravity.
inline dilatant::SimulationSettings table1_settings(double dt = 1e-6) {
  dilatant::SimulationSettings s;
  s.timestep = dt;
  s.skin = 1e-4;
  s.gravity = {0, 0, 0};
  s.model = dilatant::ContactModel::hooke;
  s.contact.characteristic_velocity = 1.0;
  s.contact.limit_force = false;
  s.contact.tangential_damping = false;
  return s;
}

inline double sphere_mass(double r, double rho = 2500.0) { return rho * 4.0 / 3.0 * pi * r * r * r; }

/// Counter-based draws over (seed, a, b): stream a of the seed, counter b
/// (common/dilatant/common/counter_rng.hpp), the same on every standard library.
inline uint64_t hash64(uint64_t seed, uint64_t a, uint64_t b = 0) { return dilatant::CounterRng(seed, a).bits(b); }
/// Uniform in [0, 1) from the top 53 bits.
inline double uniform(uint64_t seed, uint64_t a, uint64_t b = 0) { return dilatant::CounterRng(seed, a).uniform(b); }
inline double uniform(uint64_t seed, uint64_t a, uint64_t b, double lo, double hi) {
  return dilatant::CounterRng(seed, a).uniform(b, lo, hi);
}

/// A contact force split along the unit normal `en` (from j, or the wall, to i).
struct ForceSplit {
  double fn;          // normal component, positive = repulsive
  dilatant::Vec3d ft; // tangential part
  double ft_norm;
};
inline ForceSplit split(const dilatant::Vec3d& f, const dilatant::Vec3d& branch) {
  const double len = std::sqrt(dot(branch, branch));
  const dilatant::Vec3d en = (1.0 / len) * branch;
  ForceSplit s;
  s.fn = dot(f, en);
  s.ft = f - s.fn * en;
  s.ft_norm = std::sqrt(dot(s.ft, s.ft));
  return s;
}

/// |value - printed| within half a unit of the printed value's last significant digit.
inline bool matches_printed(double value, double printed, int significant_digits) {
  const double unit = std::pow(10.0, std::floor(std::log10(std::fabs(printed))) - (significant_digits - 1));
  return std::fabs(value - printed) <= 0.5 * unit * (1 + 1e-9);
}

/// Damped linear oscillator contact duration pi / (omega0 sqrt(1 - zeta^2)).
inline double hooke_contact_time(double kn, double gamma_n, double meff) {
  const double omega0 = std::sqrt(kn / meff);
  const double zeta = gamma_n / (2.0 * std::sqrt(meff * kn));
  return pi / (omega0 * std::sqrt(1.0 - zeta * zeta));
}

}  // namespace dtest
