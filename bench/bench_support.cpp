#include "bench_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <malloc.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/engine/pair_contacts.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/scenarios/lammps_dump.hpp"

#ifndef DILATANT_BENCH_CACHE_DIR
#define DILATANT_BENCH_CACHE_DIR "bench-cache"
#endif

namespace dilatant::bench {

namespace {

constexpr std::size_t bed_count = 7400;

// Reads the cached bed into `bed`; false when the file is missing or unusable.
bool read_cached(const std::string& path, ShearedBed& bed) {
  if (!std::filesystem::exists(path)) return false;
  try {
    const DumpFrame f = read_dump(path);
    if (f.particles.size() != bed_count) {
      std::fprintf(stderr, "dilatant bench: %s holds %zu particles, not %zu: rebuilding it\n", path.c_str(),
                   f.particles.size(), bed_count);
      return false;
    }
    bed = ShearedBed{};
    bed.domain = f.domain;
    bed.bottom_z = bed.domain.lo.z;
    bed.top_z = bed.domain.hi.z;
    for (const DumpParticle& d : f.particles) {
      ParticleInit p = d.particle;
      p.material = 0;
      p.group = d.type == free_type ? Group::free : Group::kinematic;
      bed.particles.push_back(p);
      if (d.type == bottom_wall_type) bed.bottom_z = std::max(bed.bottom_z, p.position.z);
    }
    for (const DumpParticle& d : f.particles)
      if (d.type == top_wall_type) bed.top_z = std::min(bed.top_z, d.particle.position.z);
    return true;
  } catch (const Error& e) {
    std::fprintf(stderr, "dilatant bench: cannot use the cached bed (%s): rebuilding it\n", e.what());
    return false;
  }
}

}  // namespace

std::string bed_cache_path() {
  if (const char* env = std::getenv("DILATANT_BENCH_CACHE"); env && *env) return env;
  return std::string(DILATANT_BENCH_CACHE_DIR) + "/sheared_bed_7400_seed1.dump";
}

int bed_type(const ShearedBed& bed, const ParticleInit& p) {
  if (p.group == Group::free) return free_type;
  const double middle = 0.5 * (bed.domain.lo.z + bed.domain.hi.z);
  return p.position.z < middle ? bottom_wall_type : top_wall_type;
}

ShearedBed load_or_build_bed() {
  const std::string path = bed_cache_path();
  ShearedBed bed;
  if (read_cached(path, bed)) return bed;

  ShearedBedSpec spec;
  spec.count = bed_count;
  spec.seed = 1;
  // Settling is deterministic for any thread count, so use what the machine has.
  spec.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::fprintf(stderr, "dilatant bench: settling the %zu-particle bed (once; cached in %s)...\n", spec.count,
               path.c_str());
  bed = build_sheared_bed(spec);

  DumpFrame f;
  f.domain = bed.domain;
  for (const ParticleInit& p : bed.particles) {
    DumpParticle d;
    d.particle = p;
    d.type = bed_type(bed, p);
    // The dump needs a mass (the reader refuses 0); read_cached takes it from the
    // density again, as the bed's particles (mass 0) do.
    d.mass = 4.0 * pi / 3.0 * p.radius * p.radius * p.radius * Material{}.density;
    f.particles.push_back(d);
  }
  // Write to a temporary name and rename, so a concurrent reader never sees half a file.
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long long>(::getpid()));
  write_dump(tmp, f);
  std::filesystem::rename(tmp, target);
  std::fprintf(stderr, "dilatant bench: wrote %s\n", path.c_str());
  // Use exactly what later runs will read back (the dump round-trips, but be sure).
  if (!read_cached(path, bed)) throw SimulationError(path + ": cannot read back the bed just written");
  return bed;
}

SimulationSettings bench_settings(int threads, ContactModel model, bool use_simd) {
  SimulationSettings s;
  s.timestep = 1e-6;
  s.skin = 1e-4;
  s.gravity = {0, 0, 0};
  s.model = model;
  s.use_simd = use_simd;
  s.threads = threads;
  return s;
}

std::unique_ptr<Simulation> make_simulation(const ShearedBed& bed, const SimulationSettings& settings) {
  auto sim = std::make_unique<Simulation>(bed.domain, std::vector<Material>{Material{}}, settings);
  for (const ParticleInit& p : bed.particles) sim->add_particle(p);
  return sim;
}

std::size_t heap_bytes_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

double contacts_per_particle(const Simulation& sim) {
  const PairContacts& c = sim.pair_contacts();
  std::size_t touching = 0;
  for (std::size_t k = 0; k < c.size(); ++k) touching += c.touching(k);
  const std::size_t n = sim.particles().size();
  return n ? 2.0 * static_cast<double>(touching) / static_cast<double>(n) : 0.0;
}

}  // namespace dilatant::bench
