#include "dilatant/scenarios/lammps_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <unordered_map>
#include <unordered_set>
#include <memory>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "dilatant/common/constants.hpp"  // pi: MY_PI of LAMMPS
#include "dilatant/common/error.hpp"
#include "dilatant/common/text_number.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"

namespace dilatant {

namespace {

using text::fail;
using text::integer;
using text::number;

// The whitespace-separated words of a line before any '#' (what `>>` into strings
// splits, without a stream per line), into `out`, whose strings are reused from line
// to line: no allocation per word once they have grown (a 53,125-particle file has
// 740,000 words).
void split_words(const std::string& text, std::vector<std::string>& out) {
  const std::size_t end = std::min(text.size(), text.find('#'));
  const char* space = " \t\n\v\f\r";
  std::size_t n = 0;
  for (std::size_t a = text.find_first_not_of(space); a < end; ++n) {
    const std::size_t b = std::min(end, text.find_first_of(space, a));
    if (n == out.size()) out.emplace_back();
    out[n].assign(text, a, b - a);
    a = b < end ? text.find_first_not_of(space, b) : end;
  }
  out.resize(n);
}

std::string join(const std::vector<std::string>& t) {
  std::string s;
  for (const std::string& x : t) s += (s.empty() ? "" : " ") + x;
  return s;
}

}  // namespace

DumpFrame read_data_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open data file");
  return read_data_file(in, path);
}

DumpFrame read_data_file(std::istream& in, const std::string& path) {
  DumpFrame frame;
  std::string text;
  std::size_t line = 0;
  if (!std::getline(in, text)) throw InputError(path + ": empty data file (expected a title line)");
  ++line;  // the title line is a comment

  long long natoms = -1, ntypes = 1;
  bool bounds[3] = {false, false, false};
  bool have_atoms = false, have_velocities = false;
  std::unordered_map<int64_t, std::size_t> index;  // id -> position in frame.particles
  struct Velocity {
    std::size_t line;
    Vec3d v, w;
  };
  std::vector<std::pair<int64_t, Velocity>> velocities;  // in file order
  std::unordered_set<int64_t> velocity_ids;

  // The next non-blank line of a section; fails naming what is missing.
  std::vector<std::string> row_words;  // a section line's words, reused
  auto section_row = [&](const char* section, long long n, long long have) -> const std::vector<std::string>& {
    for (;;) {
      if (!std::getline(in, text))
        fail(path, line, std::string("file ends in the ") + section + " section after " + std::to_string(have) +
                             " of " + std::to_string(n) + " lines");
      ++line;
      split_words(text, row_words);
      if (!row_words.empty()) return row_words;
    }
  };

  while (std::getline(in, text)) {
    ++line;
    std::vector<std::string> t;
    split_words(text, t);
    if (t.empty()) continue;
    const std::string word = t[0];
    if (t.size() == 1 && (word == "Atoms" || word == "Velocities")) {
      if (natoms < 0) fail(path, line, "section '" + word + "' before the header's 'N atoms' line");
      if (word == "Atoms") {
        if (have_atoms) fail(path, line, "a second 'Atoms' section");
        for (int a = 0; a < 3; ++a)
          if (!bounds[a])
            fail(path, line, std::string("the header has no '") + "xyz"[a] + "lo " + "xyz"[a] + "hi' line");
        // Room for the header's count, up to 65,536 (a header may claim 2^31 atoms
        // in a file of three lines; beyond the cap the arrays grow as read).
        const auto expected = static_cast<std::size_t>(std::min<long long>(natoms, 1 << 16));
        index.reserve(expected);
        frame.particles.reserve(expected);
        for (long long n = 0; n < natoms; ++n) {
          const std::vector<std::string>& r = section_row("Atoms", natoms, n);
          if (r.size() != 7 && r.size() != 10)
            fail(path, line, "Atoms line has " + std::to_string(r.size()) +
                                 " values; atom_style granular needs 7 (id type diameter density x y z) or 10 "
                                 "(with image flags)");
          DumpParticle d;
          d.particle.id = integer(path, line, r[0], "atom id");
          if (d.particle.id < 1) fail(path, line, "atom id " + r[0] + " must be positive");
          const long long type = integer(path, line, r[1], "atom type");
          if (type < 1 || type > ntypes)
            fail(path, line, "atom type " + r[1] + " outside 1.." + std::to_string(ntypes) + " (header: " +
                                 std::to_string(ntypes) + " atom types)");
          d.type = static_cast<int>(type);
          const double diameter = number(path, line, r[2], "diameter");
          const double density = number(path, line, r[3], "density");
          if (!(diameter > 0)) fail(path, line, "diameter " + r[2] + " must be positive");
          if (!(density > 0)) fail(path, line, "density " + r[3] + " must be positive");
          const double radius = 0.5 * diameter;
          d.particle.radius = radius;
          d.mass = 4.0 * pi / 3.0 * radius * radius * radius * density;  // as LAMMPS's atom_vec_sphere
          d.particle.position = {number(path, line, r[4], "x"), number(path, line, r[5], "y"),
                                 number(path, line, r[6], "z")};
          for (std::size_t k = 7; k < r.size(); ++k) integer(path, line, r[k], "image flag");
          if (!index.emplace(d.particle.id, frame.particles.size()).second)
            fail(path, line, "atom id " + r[0] + " appears twice");
          frame.particles.push_back(d);
        }
        have_atoms = true;
      } else {
        if (have_velocities) fail(path, line, "a second 'Velocities' section");
        for (long long n = 0; n < natoms; ++n) {
          const std::vector<std::string>& r = section_row("Velocities", natoms, n);
          if (r.size() != 7)
            fail(path, line, "Velocities line has " + std::to_string(r.size()) +
                                 " values; atom_style granular needs 7 (id vx vy vz omegax omegay omegaz)");
          Velocity v;
          v.line = line;
          const int64_t id = integer(path, line, r[0], "atom id");
          v.v = {number(path, line, r[1], "vx"), number(path, line, r[2], "vy"), number(path, line, r[3], "vz")};
          v.w = {number(path, line, r[4], "omegax"), number(path, line, r[5], "omegay"),
                 number(path, line, r[6], "omegaz")};
          if (!velocity_ids.insert(id).second) fail(path, line, "atom id " + r[0] + " appears twice in Velocities");
          velocities.emplace_back(id, v);
        }
        have_velocities = true;
      }
      continue;
    }
    if (have_atoms || have_velocities)
      fail(path, line, "'" + join(t) + "': only the sections Atoms and Velocities are read (atom_style granular)");
    // Header lines.
    if (t.size() == 2 && t[1] == "atoms") {
      natoms = integer(path, line, t[0], "atom count");
      if (natoms < 1 || natoms > static_cast<long long>(max_dump_atoms))
        fail(path, line, "atom count " + t[0] + " must be from 1 to " + std::to_string(static_cast<long long>(max_dump_atoms)));
    } else if (t.size() == 3 && t[1] == "atom" && t[2] == "types") {
      ntypes = integer(path, line, t[0], "atom type count");
      if (ntypes < 1 || ntypes > static_cast<long long>(max_dump_types))
        fail(path, line, "atom type count " + t[0] + " must be from 1 to " +
                             std::to_string(static_cast<long long>(max_dump_types)) + " (one material each)");
    } else if (t.size() == 4 && t[2].size() == 3 && t[2].substr(1) == "lo" && t[3] == t[2].substr(0, 1) + "hi" &&
               (t[2][0] == 'x' || t[2][0] == 'y' || t[2][0] == 'z')) {
      const int a = t[2][0] - 'x';
      const double lo = number(path, line, t[0], "box bound"), hi = number(path, line, t[1], "box bound");
      if (!(hi > lo)) fail(path, line, "box bounds " + t[0] + " " + t[1] + ": hi must exceed lo");
      (a == 0 ? frame.domain.lo.x : a == 1 ? frame.domain.lo.y : frame.domain.lo.z) = lo;
      (a == 0 ? frame.domain.hi.x : a == 1 ? frame.domain.hi.y : frame.domain.hi.z) = hi;
      bounds[a] = true;
    } else if (t.size() == 6 && t[3] == "xy" && t[4] == "xz" && t[5] == "yz") {
      fail(path, line, "triclinic boxes (xy xz yz) are not supported");
    } else if (t.size() >= 2 && t[0] == "0") {
      // "0 bonds", "0 bond types", ...: nothing of the kind, harmless.
    } else {
      fail(path, line, "'" + join(t) + "' is not a header line of an atom_style granular data file "
                                       "(N atoms, N atom types, lo hi xlo xhi/ylo yhi/zlo zhi) nor a section "
                                       "(Atoms, Velocities)");
    }
  }
  if (!have_atoms) throw InputError(path + ": no 'Atoms' section found");
  for (const auto& [id, v] : velocities) {
    const auto it = index.find(id);
    if (it == index.end())
      fail(path, v.line, "Velocities line of atom id " + std::to_string(id) + ", which is not in Atoms");
    frame.particles[it->second].particle.velocity = v.v;
    frame.particles[it->second].particle.angular_velocity = v.w;
  }
  return frame;
}

}  // namespace dilatant

namespace dilatant {

namespace {
double lammps_mass(double radius, double density) {
  return 4.0 * pi / 3.0 * radius * radius * radius * density;  // as atom_vec_sphere's data_atom
}
}  // namespace

double density_for_mass(double radius, double mass) {
  const double quotient = mass / (4.0 * pi / 3.0 * radius * radius * radius);
  // The quotient's rounding and the product's can differ by an ulp or two either way.
  double candidate = quotient;
  for (int k = 0; k < 4; ++k) candidate = std::nextafter(candidate, -INFINITY);
  for (int k = 0; k < 9; ++k, candidate = std::nextafter(candidate, INFINITY))
    if (lammps_mass(radius, candidate) == mass) return candidate;
  return quotient;  // no double reproduces it exactly: the nearest is within an ulp
}

void write_data_file(const std::string& path, const DumpFrame& frame, const std::string& title) {
  int types = 1;
  for (const DumpParticle& d : frame.particles) {
    if (d.particle.id < 1)
      throw InputError(path + ": atom id " + std::to_string(d.particle.id) +
                            " must be >= 1 for LIGGGHTS (number the ids from one first)");
    if (d.type < 1) throw InputError(path + ": atom type " + std::to_string(d.type) + " must be >= 1");
    if (!(d.particle.radius > 0) || !(d.mass > 0))
      throw InputError(path + ": atom id " + std::to_string(d.particle.id) + " needs a positive radius and mass");
    types = std::max(types, d.type);
  }
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw IoError(path + ": cannot write data file");
  std::vector<const DumpParticle*> order;
  for (const DumpParticle& p : frame.particles) order.push_back(&p);
  std::sort(order.begin(), order.end(), [](auto a, auto b) { return a->particle.id < b->particle.id; });
  const Domain& d = frame.domain;
  std::string line = title;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::fprintf(f, "%s\n\n%zu atoms\n%d atom types\n\n", line.c_str(), order.size(), types);
  std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\n", d.lo.x, d.hi.x, d.lo.y, d.hi.y,
               d.lo.z, d.hi.z);
  std::fprintf(f, "Atoms # granular\n\n");
  for (const DumpParticle* dp : order) {
    const ParticleInit& p = dp->particle;
    std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id), dp->type,
                 2.0 * p.radius, density_for_mass(p.radius, dp->mass), p.position.x, p.position.y, p.position.z);
  }
  std::fprintf(f, "\nVelocities\n\n");  // LIGGGHTS 3.8 refuses a comment after this one
  for (const DumpParticle* dp : order) {
    const ParticleInit& p = dp->particle;
    std::fprintf(f, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id), p.velocity.x,
                 p.velocity.y, p.velocity.z, p.angular_velocity.x, p.angular_velocity.y, p.angular_velocity.z);
  }
  // A temporary name and a rename, so a failed write never leaves half a file.
  if (std::fclose(f) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw IoError(path + ": writing the data file failed");
}

}  // namespace dilatant
