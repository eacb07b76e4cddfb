#pragma once
// LIGGGHTS `model hertz` (docs/physics.md section 3): stiffness grows with the contact
// radius a = sqrt(R* deltan), so only R*, m* and the material values are constant.
#include <array>
#include <cmath>

#include "dilatant/common/constants.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/law_constants.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/kernels/normal_response.hpp"
#include "dilatant/kernels/simd.hpp"

namespace dilatant {

struct Hertz {
  static constexpr const char* name = "hertz";
  /// What is fixed for a pair, by its place in Constants: R*, m*, Y*, G*, beta.
  enum Constant : int { effective_radius, effective_mass, effective_youngs, effective_shear, damping_beta,
                        constant_count };
  static_assert(constant_count <= max_pair_constants, "a law's constants must fit a pair slot");
  using Constants = std::array<double, constant_count>;

  static Constants pair_constants(const ContactSettings&, const MaterialPair& m, double reff, double meff) {
    const double loge = std::log(m.restitution);
    const double beta = loge / std::sqrt(loge * loge + pi * pi);
    Constants c{};
    c[effective_radius] = reff, c[effective_mass] = meff;
    c[effective_youngs] = m.effective_youngs, c[effective_shear] = m.effective_shear, c[damping_beta] = beta;
    return c;
  }

  template <class T>
  DILATANT_KERNEL static NormalResponse<T> normal(const ContactSettings& s, const T* c, const T& deltan, const T& vn) {
    const T& reff = c[effective_radius];
    const T& meff = c[effective_mass];
    const T& yeff = c[effective_youngs];
    const T& geff = c[effective_shear];
    const T& beta = c[damping_beta];
    const T zero(0.0);
    // Lanes that do not touch have deltan < 0; clamp so their (discarded) values stay finite.
    const T a = simd::sqrt(reff * simd::max(deltan, zero));
    const T sn = T(2.0) * yeff * a;
    const T st = T(8.0) * geff * a;
    const T kn = T(4.0 / 3.0) * yeff * a;
    const T factor = T(-2.0 * std::sqrt(5.0 / 6.0)) * beta;
    const T gamma_n = factor * simd::sqrt(sn * meff);
    const T gamma_t = s.tangential_damping ? T(factor * simd::sqrt(st * meff)) : zero;
    return {kn * deltan - gamma_n * vn, st, gamma_t};
  }
};

}  // namespace dilatant
