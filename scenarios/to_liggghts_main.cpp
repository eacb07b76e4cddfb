// dilatant-to-liggghts: writes a LIGGGHTS data file (atom_style granular, read_data)
// from one frame of a frame file (frames.h5) or from a LIGGGHTS/LAMMPS dump.
// docs/scenarios.md "One state in LIGGGHTS and in dilatant".
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/error.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "dilatant/scenarios/lammps_data.hpp"
#include "dilatant/scenarios/lammps_dump.hpp"

using namespace dilatant;

namespace {

bool is_hdf5(const std::string& path) {
  char magic[8] = {};
  std::ifstream(path, std::ios::binary).read(magic, sizeof(magic));
  return std::string(magic, sizeof(magic)) == std::string("\x89HDF\r\n\x1a\n", 8);
}

// Type 1 for free particles, 2 for kinematic (wall) ones: a frame file stores the
// group, not the material.
DumpFrame frame_of_h5(const std::string& path, std::optional<long long> step) {
  const io::FrameReader reader(path);
  const auto& steps = reader.steps();
  if (steps.empty()) throw InputError(path + ": holds no complete frame");
  const std::int64_t chosen = step ? static_cast<std::int64_t>(*step) : steps.back();
  bool found = false;
  for (std::int64_t s : steps) found = found || s == chosen;
  if (!found)
    throw InputError(path + ": no frame at step " + std::to_string(chosen) + " (steps " +
                     std::to_string(steps.front()) + " to " + std::to_string(steps.back()) + ", " +
                          std::to_string(steps.size()) + " frames)");
  io::FrameParts parts;
  parts.contacts = parts.wall_contacts = false;
  const io::Frame f = reader.read(chosen, parts);
  const io::Domain& d = reader.metadata().domain;
  DumpFrame out;
  out.step = f.step;
  out.domain.lo = {d.lo[0], d.lo[1], d.lo[2]};
  out.domain.hi = {d.hi[0], d.hi[1], d.hi[2]};
  out.domain.periodic = {d.periodic[0] != 0, d.periodic[1] != 0, d.periodic[2] != 0};
  for (std::size_t n = 0; n < f.particle_count(); ++n) {
    DumpParticle p;
    p.particle.id = f.id[n];
    p.particle.radius = f.radius[n];
    p.particle.position = {f.position[n][0], f.position[n][1], f.position[n][2]};
    p.particle.velocity = {f.velocity[n][0], f.velocity[n][1], f.velocity[n][2]};
    p.particle.angular_velocity = {f.angular_velocity[n][0], f.angular_velocity[n][1], f.angular_velocity[n][2]};
    p.mass = f.mass[n];
    p.type = f.group[n] == io::group_free ? 1 : 2;
    out.particles.push_back(p);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write a LIGGGHTS data file (atom_style granular) from a frame of frames.h5 or a dump custom file"};
  std::string input, output;
  std::optional<long long> step;
  std::optional<double> density;
  app.add_option("input", input, "frames.h5 (HDF5 frame file) or a LIGGGHTS/LAMMPS dump custom file")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("output", output, "data file to write (read it with LIGGGHTS's read_data)")->required();
  app.add_option("--step", step, "frames.h5: the frame's step (default: the last frame); dumps: their first frame");
  app.add_option("--density", density, "kg/m^3, for dumps without a mass column (otherwise from each mass)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    DumpFrame frame;
    if (is_hdf5(input)) {
      if (density) throw InputError("--density: a frame file stores every mass; give it for dumps only");
      frame = frame_of_h5(input, step);
    } else {
      if (step) throw InputError("--step: a dump is read at its first frame; give --step for frames.h5 only");
      frame = read_dump(input);
      for (DumpParticle& p : frame.particles) {
        if (p.mass > 0) continue;
        if (!density)
          throw InputError(input + ": atom id " + std::to_string(p.particle.id) +
                           " has no mass (no 'mass' column): give --density");
        const double r = p.particle.radius;
        p.mass = 4.0 * pi / 3.0 * r * r * r * *density;  // as LAMMPS from a density
      }
    }
    number_ids_from_one(frame);
    write_data_file(output, frame,
                    "LIGGGHTS data file (atom_style granular) written by dilatant-to-liggghts from " + input +
                        ", step " + std::to_string(frame.step));
    std::printf("wrote %s: %zu atoms, step %lld, box periodic %s%s%s (give LIGGGHTS's boundary to match)\n",
                output.c_str(), frame.particles.size(), static_cast<long long>(frame.step),
                frame.domain.periodic[0] ? "x" : "", frame.domain.periodic[1] ? "y" : "",
                frame.domain.periodic[2] ? "z" : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dilatant-to-liggghts: %s\n", e.what());
    return 1;
  }
  return 0;
}
