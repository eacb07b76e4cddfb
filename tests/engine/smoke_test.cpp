#include <gtest/gtest.h>
#include <memory>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/material.hpp"

TEST(Smoke, TwoParticlesRun) {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.01, 0.01, 0.01};
  dilatant::SimulationSettings s;
  dilatant::Simulation sim(d, {dilatant::Material{}}, s);
  sim.add_particle({0, {0.004, 0.005, 0.005}, {0.1, 0, 0}, {0, 0, 0}, 0.0004});
  sim.add_particle({1, {0.0049, 0.005, 0.005}, {-0.1, 0, 0}, {0, 0, 0}, 0.0004});
  sim.run(100);
  EXPECT_EQ(sim.step(), 100);
}
