// Blow-up detection and input validation: a run that can no longer mean anything
// stops with a dilatant::SimulationError that names the step and the particle.
#include <array>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <initializer_list>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/material.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::Simulation;
using dilatant::SimulationError;

dilatant::Domain box(bool periodic) {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.01, 0.01, 0.01};
  d.periodic = {periodic, periodic, periodic};
  return d;
}

// Runs `steps` and returns the SimulationError's message ("" if none was thrown).
std::string error_of(Simulation& sim, int64_t steps) {
  try {
    sim.run(steps);
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

bool names_particle(const std::string& msg, const std::string& ids_regex) {
  return std::regex_search(msg, std::regex("particle id (" + ids_regex + ")\\b"));
}
bool names_step(const std::string& msg) { return std::regex_search(msg, std::regex("step [0-9]+")); }

TEST(Errors, AbsurdInitialOverlap) {
  // Two 0.8 mm spheres overlapping by 80 % of a radius: beyond the sane limit (50 %).
  Simulation sim(box(false), {dtest::table1()}, dtest::table1_settings());
  sim.add_particle({17, {0.005, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, 4e-4});
  sim.add_particle({42, {0.005 + 0.8e-3 - 0.32e-3, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, 4e-4});
  const std::string msg = error_of(sim, 1);
  ASSERT_FALSE(msg.empty()) << "no error for an 80 % overlap";
  EXPECT_TRUE(names_step(msg)) << msg;
  EXPECT_TRUE(names_particle(msg, "17|42")) << msg;
  EXPECT_NE(msg.find("overlap"), std::string::npos) << msg;
}

TEST(Errors, AbsurdOverlapAmongManyContacts) {
  // A 5 x 5 x 5 lattice of touching 0.8 mm spheres (2 um overlaps: sane), one of them
  // pushed 0.32 mm into its +x neighbour: among ~300 contacts the pair loop runs whole
  // SIMD batches, and the deep one must be found there too (and in the scalar path).
  for (bool simd : {true, false}) {
    SCOPED_TRACE(simd ? "SIMD" : "scalar");
    dilatant::SimulationSettings s = dtest::table1_settings();
    s.use_simd = simd;
    Simulation sim(box(false), {dtest::table1()}, s);
    const double r = 4e-4, spacing = 2 * r - 2e-6;
    int64_t id = 0;
    for (int ix = 0; ix < 5; ++ix)
      for (int iy = 0; iy < 5; ++iy)
        for (int iz = 0; iz < 5; ++iz, ++id) {
          const double push = id == 62 ? 0.32e-3 : 0.0;  // the centre one
          sim.add_particle({id, {0.003 + ix * spacing + push, 0.003 + iy * spacing, 0.003 + iz * spacing}, {0, 0, 0},
                            {0, 0, 0}, r});
        }
    const std::string msg = error_of(sim, 1);
    ASSERT_FALSE(msg.empty()) << "no error for an 80 % overlap";
    EXPECT_TRUE(names_particle(msg, "62")) << msg;
    EXPECT_TRUE(names_particle(msg, "87")) << msg;  // its +x neighbour: id + 25
    EXPECT_NE(msg.find("overlap"), std::string::npos) << msg;
  }
}

TEST(Errors, TimestepFarTooLarge) {
  // dt = 50 us, three times the 16 us contact duration: two spheres approaching at
  // 1 m/s jump deep into each other and are shot apart at absurd speeds. Periodic,
  // so the failure is the blow-up itself, not a particle leaving the box.
  dilatant::SimulationSettings s = dtest::table1_settings(5e-5);
  s.health_check_every = 1;
  Simulation sim(box(true), {dtest::table1()}, s);
  const double r = 4e-4;
  for (int k = 0; k < 10; ++k) {
    const double y = 0.001 * (k + 0.5);
    sim.add_particle({2 * k + 100, {0.004, y, 0.005}, {1, 0, 0}, {0, 0, 0}, r});
    sim.add_particle({2 * k + 101, {0.004 + 2 * r + 1e-5, y, 0.005}, {-1, 0, 0}, {0, 0, 0}, r});
  }
  const std::string msg = error_of(sim, 100);
  ASSERT_FALSE(msg.empty()) << "a timestep of 3 t_c ran 100 steps without complaint";
  EXPECT_TRUE(names_step(msg)) << msg;
  EXPECT_TRUE(names_particle(msg, "1[01][0-9]")) << msg;
}

TEST(Errors, ParticleLeavesBoundedBox) {
  Simulation sim(box(false), {dtest::table1()}, dtest::table1_settings());
  sim.add_particle({5, {0.009, 0.005, 0.005}, {10, 0, 0}, {0, 0, 0}, 4e-4});
  const std::string msg = error_of(sim, 1000);  // it leaves after ~100 steps
  ASSERT_FALSE(msg.empty());
  EXPECT_TRUE(names_step(msg)) << msg;
  EXPECT_TRUE(names_particle(msg, "5")) << msg;
  EXPECT_NE(msg.find("left the bounded box along x"), std::string::npos) << msg;
}

TEST(Errors, NonFiniteState) {
  Simulation sim(box(false), {dtest::table1()}, dtest::table1_settings());
  sim.add_particle({8, {0.005, 0.005, 0.005}, {std::numeric_limits<double>::quiet_NaN(), 0, 0}, {0, 0, 0}, 4e-4});
  const std::string msg = error_of(sim, 1);
  ASSERT_FALSE(msg.empty());
  EXPECT_TRUE(names_particle(msg, "8")) << msg;
  EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
}

TEST(Errors, DuplicateIds) {
  Simulation sim(box(false), {dtest::table1()}, dtest::table1_settings());
  sim.add_particle({3, {0.003, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, 4e-4});
  sim.add_particle({3, {0.007, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, 4e-4});
  const std::string msg = error_of(sim, 1);
  ASSERT_FALSE(msg.empty());
  EXPECT_TRUE(names_particle(msg, "3")) << msg;
}

TEST(Errors, InvalidInput) {
  Simulation sim(box(false), {dtest::table1()}, dtest::table1_settings());
  EXPECT_THROW(sim.add_particle({1, {0.005, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, 0.0}), SimulationError);
  EXPECT_THROW(sim.add_particle({-1, {0.005, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, 4e-4}), SimulationError);
  EXPECT_THROW(sim.add_particle({1, {0.005, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, 4e-4, 3}), SimulationError);
  dilatant::SimulationSettings s = dtest::table1_settings();
  s.timestep = 0;
  EXPECT_THROW(Simulation(box(false), {dtest::table1()}, s), SimulationError);
}

}  // namespace
