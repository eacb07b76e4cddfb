#pragma once
// The room a pair slot (and a wall candidate) keeps for a contact law's constants:
// the laws name theirs (hooke.hpp, hertz.hpp) and assert that they fit.
namespace dilatant {

inline constexpr int max_pair_constants = 5;

}  // namespace dilatant
