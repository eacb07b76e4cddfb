#pragma once
// Mathematical constants, defined once. pi is LAMMPS's MY_PI to the last digit, the
// same double as M_PI, so every formula that used either keeps its bytes.
namespace dilatant {

inline constexpr double pi = 3.14159265358979323846;

}  // namespace dilatant
