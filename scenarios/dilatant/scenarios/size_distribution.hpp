#pragma once
// Particle diameters in [d_min, d_max], uniform by number (every diameter equally
// likely: the default) or uniform by mass (every diameter carries the same mass, so
// number density ~ d^-3: how LIGGGHTS's particle distributions weigh their fractions,
// one reading of the study's "size distribution of 0.8 - 1.2 d_m").
#include <string>

namespace dilatant {

enum class SizeDistribution { by_number, by_mass };

/// "number" or "mass" (the key particles.size_distribution); throws std::invalid_argument.
SizeDistribution size_distribution_from_name(const std::string& name);

/// The diameter at quantile u in [0, 1) of the distribution (inverse CDF).
double diameter_at(double u, double d_min, double d_max, SizeDistribution distribution);

/// Mean of d^3 (the mean particle volume is pi/6 of it).
double mean_diameter_cubed(double d_min, double d_max, SizeDistribution distribution);

}  // namespace dilatant
