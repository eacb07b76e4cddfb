// Diameters uniform by number and by mass: the drawn diameters have the fractions each
// distribution promises, and the mean volume the scenarios size their boxes with.
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <stdexcept>
#include <vector>

#include "dilatant/common/counter_rng.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/scenarios/packing.hpp"
#include "dilatant/scenarios/size_distribution.hpp"

namespace dilatant {
namespace {

constexpr double d_min = 0.64e-3, d_max = 0.96e-3;  // the study's 0.8-1.2 d_m, d_m = 0.8 mm
constexpr double d_mid = 0.8e-3;

struct Moments {
  double number_below_mid = 0, mass_below_mid = 0, mean_cube = 0, min = 1, max = 0;
};

Moments draw(SizeDistribution distribution, std::uint64_t n) {
  const CounterRng rng(11, 3);
  Moments m;
  double mass = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const double d = diameter_at(rng.uniform(k), d_min, d_max, distribution);
    const double v = d * d * d;
    mass += v;
    m.mean_cube += v / static_cast<double>(n);
    if (d < d_mid) m.number_below_mid += 1.0 / static_cast<double>(n), m.mass_below_mid += v;
    m.min = std::min(m.min, d), m.max = std::max(m.max, d);
  }
  m.mass_below_mid /= mass;
  return m;
}

// 200,000 draws: a fraction's binomial error is at most 0.5/sqrt(2e5) = 1.1e-3, so 0.005
// is over 4 of them; the mean of d^3 scatters by its CV (~0.35 by number) / sqrt(2e5) =
// 8e-4 of itself, so 0.4 % is 5 of those.
constexpr std::uint64_t draws = 200000;

TEST(SizeDistribution, ByNumberEveryDiameterIsEquallyLikely) {
  const Moments m = draw(SizeDistribution::by_number, draws);
  EXPECT_NEAR(m.number_below_mid, 0.5, 0.005);
  // Mass below the middle: int_a^mid d^3 / int_a^b d^3 = (mid^4 - a^4) / (b^4 - a^4) = 0.3721.
  EXPECT_NEAR(m.mass_below_mid, (std::pow(d_mid, 4) - std::pow(d_min, 4)) / (std::pow(d_max, 4) - std::pow(d_min, 4)),
              0.005);
  EXPECT_NEAR(m.mean_cube, mean_diameter_cubed(d_min, d_max, SizeDistribution::by_number), 4e-3 * m.mean_cube);
  EXPECT_GE(m.min, d_min);
  EXPECT_LT(m.max, d_max);
}

TEST(SizeDistribution, ByMassEveryDiameterCarriesTheSameMass) {
  const Moments m = draw(SizeDistribution::by_mass, draws);
  EXPECT_NEAR(m.mass_below_mid, 0.5, 0.005);
  // Number below the middle: (a^-2 - mid^-2) / (a^-2 - b^-2) = 0.648: more small ones.
  const double a = std::pow(d_min, -2), b = std::pow(d_max, -2), c = std::pow(d_mid, -2);
  EXPECT_NEAR(m.number_below_mid, (a - c) / (a - b), 0.005);
  EXPECT_NEAR(m.mean_cube, mean_diameter_cubed(d_min, d_max, SizeDistribution::by_mass), 4e-3 * m.mean_cube);
  EXPECT_GE(m.min, d_min);
  EXPECT_LE(m.max, d_max);
}

TEST(SizeDistribution, NamesAndTheInsertionUseIt) {
  EXPECT_EQ(size_distribution_from_name("number"), SizeDistribution::by_number);
  EXPECT_EQ(size_distribution_from_name("mass"), SizeDistribution::by_mass);
  EXPECT_THROW(size_distribution_from_name("volume"), std::invalid_argument);
  // A loose random insertion of 3000 spheres: by mass, its mean volume is the smaller
  // one the formula gives (11 % below by number), within 3 % (5 x the sample's 0.6 % scatter).
  Domain box;
  box.lo = {0, 0, 0};
  box.hi = {0.03, 0.03, 0.03};
  box.periodic = {true, true, true};
  for (SizeDistribution dist : {SizeDistribution::by_number, SizeDistribution::by_mass}) {
    InsertionSpec spec;
    spec.count = 3000;
    spec.diameter_min = d_min;
    spec.diameter_max = d_max;
    spec.distribution = dist;
    const std::vector<ParticleInit> p = insert_random({box.lo, box.hi}, box, spec);
    double mean_cube = 0;
    for (const ParticleInit& q : p) mean_cube += 8 * q.radius * q.radius * q.radius / static_cast<double>(p.size());
    EXPECT_NEAR(mean_cube, mean_diameter_cubed(d_min, d_max, dist), 0.03 * mean_cube);
  }
  EXPECT_LT(mean_diameter_cubed(d_min, d_max, SizeDistribution::by_mass),
            0.95 * mean_diameter_cubed(d_min, d_max, SizeDistribution::by_number));
}

}  // namespace
}  // namespace dilatant
