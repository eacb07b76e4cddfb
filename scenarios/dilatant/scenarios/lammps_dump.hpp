#pragma once
// LIGGGHTS/LAMMPS `dump custom` text files: the exchange format for running one
// state in both codes. Columns are found by name from the `ITEM: ATOMS` header.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"

namespace dilatant {

/// Bounds of what the readers accept: the neighbour list indexes particles with
/// 32-bit integers, and every type is a material (box.import_free_type's range).
constexpr double max_dump_atoms = 2147483647.0;
constexpr double max_dump_types = 1000.0;

struct DumpParticle {
  ParticleInit particle;  // group and material are left for the caller to set from `type`
  int type = 1;
  double mass = 0;        // 0 when the file has no mass column
};

struct DumpFrame {
  int64_t step = 0;
  Domain domain;  // bounds; periodic from the "pp" flags of ITEM: BOX BOUNDS
  std::vector<DumpParticle> particles;
};

/// Reads the first frame of a dump file. Throws InputError naming the file and
/// line on anything it cannot understand (required: id, x y z and radius or diameter).
DumpFrame read_dump(const std::string& path);
/// The same from a stream; `path` names it in messages.
DumpFrame read_dump(std::istream& in, const std::string& path);

/// Writes one frame, columns `id type radius mass x y z vx vy vz omegax omegay omegaz`
/// at full precision (%.17g), sorted by id.
void write_dump(const std::string& path, const DumpFrame& frame);

/// The simulation's particles as a frame to write: positions wrapped into the domain,
/// masses, and the dump type `type_of` gives each particle (its group and material
/// are set in the ParticleInit it is handed).
DumpFrame dump_frame(const Simulation& sim, int64_t step, const std::function<int(const ParticleInit&)>& type_of);

/// LIGGGHTS needs atom ids >= 1. Ids of an imported file are kept; dilatant's own
/// particles are numbered from 0, so a frame whose smallest id is below 1 gets every
/// id shifted by the same amount to start at 1 (order and gaps kept).
void number_ids_from_one(DumpFrame& frame);

}  // namespace dilatant
