#pragma once
// Force and torques of one contact given its geometry and kinematics: the normal
// model, then LIGGGHTS's tangential `history` model with a Coulomb limit
// (docs/physics.md section 4). Shared by particle pairs and walls, for T = double and
// T = simd::Batch alike.
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/normal_response.hpp"
#include "dilatant/kernels/simd.hpp"
#include "dilatant/kernels/vec3.hpp"

namespace dilatant {

template <class T>
struct ContactKinematics {
  Vec3<T> en;        // unit normal, from j (or the wall) to i
  T deltan;          // overlap, > 0 when touching
  Vec3<T> vr;        // v_i - v_j (v_j: wall velocity at the contact)
  Vec3<T> wi, wj;    // angular velocities (wall: zero)
  T cri, crj;        // lever arms r - deltan/2 (wall: crj = 0)
};

template <class T>
struct ContactForces {
  Vec3<T> force;     // on i; -force acts on j
  Vec3<T> torque_i;
  Vec3<T> torque_j;
};

/// -x as an exact IEEE sign flip for T = double and SIMD batches alike. xsimd 8.1
/// implements unary minus on AVX-512 as 0 - x, which turns -(+0) into +0, so the
/// SIMD kernel's zeros (e.g. the shear of a frictionless sliding contact) would
/// differ in sign from the scalar reference's.
template <class T>
DILATANT_KERNEL T negated(const T& x) {
  return T(-1.0) * x;
}

template <class T>
DILATANT_KERNEL Vec3<T> select(const decltype(T() > T())& m, const Vec3<T>& a, const Vec3<T>& b) {
  return {simd::select(m, a.x, b.x), simd::select(m, a.y, b.y), simd::select(m, a.z, b.z)};
}

/// Evaluates one contact. `shear` is the stored tangential displacement, updated in
/// place when `update_history` is set (it is not on the set-up force evaluation of
/// a new run). `c` are the normal model's pair constants.
template <class Model, class T>
DILATANT_KERNEL ContactForces<T> contact_response(const ContactSettings& s, const T* c, const T& mu,
                                         const ContactKinematics<T>& k, Vec3<T>& shear,
                                         double dt, bool update_history) {
  const T zero(0.0);
  const T vn = dot(k.vr, k.en);
  NormalResponse<T> n = Model::normal(s, c, k.deltan, vn);
  if (s.limit_force) n.force = simd::max(n.force, zero);

  const Vec3<T> vt = k.vr - vn * k.en;
  const Vec3<T> vtr = vt + cross(k.en, k.cri * k.wi + k.crj * k.wj);

  Vec3<T> trial = shear;
  if (update_history) {
    trial = trial + T(dt) * vtr;
    trial = trial - dot(trial, k.en) * k.en;  // projection only: magnitude not kept
  }
  Vec3<T> ft = negated(n.kt) * trial;
  const T ft_shear = simd::sqrt(dot(ft, ft));
  const T ft_friction = mu * simd::abs(n.force);
  const auto sliding = ft_shear > ft_friction;
  // Sliding: scale to the Coulomb limit, no damping; the spring is reset to match.
  const T ratio = ft_friction / ft_shear;
  const Vec3<T> ft_slide = ratio * ft;
  const Vec3<T> ft_stick = ft - n.gamma_t * vtr;
  ft = select<T>(sliding, ft_slide, ft_stick);
  if (update_history) {
    const Vec3<T> spring_slide{negated(ft_slide.x) / n.kt, negated(ft_slide.y) / n.kt, negated(ft_slide.z) / n.kt};
    shear = select<T>(sliding, spring_slide, trial);
  }

  ContactForces<T> out;
  out.force = n.force * k.en + ft;
  const Vec3<T> enxft = cross(k.en, ft);
  out.torque_i = negated(k.cri) * enxft;
  out.torque_j = negated(k.crj) * enxft;
  return out;
}

}  // namespace dilatant
