#pragma once
// Shared set-up for the benchmarks and dilatant-export-bed: the settled 7400-particle
// sheared bed, cached as a dump file so that only the first run pays for settling.
#include <cstddef>
#include <memory>
#include <string>

#include "dilatant/engine/contact_model.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/scenarios/sheared_bed.hpp"

namespace dilatant::bench {

/// Dump type of each particle in the cache file (and in the LIGGGHTS data file).
enum BedType : int { free_type = 1, bottom_wall_type = 2, top_wall_type = 3 };

/// The cache file: $DILATANT_BENCH_CACHE if set, else <build dir>/bench-cache/sheared_bed_7400_seed1.dump.
std::string bed_cache_path();

/// The default 7400-particle bed (ShearedBedSpec defaults, seed 1, Table 1 material):
/// read from the cache, or built (settled) and written there first. Prints what it does
/// to stderr.
ShearedBed load_or_build_bed();

/// BedType of a particle of the bed.
int bed_type(const ShearedBed& bed, const ParticleInit& p);

/// The benchmark settings: dt 1 us, skin 0.1 mm, no gravity, hooke with Table 1 material.
SimulationSettings bench_settings(int threads, ContactModel model = ContactModel::hooke, bool use_simd = true);

/// A simulation of `bed` with every particle added (not yet set up).
std::unique_ptr<Simulation> make_simulation(const ShearedBed& bed, const SimulationSettings& settings);

/// Heap bytes in use now (glibc mallinfo2: the main arena plus mmapped blocks). The
/// difference across building and running a Simulation is what it holds: particle
/// store, cell grid, neighbour list, contact state and scratch, whatever their layout.
std::size_t heap_bytes_in_use();

/// Touching pairs times two over particles: the mean coordination number.
double contacts_per_particle(const Simulation& sim);

}  // namespace dilatant::bench
