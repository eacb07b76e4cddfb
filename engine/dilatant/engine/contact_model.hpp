#pragma once
// Run-time choice of contact law, mapped onto the compile-time laws of kernels/.
#include <stdexcept>
#include <string>

#include "dilatant/kernels/hertz.hpp"
#include "dilatant/kernels/hooke.hpp"

namespace dilatant {

enum class ContactModel { hooke, hertz };

inline const char* name_of(ContactModel m) { return m == ContactModel::hooke ? Hooke::name : Hertz::name; }

inline ContactModel contact_model_from_name(const std::string& s) {
  if (s == Hooke::name) return ContactModel::hooke;
  if (s == Hertz::name) return ContactModel::hertz;
  throw std::invalid_argument("unknown contact model '" + s + "' (allowed: hooke, hertz)");
}

/// Calls f(Law{}) with the law type for `m`; the one dispatch point for all loops.
template <class F>
decltype(auto) with_contact_law(ContactModel m, F&& f) {
  switch (m) {
    case ContactModel::hertz: return f(Hertz{});
    case ContactModel::hooke: break;
  }
  return f(Hooke{});
}

}  // namespace dilatant
