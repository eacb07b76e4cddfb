// Config: every rejection names the source, the key, the value and what is allowed;
// the resolved TOML reads back to the same configuration.
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/engine/contact_model.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/scenarios/box.hpp"
#include "dilatant/scenarios/hopper.hpp"
#include "dilatant/scenarios/particle_wall_cell.hpp"
#include "dilatant/scenarios/run_parameters.hpp"
#include "dilatant/scenarios/scenario.hpp"

namespace dilatant {
namespace {

Config config_for(const Scenario& s) {
  Config c;
  add_common_keys(c);
  s.add_keys(c);
  return c;
}

// Resolves like the runner does (file text, then --set, then the derived checks)
// and returns the error message, or "" when the input is accepted.
std::string error_of(const Scenario& s, const std::string& toml, const std::vector<std::string>& sets = {}) {
  try {
    Config c = config_for(s);
    c.load_text(toml, "in.toml");
    for (const std::string& a : sets) c.assign(a);
    const RunParameters p = derive_run_parameters(c);
    s.check(c, p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const auto shear_cell = make_particle_wall_cell(CellKind::shear_cell);

TEST(Config, DefaultsAreTheStudys) {
  const Config c = config_for(*shear_cell);
  EXPECT_EQ(c.real("material.restitution"), 0.1);
  EXPECT_EQ(c.real("material.friction"), 0.4);
  EXPECT_EQ(c.real("material.density"), 2500);
  EXPECT_EQ(c.real("material.youngs_modulus"), 1e9);
  EXPECT_EQ(c.real("material.poisson_ratio"), 0.5);
  EXPECT_EQ(c.real("particles.mean_diameter"), 0.8e-3);
  EXPECT_EQ(c.real("numerics.timestep"), 1e-6);
  EXPECT_EQ(c.text("contact.model"), "hooke");
  EXPECT_FALSE(c.boolean("contact.tangential_damping"));
  EXPECT_EQ(c.integer("particles.count"), 7400);
  EXPECT_EQ(c.real("shear_cell.wall_pressure"), 300);
  EXPECT_EQ(c.real("shear_cell.length_x"), 9.6e-3);
  const Config g = config_for(*make_particle_wall_cell(CellKind::shear_cell_gravity));
  EXPECT_EQ(g.real("shear_cell_gravity.wall_pressure"), 200);
  EXPECT_EQ(g.real("shear_cell_gravity.wall_velocity"), 4);
  EXPECT_EQ(g.real3("shear_cell_gravity.gravity")[2], -9.81);
  EXPECT_EQ(config_for(*make_particle_wall_cell(CellKind::chute)).real3("chute.gravity")[0], 5.0);
  EXPECT_EQ(config_for(*make_hopper()).integer("particles.count"), 53125);
  EXPECT_EQ(config_for(*make_hopper()).real("hopper.depth"), 8e-3);
  EXPECT_EQ(error_of(*shear_cell, ""), "");
}

TEST(Config, ResolvedTomlRoundTrips) {
  Config a = config_for(*make_box());
  a.load_text(
      "[material]\nrestitution = 0.3\n[box]\nimport_free_type = 2\n"
      "walls = [{point = [0, 0, 0.001], normal = [0, 0, 1], velocity = [0.5, 0, 0]}]\n"
      "[run]\nframe_every = 0.003\n[numerics]\ntimestep = 3.3333333333333335e-07\n",
      "in.toml");
  Config b = config_for(*make_box());
  b.load_text(a.to_toml(), "resolved.toml");
  EXPECT_EQ(a.to_toml(), b.to_toml());
  EXPECT_EQ(b.real("numerics.timestep"), 3.3333333333333335e-07);  // exact, not rounded
  ASSERT_EQ(b.walls("box.walls").size(), 1u);
  EXPECT_EQ(b.walls("box.walls")[0].velocity.x, 0.5);
}

TEST(Config, ContactDurationMatchesPhysicsTable) {
  Material m;
  ContactSettings s;
  EXPECT_NEAR(contact_duration(m, s, ContactModel::hooke, 0.64e-3, 1.0), 12.67e-6, 0.01e-6);
  EXPECT_NEAR(contact_duration(m, s, ContactModel::hooke, 0.8e-3, 1.0), 15.83e-6, 0.01e-6);
  // Hertz: 2.868 (m*^2/(R* Y*^2 v))^(1/5), longer for slower impacts.
  const double hertz = contact_duration(m, s, ContactModel::hertz, 0.64e-3, 1.0);
  EXPECT_NEAR(hertz, 9.571e-6, 0.01e-6);
  EXPECT_NEAR(contact_duration(m, s, ContactModel::hertz, 0.64e-3, 0.5), hertz * std::pow(2.0, 0.2), 1e-12);
}

TEST(ConfigErrors, UnknownKeyNamesFileKeyAndKnownKeys) {
  const std::string e = error_of(*shear_cell, "[material]\nrestitutoin = 0.2\n");
  EXPECT_NE(e.find("in.toml: unknown key 'material.restitutoin'"), std::string::npos) << e;
  EXPECT_NE(e.find("material.restitution"), std::string::npos) << e;
  EXPECT_NE(error_of(*shear_cell, "[materials]\ndensity = 1\n").find("no such section"), std::string::npos);
}

TEST(ConfigErrors, WrongType) {
  EXPECT_EQ(error_of(*shear_cell, "[material]\nrestitution = \"low\"\n"),
            "in.toml: key 'material.restitution' = 'low': expected a number");
  EXPECT_EQ(error_of(*shear_cell, "[particles]\ncount = 7400.5\n"),
            "in.toml: key 'particles.count' = 7400.5: expected an integer");
  EXPECT_EQ(error_of(*shear_cell, "", {"contact.tangential_damping=yes"}),
            "--set: key 'contact.tangential_damping' = yes: expected true or false");
}

TEST(ConfigErrors, RestitutionOutsideZeroOne) {
  EXPECT_EQ(error_of(*shear_cell, "[material]\nrestitution = 0\n"),
            "in.toml: key 'material.restitution' = 0.0: coefficient of restitution must be (0.0, 1.0]");
  EXPECT_EQ(error_of(*shear_cell, "", {"material.restitution=1.5"}),
            "--set: key 'material.restitution' = 1.5: coefficient of restitution must be (0.0, 1.0]");
  EXPECT_EQ(error_of(*shear_cell, "", {"material.restitution=1"}), "");
}

// Integer keys say "an integer from a to b", not a real interval ("[1.0, 1024.0]").
TEST(ConfigErrors, ThreadsZeroNamesTheIntegerRange) {
  Config c = config_for(*shear_cell);
  try {
    c.assign_value("run.threads", int64_t{0}, "--threads");
    FAIL() << "--threads 0 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--threads: key 'run.threads' = 0: worker threads must be an integer from 1 to 1024");
  }
}

TEST(ConfigErrors, PoissonRatioOutsideRange) {
  EXPECT_EQ(error_of(*shear_cell, "[material]\npoisson_ratio = 0.6\n"),
            "in.toml: key 'material.poisson_ratio' = 0.6: Poisson's ratio must be [0.0, 0.5]");
}

TEST(ConfigErrors, TimestepAboveATenthOfContactDuration) {
  const std::string e = error_of(*shear_cell, "[numerics]\ntimestep = 2e-6\n");
  EXPECT_NE(e.find("in.toml: key 'numerics.timestep' = 2e-06: above a tenth of the shortest contact duration"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("t_c = 12.67 us for two particles of 0.64 mm, hooke"), std::string::npos) << e;
  EXPECT_NE(e.find("must be <= 1.267e-06 s"), std::string::npos) << e;
  // Stiffer contacts shorten t_c: the default timestep becomes too long.
  EXPECT_NE(error_of(*shear_cell, "", {"material.youngs_modulus=1e11"}).find("above a tenth"), std::string::npos);
}

TEST(ConfigErrors, GeometryThatCannotHoldTheParticles) {
  const std::string cell = error_of(*shear_cell, "", {"particles.count=300"});
  EXPECT_NE(cell.find("--set: key 'particles.count' = 300: a 9.6 mm x 9.6 mm cell holds a bed only"),
            std::string::npos)
      << cell;
  EXPECT_NE(cell.find("need at least"), std::string::npos) << cell;
  EXPECT_NE(error_of(*shear_cell, "", {"shear_cell.length_x=2e-3"}).find("at least 4 largest diameters"),
            std::string::npos);
  const std::string hopper = error_of(*make_hopper(), "", {"hopper.wall_height=0.1"});
  EXPECT_NE(hopper.find("key 'particles.count' = 53125: fills the hopper to about"), std::string::npos) << hopper;
  EXPECT_NE(error_of(*make_hopper(), "", {"hopper.outlet_width=3e-3"}).find("narrower outlets clog"),
            std::string::npos);
  const std::string box = error_of(*make_box(), "", {"particles.count=100000"});
  EXPECT_NE(box.find("random insertion needs <= 0.25"), std::string::npos) << box;
}

TEST(ConfigErrors, TextChoicesAndBadFiles) {
  EXPECT_EQ(error_of(*shear_cell, "", {"contact.model=hertzian"}),
            "--set: key 'contact.model' = 'hertzian': allowed: hooke, hertz");
  EXPECT_EQ(error_of(*shear_cell, "", {"contact.model=hertz"}), "");  // the study's Hertz check at 1 us
  EXPECT_NE(error_of(*shear_cell, "", {"contact.model=hertz", "contact.impact_velocity=5"}).find("hertz): must be"),
            std::string::npos);
  EXPECT_NE(error_of(*shear_cell, "[material\n").find("in.toml:1:"), std::string::npos);
  EXPECT_NE(error_of(*shear_cell, "", {"restitution"}).find("expected key=value"), std::string::npos);
  Config c = config_for(*shear_cell);
  try {
    c.load_file("/nonexistent/run.toml");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/run.toml: cannot open config file");
  }
  EXPECT_NE(error_of(*make_box(), "", {"box.import=/nonexistent.dump"}).find("no such file"), std::string::npos);
}

TEST(ConfigErrors, CadencesMustFitTheTimestep) {
  EXPECT_NE(error_of(*shear_cell, "", {"run.frame_every=1e-7"}).find("shorter than one timestep"),
            std::string::npos);
  EXPECT_NE(error_of(*shear_cell, "", {"run.frame_every=0.0015"}).find("whole multiple of run.series_every"),
            std::string::npos);
}

}  // namespace
}  // namespace dilatant
