#include "dilatant/scenarios/size_distribution.hpp"

#include <cmath>
#include <stdexcept>

namespace dilatant {

SizeDistribution size_distribution_from_name(const std::string& name) {
  if (name == "number") return SizeDistribution::by_number;
  if (name == "mass") return SizeDistribution::by_mass;
  throw std::invalid_argument("size distribution '" + name + "': expected 'number' or 'mass'");
}

double diameter_at(double u, double d_min, double d_max, SizeDistribution distribution) {
  if (!(d_max > d_min)) return d_min;
  if (distribution == SizeDistribution::by_number) return d_min + u * (d_max - d_min);
  // By mass: number density ~ d^-3, CDF F(d) = (d_min^-2 - d^-2) / (d_min^-2 - d_max^-2).
  const double a = 1 / (d_min * d_min), b = 1 / (d_max * d_max);
  return 1 / std::sqrt(a - u * (a - b));
}

double mean_diameter_cubed(double d_min, double d_max, SizeDistribution distribution) {
  if (!(d_max > d_min)) return d_min * d_min * d_min;
  if (distribution == SizeDistribution::by_number)
    return (d_max * d_max * d_max * d_max - d_min * d_min * d_min * d_min) / (4 * (d_max - d_min));
  // int d^3 d^-3 dd / int d^-3 dd.
  return 2 * (d_max - d_min) / (1 / (d_min * d_min) - 1 / (d_max * d_max));
}

}  // namespace dilatant
