#include "dilatant/scenarios/run_parameters.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "dilatant/common/constants.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/engine/contact_model.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/hooke.hpp"
#include "dilatant/kernels/material.hpp"

namespace dilatant {

namespace {

std::string fmt4(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
}  // namespace

void add_common_keys(Config& c) {
  c.add_integer("run.seed", 1, "random seed of the packing", Range::non_negative());
  c.add_integer("run.threads", 1, "worker threads", Range::closed(1, 1024));
  c.add_real("run.duration", 25.0, "s", "simulated time to run (used when run.steps = 0)", Range::non_negative());
  c.add_integer("run.steps", 0, "steps to run in total; 0: from run.duration", Range::non_negative());
  c.add_real("run.frame_every", 0.1, "s", "simulated time between stored frames", Range::positive());
  c.add_real("run.series_every", 1e-3, "s", "simulated time between time-series rows", Range::positive());
  c.add_integer("run.checkpoint_every", 10, "frames between checkpoints", Range::closed(1, 1e9));

  c.add_integer("particles.count", 7400, "particles in total, wall particles included", Range::closed(1, 1e9));
  c.add_real("particles.mean_diameter", 0.8e-3, "m", "mean particle diameter d_m", Range::positive());
  c.add_real("particles.diameter_min_ratio", 0.8, "1", "smallest diameter / d_m", Range{0, 1, true, false});
  c.add_real("particles.diameter_max_ratio", 1.2, "1", "largest diameter / d_m", Range::closed(1, 10));
  c.add_text("particles.size_distribution", "number",
             "diameters uniform by number (each equally likely) or by mass (each carries the same mass, "
             "as LIGGGHTS weighs distributions)",
             {"number", "mass"});

  c.add_real("material.density", 2500, "kg/m^3", "particle density rho_s", Range::positive());
  c.add_real("material.youngs_modulus", 1e9, "Pa", "Young's modulus", Range::positive());
  c.add_real("material.poisson_ratio", 0.5, "1", "Poisson's ratio", Range::closed(0, 0.5));
  c.add_real("material.restitution", 0.1, "1", "coefficient of restitution", Range{0, 1, true, false});
  c.add_real("material.friction", 0.4, "1", "friction coefficient (particle-particle and particle-wall)",
             Range::non_negative());

  c.add_text("contact.model", "hooke", "normal contact law", {"hooke", "hertz"});
  c.add_real("contact.characteristic_velocity", 1.0, "m/s",
             "characteristic velocity of the Hookean stiffness",
             Range::positive());
  c.add_real("contact.impact_velocity", 0.5, "m/s",
             "impact speed at which the Hertz contact duration is checked against the timestep "
             "(neighbours in dense flow collide far slower)",
             Range::positive());
  c.add_bool("contact.tangential_damping", false, "tangential damping (LIGGGHTS tangential_damping)");
  c.add_bool("contact.limit_force", false, "clip the normal force at zero (LIGGGHTS limitForce)");
  c.add_text("contact.history", "zero_on_separation", "tangential history of a pair that separates",
             {"zero_on_separation", "keep_until_rebuild"});
  c.add_bool("contact.two_sided_periodic_pairs", false,
             "evaluate pairs across a periodic boundary from both sides, as LIGGGHTS 3.8 does with newton off "
             "(agreement to its round-off under hertz; slower)");

  c.add_real("numerics.timestep", 1e-6, "s", "timestep", Range::positive());
  c.add_real("numerics.skin", 1e-4, "m", "neighbour-list skin", Range::positive());
  c.add_bool("numerics.use_simd", true, "SIMD pair kernel (false: the scalar reference)");
}

double contact_duration(const Material& m, const ContactSettings& s, ContactModel model, double d,
                        double impact_velocity) {
  const double r = 0.5 * d;
  const double reff = 0.5 * r;
  const double meff = 0.5 * m.density * 4.0 / 3.0 * pi * r * r * r;
  const MaterialPair pair = combine(m, m);
  if (model == ContactModel::hooke) {
    const Hooke::Constants k = Hooke::pair_constants(s, pair, reff, meff);
    const double omega0 = std::sqrt(k[0] / meff);
    const double zeta = k[1] / (2 * std::sqrt(k[0] * meff));
    return pi / (omega0 * std::sqrt(1 - zeta * zeta));
  }
  // Elastic Hertz impact at speed v: t_c = 2.868 (m*^2 / (R* Y*^2 v))^(1/5).
  const double y = pair.effective_youngs, v = impact_velocity;
  return 2.868 * std::pow(meff * meff / (reff * y * y * v), 0.2);
}

RunParameters derive_run_parameters(const Config& c) {
  RunParameters p;
  p.material.density = c.real("material.density");
  p.material.youngs_modulus = c.real("material.youngs_modulus");
  p.material.poisson_ratio = c.real("material.poisson_ratio");
  p.material.restitution = c.real("material.restitution");
  p.material.friction = c.real("material.friction");

  SimulationSettings& s = p.settings;
  s.timestep = c.real("numerics.timestep");
  s.skin = c.real("numerics.skin");
  s.use_simd = c.boolean("numerics.use_simd");
  s.threads = static_cast<int>(c.integer("run.threads"));
  s.model = contact_model_from_name(c.text("contact.model"));
  s.contact.characteristic_velocity = c.real("contact.characteristic_velocity");
  s.contact.tangential_damping = c.boolean("contact.tangential_damping");
  s.contact.limit_force = c.boolean("contact.limit_force");
  s.two_sided_periodic_pairs = c.boolean("contact.two_sided_periodic_pairs");
  s.contact.history = c.text("contact.history") == "keep_until_rebuild" ? HistoryMode::keep_until_rebuild
                                                                        : HistoryMode::zero_on_separation;

  p.mean_diameter = c.real("particles.mean_diameter");
  p.diameter_min = p.mean_diameter * c.real("particles.diameter_min_ratio");
  p.diameter_max = p.mean_diameter * c.real("particles.diameter_max_ratio");
  p.size_distribution = size_distribution_from_name(c.text("particles.size_distribution"));
  p.count = static_cast<std::size_t>(c.integer("particles.count"));
  p.seed = static_cast<uint64_t>(c.integer("run.seed"));

  p.contact_duration =
      contact_duration(p.material, s.contact, s.model, p.diameter_min, c.real("contact.impact_velocity"));
  if (!(p.contact_duration > 0) || !std::isfinite(p.contact_duration))
    throw ConfigError(c.describe("particles.diameter_min_ratio") + "with particles.mean_diameter = " +
                      fmt4(p.mean_diameter) + " m and the material, the contact duration of the smallest particles (" +
                      fmt4(p.diameter_min) + " m) is not a positive number: use a less extreme size range or material");
  // A particle costs about 1.6 KB in the engine (store, lists, histories, the two
  // contact tables); 2 KB
  // with the insertion and output copies. A count the machine cannot hold is
  // refused here rather than failing to allocate half way through the set-up.
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  if (memory > 0 && static_cast<double>(p.count) * 2048 > memory)
    throw ConfigError(c.describe("particles.count") + "needs about " + fmt4(static_cast<double>(p.count) * 2048 / 1e9) +
                      " GB, more than this machine's " + fmt4(memory / 1e9) + " GB");
  if (s.timestep > 0.1 * p.contact_duration)
    throw ConfigError(c.describe("numerics.timestep") + "above a tenth of the shortest contact duration (t_c = " +
                      fmt4(p.contact_duration * 1e6) + " us for two particles of " +
                      fmt4(p.diameter_min * 1e3) + " mm, " + c.text("contact.model") +
                      "): must be <= " + fmt4(0.1 * p.contact_duration) + " s");
  if (s.skin > p.diameter_min)
    throw ConfigError(c.describe("numerics.skin") + "must not exceed the smallest diameter (" +
                      fmt4(p.diameter_min) + " m = particles.mean_diameter x particles.diameter_min_ratio)");

  const double dt = s.timestep;
  // Steps are counted in 64-bit integers; 2^62 keeps step + frame_steps from overflowing.
  constexpr double max_steps = 4.6e18;
  auto steps_in = [&](const char* key) {
    const double n = c.real(key) / dt;
    if (!(n <= max_steps))
      throw ConfigError(c.describe(key) + "is " + fmt4(n) + " timesteps of " + fmt4(dt) + " s; at most " +
                        fmt4(max_steps) + " (" + fmt4(max_steps * dt) + " s)");
    return static_cast<int64_t>(std::llround(n));
  };
  auto steps_of = [&](const char* key) {
    const int64_t n = steps_in(key);
    if (n < 1) throw ConfigError(c.describe(key) + "shorter than one timestep (" + fmt4(dt) + " s)");
    return n;
  };
  p.frame_steps = steps_of("run.frame_every");
  p.series_steps = steps_of("run.series_every");
  if (p.frame_steps % p.series_steps != 0)
    throw ConfigError(c.describe("run.frame_every") + "must be a whole multiple of run.series_every (" +
                      fmt4(c.real("run.series_every")) + " s), so checkpoints fall on series rows");
  p.end_step = c.integer("run.steps") > 0 ? c.integer("run.steps")
                                          : steps_in("run.duration");
  p.checkpoint_every = c.integer("run.checkpoint_every");
  return p;
}

}  // namespace dilatant
