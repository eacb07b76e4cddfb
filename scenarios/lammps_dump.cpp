#include "dilatant/scenarios/lammps_dump.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

#include "dilatant/common/error.hpp"
#include "dilatant/common/text_number.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"

namespace dilatant {

namespace {

using text::fail;
using text::number;

// A whole number in [lo, hi], written as an integer or as a float with no fraction
// (LAMMPS writes ids and types as integers; a converted file may say 1.0).
int64_t whole(const std::string& path, std::size_t line, const std::string& text, const char* what, double lo,
              double hi) {
  const double v = number(path, line, text);
  if (v != std::floor(v) || v < lo || v > hi) {
    char range[96];
    std::snprintf(range, sizeof range, "a whole number from %.17g to %.17g", lo, hi);
    fail(path, line, std::string(what) + " '" + text + "' must be " + range);
  }
  return static_cast<int64_t>(v);
}

// An atom id: written in digits it is read exactly, any id up to 2^63 - 1 (LAMMPS's
// 64-bit tagint); as a float with no fraction (a converted file's 1.0) up to 2^53,
// where doubles are still exact.
int64_t atom_id(const std::string& path, std::size_t line, const std::string& text) {
  if (!text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    int64_t v = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (error == std::errc() && end == text.data() + text.size()) return v;
    fail(path, line, "atom id '" + text + "' must be a whole number from 0 to 9223372036854775807");
  }
  return whole(path, line, text, "atom id", 0, 9007199254740992.0);
}

}  // namespace

DumpFrame read_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open dump file");
  return read_dump(in, path);
}

DumpFrame read_dump(std::istream& in, const std::string& path) {
  DumpFrame frame;
  std::string text;
  std::size_t line = 0, natoms = 0;
  bool have_atoms = false;
  auto next = [&](const char* what) {
    if (!std::getline(in, text)) fail(path, line, std::string("file ends before ") + what);
    ++line;
  };
  std::map<int64_t, std::size_t> first_line;  // id -> line
  while (std::getline(in, text)) {
    ++line;
    if (text.rfind("ITEM: TIMESTEP", 0) == 0) {
      next("the timestep");
      frame.step = whole(path, line, text, "the timestep", 0, 9007199254740992.0);
    } else if (text.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      next("the atom count");
      natoms = static_cast<std::size_t>(whole(path, line, text, "the atom count", 1, max_dump_atoms));
    } else if (text.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      std::istringstream flags(text.substr(16));
      std::string f;
      for (int a = 0; a < 3; ++a) {
        if (!(flags >> f)) f = "pp";
        frame.domain.periodic[static_cast<std::size_t>(a)] = f == "pp";
        next("the box bounds");
        std::istringstream b(text);
        std::string lo, hi;
        if (!(b >> lo >> hi)) fail(path, line, "expected two box bounds");
        const double l = number(path, line, lo), h = number(path, line, hi);
        if (!(h > l)) fail(path, line, "box bounds " + lo + " " + hi + ": hi must exceed lo");
        (a == 0 ? frame.domain.lo.x : a == 1 ? frame.domain.lo.y : frame.domain.lo.z) = l;
        (a == 0 ? frame.domain.hi.x : a == 1 ? frame.domain.hi.y : frame.domain.hi.z) = h;
      }
    } else if (text.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream h(text.substr(11));
      std::map<std::string, std::size_t> col;
      std::string name;
      for (std::size_t c = 0; h >> name; ++c)
        if (!col.emplace(name, c).second) fail(path, line, "ITEM: ATOMS names the column '" + name + "' twice");
      for (const char* need : {"id", "x", "y", "z"})
        if (!col.count(need)) fail(path, line, std::string("ITEM: ATOMS has no '") + need + "' column");
      if (!col.count("radius") && !col.count("diameter"))
        fail(path, line, "ITEM: ATOMS has neither a 'radius' nor a 'diameter' column");
      auto get = [&](const std::vector<std::string>& v, const char* key, double fallback) {
        const auto it = col.find(key);
        return it == col.end() ? fallback : number(path, line, v[it->second]);
      };
      for (std::size_t n = 0; n < natoms; ++n) {
        next("all atoms are listed");
        std::istringstream row(text);
        std::vector<std::string> v;
        for (std::string t; row >> t;) v.push_back(t);
        if (v.size() < col.size()) fail(path, line, "row has " + std::to_string(v.size()) + " of " +
                                                        std::to_string(col.size()) + " columns");
        DumpParticle d;
        // From 0: LAMMPS numbers from 1, dilatant's own exports from 0.
        d.particle.id = atom_id(path, line, v[col["id"]]);
        if (!first_line.emplace(d.particle.id, line).second)
          fail(path, line, "atom id " + v[col["id"]] + " appears twice (first on line " +
                               std::to_string(first_line[d.particle.id]) + ")");
        d.type = col.count("type") ? static_cast<int>(whole(path, line, v[col["type"]], "atom type", 1, max_dump_types))
                                   : 1;
        d.particle.radius = col.count("radius") ? get(v, "radius", 0) : 0.5 * get(v, "diameter", 0);
        if (!(d.particle.radius > 0)) fail(path, line, "radius/diameter must be positive");
        d.mass = get(v, "mass", 0);
        if (col.count("mass") && !(d.mass > 0)) fail(path, line, "mass must be positive");
        d.particle.position = {get(v, "x", 0), get(v, "y", 0), get(v, "z", 0)};
        d.particle.velocity = {get(v, "vx", 0), get(v, "vy", 0), get(v, "vz", 0)};
        d.particle.angular_velocity = {get(v, "omegax", 0), get(v, "omegay", 0), get(v, "omegaz", 0)};
        frame.particles.push_back(d);
      }
      have_atoms = true;
      break;
    }
  }
  if (!have_atoms) throw InputError(path + ": no 'ITEM: ATOMS' section found");
  if (frame.particles.empty()) throw InputError(path + ": no atoms (ITEM: NUMBER OF ATOMS missing before ITEM: ATOMS)");
  return frame;
}

void write_dump(const std::string& path, const DumpFrame& frame) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw IoError(path + ": cannot write dump file");
  std::vector<const DumpParticle*> order;
  for (const DumpParticle& p : frame.particles) order.push_back(&p);
  std::sort(order.begin(), order.end(), [](auto a, auto b) { return a->particle.id < b->particle.id; });
  const Domain& d = frame.domain;
  std::fprintf(f, "ITEM: TIMESTEP\n%lld\nITEM: NUMBER OF ATOMS\n%zu\nITEM: BOX BOUNDS %s %s %s\n",
               static_cast<long long>(frame.step), order.size(), d.periodic[0] ? "pp" : "ff",
               d.periodic[1] ? "pp" : "ff", d.periodic[2] ? "pp" : "ff");
  std::fprintf(f, "%.17g %.17g\n%.17g %.17g\n%.17g %.17g\n", d.lo.x, d.hi.x, d.lo.y, d.hi.y, d.lo.z, d.hi.z);
  std::fprintf(f, "ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz\n");
  for (const DumpParticle* dp : order) {
    const ParticleInit& p = dp->particle;
    std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                 static_cast<long long>(p.id), dp->type, p.radius, dp->mass, p.position.x, p.position.y,
                 p.position.z, p.velocity.x, p.velocity.y, p.velocity.z, p.angular_velocity.x,
                 p.angular_velocity.y, p.angular_velocity.z);
  }
  // Written to a temporary name and renamed, so a killed run never leaves half a file.
  if (std::fclose(f) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());  // no stray half file beside the target
    throw IoError(path + ": writing the dump file failed");
  }
}

DumpFrame dump_frame(const Simulation& sim, int64_t step, const std::function<int(const ParticleInit&)>& type_of) {
  DumpFrame f;
  f.step = step;
  f.domain = sim.domain();
  const ParticleStore& s = sim.particles();
  f.particles.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    DumpParticle d;
    d.particle.id = s.id[i];
    d.particle.radius = s.radius[i];
    d.particle.position = {f.domain.wrap(0, s.x[i]), f.domain.wrap(1, s.y[i]), f.domain.wrap(2, s.z[i])};
    d.particle.velocity = s.velocity(i);
    d.particle.angular_velocity = s.angular_velocity(i);
    d.particle.material = s.material[i];
    d.particle.group = s.group[i];
    d.mass = s.mass[i];
    d.type = type_of(d.particle);
    f.particles.push_back(d);
  }
  return f;
}

void number_ids_from_one(DumpFrame& frame) {
  if (frame.particles.empty()) return;
  int64_t lowest = frame.particles.front().particle.id;
  for (const DumpParticle& p : frame.particles) lowest = std::min(lowest, p.particle.id);
  if (lowest >= 1) return;
  for (DumpParticle& p : frame.particles) p.particle.id += 1 - lowest;
}

}  // namespace dilatant
