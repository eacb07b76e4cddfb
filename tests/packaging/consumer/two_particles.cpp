// Two particles approach head-on, collide and separate: the engine as a library.
#include <cstdio>

#include "dilatant/engine/simulation.hpp"
#include "dilatant/version.hpp"

int main() {
  dilatant::Domain domain;
  domain.lo = {0, 0, 0};
  domain.hi = {0.01, 0.01, 0.01};
  dilatant::Simulation sim(domain, {dilatant::Material{}}, dilatant::SimulationSettings{});
  sim.add_particle({0, {0.004, 0.005, 0.005}, {0.1, 0, 0}, {0, 0, 0}, 0.0004});
  sim.add_particle({1, {0.0049, 0.005, 0.005}, {-0.1, 0, 0}, {0, 0, 0}, 0.0004});
  sim.run(2000);
  std::printf("%s: step %lld\n", dilatant::version_line("two_particles").c_str(),
              static_cast<long long>(sim.step()));
  return sim.step() == 2000 ? 0 : 1;
}
