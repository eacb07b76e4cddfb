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
};

}  // namespace dilatant
