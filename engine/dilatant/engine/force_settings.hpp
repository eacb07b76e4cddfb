#pragma once
// What every contact loop (pairs and walls) needs to know about the run: the law,
// its switches, the timestep and the blow-up threshold. SimulationSettings extends
// it, so the loops take the run's own settings, not a copy.
#include "dilatant/engine/contact_model.hpp"
#include "dilatant/kernels/contact_settings.hpp"

namespace dilatant {

struct ForceSettings {
  ContactModel model = ContactModel::hooke;
  ContactSettings contact;
  bool use_simd = true;               // false: the scalar reference kernel
  double timestep = 1e-6;             // s
  double max_overlap_fraction = 0.5;  // of the smaller radius; beyond it the run stops
  // A pair across a periodic boundary evaluated from both sides, each with its own
  // history, as LIGGGHTS 3.8 does with newton off (pair_kernel.hpp): agreement with
  // it to its own round-off under hertz, at the price of a second, scalar evaluation
  // of those pairs (in a 9.6 mm periodic bed about a sixth of them: 0.78x the speed
  // on BM_FullStep/7400). Off: one evaluation, j receives exactly -F_i.
  bool two_sided_periodic_pairs = false;
};

}  // namespace dilatant
