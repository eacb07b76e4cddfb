// dilatant-demo: builds a dense bed between frozen particle walls, shears it and
// reports what the engine did (throughput, contacts, the velocity profile).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "dilatant/common/error.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/pair_contacts.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/kernels/simd.hpp"
#include "dilatant/scenarios/lammps_dump.hpp"
#include "dilatant/scenarios/packing.hpp"
#include "dilatant/scenarios/sheared_bed.hpp"
#include "dilatant/version.hpp"

namespace {
dilatant::ShearedBed load_bed(const std::string& path) {
  const dilatant::DumpFrame f = dilatant::read_dump(path);
  dilatant::ShearedBed bed;
  bed.domain = f.domain;
  bed.bottom_z = f.domain.hi.z;
  bed.top_z = f.domain.lo.z;
  for (const auto& d : f.particles) {
    dilatant::ParticleInit p = d.particle;
    p.group = d.type == 1 ? dilatant::Group::free : dilatant::Group::kinematic;
    if (p.group == dilatant::Group::free) {
      bed.bottom_z = std::min(bed.bottom_z, p.position.z);
      bed.top_z = std::max(bed.top_z, p.position.z);
    }
    bed.particles.push_back(p);
  }
  return bed;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dilatant demo: settle a dense bed, shear it between particle walls, report"};
  dilatant::ShearedBedSpec spec;
  int64_t steps = 20000;
  std::string dump, state;
  app.add_option("--count", spec.count, "particles, wall particles included")->capture_default_str();
  app.add_option("--steps", steps, "shear steps of 1 us after settling")->capture_default_str();
  app.add_option("--threads", spec.threads, "worker threads")->capture_default_str();
  app.add_option("--seed", spec.seed, "random seed of the packing")->capture_default_str();
  app.add_option("--wall-velocity", spec.wall_velocity, "top wall velocity along x [m/s]")->capture_default_str();
  app.add_option("--dump", dump, "write the final state as a LIGGGHTS dump file");
  app.add_option("--state", state, "start from this dump (type 1 free, 2 kinematic) instead of settling");
  app.set_version_flag("--version", dilatant::version_line("dilatant-demo"));
  CLI11_PARSE(app, argc, argv);

  try {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    std::printf("settling %zu particles (%.1f x %.1f mm periodic, diameters %.2f-%.2f mm)...\n", spec.count,
                spec.length_x * 1e3, spec.length_y * 1e3, spec.mean_diameter * (1 - spec.diameter_spread) * 1e3,
                spec.mean_diameter * (1 + spec.diameter_spread) * 1e3);
    const dilatant::ShearedBed bed = state.empty() ? dilatant::build_sheared_bed(spec) : load_bed(state);
    const double settle_s = std::chrono::duration<double>(clock::now() - t0).count();
    std::printf("settled in %.1f s wall time; bed between z = %.2f and %.2f mm\n", settle_s, bed.bottom_z * 1e3,
                bed.top_z * 1e3);

    dilatant::SimulationSettings s;
    s.threads = spec.threads;
    dilatant::Simulation sim(bed.domain, {spec.material}, s);
    for (const auto& p : bed.particles) sim.add_particle(p);
    sim.setup();
    const auto t1 = clock::now();
    sim.run(steps);
    const double run_s = std::chrono::duration<double>(clock::now() - t1).count();
    const double n = static_cast<double>(sim.particles().size());
    std::size_t touching = 0;
    for (std::size_t k = 0; k < sim.pair_contacts().size(); ++k) touching += sim.pair_contacts().touching(k);
    std::printf("sheared %lld steps (%.4f s simulated) at top wall speed %.2f m/s in %.2f s wall time\n",
                static_cast<long long>(steps), sim.time(), spec.wall_velocity, run_s);
    std::printf("throughput: %.3g particle-steps/s on %d thread(s), SIMD %s; %.2f contacts per particle, "
                "%zu neighbour builds\n",
                n * static_cast<double>(steps) / run_s, sim.threads(), dilatant::simd::arch_name(),
                2.0 * static_cast<double>(touching) / n, sim.neighbors().builds());

    // Velocity profile in 8 layers: the shear the walls impose.
    const int layers = 8;
    std::vector<double> sum(layers, 0), cnt(layers, 0);
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!p.is_free(i)) continue;
      int l = static_cast<int>((p.z[i] - bed.bottom_z) / (bed.top_z - bed.bottom_z) * layers);
      l = l < 0 ? 0 : l >= layers ? layers - 1 : l;
      sum[static_cast<std::size_t>(l)] += p.vx[i];
      cnt[static_cast<std::size_t>(l)] += 1;
    }
    std::printf("mean vx by layer (bottom to top) [m/s]:");
    for (int l = 0; l < layers; ++l)
      std::printf(" %.3f", cnt[static_cast<std::size_t>(l)] > 0 ? sum[static_cast<std::size_t>(l)] / cnt[static_cast<std::size_t>(l)] : 0.0);
    std::printf("\n");
    if (!dump.empty()) {
      dilatant::DumpFrame f;
      f.step = sim.step();
      f.domain = sim.domain();
      for (const auto& q : dilatant::snapshot(sim)) {
        dilatant::DumpParticle d;
        d.particle = q;
        d.type = q.group == dilatant::Group::free ? 1 : 2;
        f.particles.push_back(d);
      }
      dilatant::write_dump(dump, f);
      std::printf("wrote %s\n", dump.c_str());
    }
  } catch (const dilatant::Error& e) {
    std::fprintf(stderr, "dilatant-demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
