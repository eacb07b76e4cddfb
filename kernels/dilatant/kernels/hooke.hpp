#pragma once
// LIGGGHTS `model hooke` with characteristic velocity (docs/physics.md section 2).
#include <array>
#include <cmath>

#include "dilatant/common/constants.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/law_constants.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/kernels/normal_response.hpp"
#include "dilatant/kernels/simd.hpp"

namespace dilatant {

struct Hooke {
  static constexpr const char* name = "hooke";
  /// What is fixed for a pair, by its place in Constants.
  enum Constant : int { stiffness, normal_damping, constant_count };  // kn, gamma_n
  static_assert(constant_count <= max_pair_constants, "a law's constants must fit a pair slot");
  using Constants = std::array<double, constant_count>;

  static Constants pair_constants(const ContactSettings& s, const MaterialPair& m, double reff, double meff) {
    const double v = s.characteristic_velocity;
    const double y = m.effective_youngs;
    const double kn = 16.0 / 15.0 * std::sqrt(reff) * y *
                      std::pow(15.0 * meff * v * v / (16.0 * std::sqrt(reff) * y), 0.2);
    const double loge = std::log(m.restitution);
    const double gamma_n = std::sqrt(4.0 * meff * kn * loge * loge / (loge * loge + pi * pi));
    Constants c{};
    c[stiffness] = kn, c[normal_damping] = gamma_n;
    return c;
  }

  template <class T>
  DILATANT_KERNEL static NormalResponse<T> normal(const ContactSettings& s, const T* c, const T& deltan, const T& vn) {
    const T& kn = c[stiffness];
    const T& gamma_n = c[normal_damping];
    const T zero(0.0);
    return {kn * deltan - gamma_n * vn, kn, s.tangential_damping ? gamma_n : zero};
  }
};

}  // namespace dilatant
