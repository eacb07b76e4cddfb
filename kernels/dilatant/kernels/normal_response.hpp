#pragma once
namespace dilatant {

/// What a normal model hands to the tangential model: the normal force (scalar along
/// en, positive = repulsive), the tangential stiffness and damping of this contact.
template <class T>
struct NormalResponse {
  T force;
  T kt;
  T gamma_t;
};

}  // namespace dilatant
