// dilatant-export-bed: writes the benchmarks' cached sheared bed (building it first
// if the cache is missing) as a LIGGGHTS 3.8 data file for atom_style granular, so
// LIGGGHTS and LAMMPS run from exactly the state dilatant_bench runs from.
//
//   Atoms:      id type diameter density x y z      (type 1 free, 2 bottom wall, 3 top wall)
//   Velocities: id vx vy vz omegax omegay omegaz
// Ids are dilatant's plus one (LAMMPS ids start at 1). Every number is printed with
// %.17g, so it reads back to the same double; the diameter is 2r, exact in binary.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/scenarios/sheared_bed.hpp"
#include "dilatant/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"write the cached 7400-particle sheared bed as a LIGGGHTS data file"};
  std::string out;
  int tiles_x = 1, tiles_y = 1;
  app.add_option("out", out, "data file to write")->required();
  app.add_option("--tiles-x", tiles_x, "copies of the bed along x")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--tiles-y", tiles_y, "copies of the bed along y")->capture_default_str()->check(CLI::PositiveNumber);
  app.set_version_flag("--version", dilatant::version_line("dilatant-export-bed"));
  CLI11_PARSE(app, argc, argv);

  try {
    using namespace dilatant;
    const ShearedBed base = bench::load_or_build_bed();
    const ShearedBed bed = tiles_x * tiles_y == 1 ? base : tile_bed(base, tiles_x, tiles_y);
    const double density = Material{}.density;
    std::FILE* f = std::fopen(out.c_str(), "w");
    if (!f) throw SimulationError(out + ": cannot open for writing");
    std::fprintf(f, "LIGGGHTS data file: dilatant sheared bed (%s, %d x %d tiles)\n\n",
                 bench::bed_cache_path().c_str(), tiles_x, tiles_y);
    std::fprintf(f, "%zu atoms\n3 atom types\n\n", bed.particles.size());
    const char* axis[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
      std::fprintf(f, "%.17g %.17g %slo %shi\n", bed.domain.lo_of(a), bed.domain.hi_of(a), axis[a], axis[a]);
    std::fprintf(f, "\nAtoms\n\n");
    for (const ParticleInit& p : bed.particles)
      std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id + 1),
                   bench::bed_type(bed, p), 2 * p.radius, density, p.position.x, p.position.y, p.position.z);
    std::fprintf(f, "\nVelocities\n\n");
    for (const ParticleInit& p : bed.particles)
      std::fprintf(f, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id + 1), p.velocity.x,
                   p.velocity.y, p.velocity.z, p.angular_velocity.x, p.angular_velocity.y, p.angular_velocity.z);
    if (std::fclose(f) != 0) throw SimulationError(out + ": write failed");
    std::printf("wrote %s: %zu atoms, box %.6g x %.6g x %.6g m, periodic x y\n", out.c_str(), bed.particles.size(),
                bed.domain.length(0), bed.domain.length(1), bed.domain.length(2));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dilatant-export-bed: %s\n", e.what());
    return 1;
  }
  return 0;
}
