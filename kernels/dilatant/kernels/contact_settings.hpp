#pragma once
// Switches shared by every contact law (LIGGGHTS pair_style gran keywords).
namespace dilatant {

/// What happens to the tangential history of a pair that separates.
enum class HistoryMode {
  zero_on_separation,  // LAMMPS: shear is zeroed as soon as the pair stops touching
  keep_until_rebuild,  // LIGGGHTS 3.8: kept (frozen) after separating; a neighbour rebuild keeps
                       // it only for pairs that overlap at that moment
};

struct ContactSettings {
  double characteristic_velocity = 1.0;  // m/s, hooke only
  bool tangential_damping = false;       // gamma_t = gamma_n (hooke) when on
  bool limit_force = false;              // clip Fn >= 0 when on
  HistoryMode history = HistoryMode::zero_on_separation;
};

}  // namespace dilatant
