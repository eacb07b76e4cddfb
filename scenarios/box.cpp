#include "dilatant/scenarios/box.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/scenarios/lammps_data.hpp"
#include "dilatant/scenarios/lammps_dump.hpp"
#include "dilatant/scenarios/packing.hpp"
#include "dilatant/scenarios/run_parameters.hpp"
#include "dilatant/scenarios/run_state.hpp"
#include "dilatant/scenarios/scenario.hpp"

namespace dilatant {

namespace {

Vec3d vec(const Real3& a) { return {a[0], a[1], a[2]}; }

std::filesystem::path export_path(const std::string& name, const std::string& out_dir) {
  return std::filesystem::path(name).is_absolute() ? std::filesystem::path(name)
                                                   : std::filesystem::path(out_dir) / name;
}

class Box : public Scenario {
 public:
  std::string name() const override { return "box"; }

  void add_keys(Config& c) const override {
    c.set_default("particles.count", int64_t{1000});
    c.set_default("run.duration", 0.01);
    c.set_default("run.frame_every", 1e-3);
    c.add_real3("box.lo", {0, 0, 0}, "m", "lower corner (ignored when importing: the file's box is used)");
    c.add_real3("box.hi", {0.01, 0.01, 0.02}, "m", "upper corner (ignored when importing)");
    c.add_bool3("box.periodic", {true, true, false},
                "periodic per axis (ignored when importing a dump: its pp flags are used; used with a data file)");
    c.add_bool("box.bounded_axis_walls", true, "planar walls at lo and hi of every bounded axis");
    c.add_walls("box.walls", "extra planar walls");
    c.add_real3("box.gravity", {0, 0, -9.81}, "m/s^2", "gravity");
    c.add_text("box.import", "", "LIGGGHTS/LAMMPS dump custom file to start from (empty: random insertion)");
    c.add_text("box.import_data", "",
               "LIGGGHTS data file (atom_style granular) to start from; its box is used, periodic per box.periodic");
    c.add_integer("box.import_free_type", 1, "dump or data type of free particles (other types are kinematic)",
                  Range::closed(1, 1000));
    c.add_text("box.export", "final.dump", "dump written at the end (relative: inside --out; empty: none)");
  }

  void check(const Config& c, const RunParameters& run) const override {
    if (!c.text("box.import").empty() && !c.text("box.import_data").empty())
      throw ConfigError(c.describe("box.import_data") + "box.import = '" + c.text("box.import") +
                        "' is set too: start from a dump or from a data file, not both");
    for (const char* key : {"box.import", "box.import_data"})
      if (!c.text(key).empty()) {
        if (!std::filesystem::exists(c.text(key))) throw ConfigError(c.describe(key) + "no such file");
        return;
      }
    const Vec3d l = vec(c.real3("box.hi")) - vec(c.real3("box.lo"));
    if (!(l.x > 0 && l.y > 0 && l.z > 0))
      throw ConfigError(c.describe("box.hi") + "must exceed box.lo = " + to_toml_value(c.value("box.lo")) +
                        " on every axis");
    // As the engine's cell grid allows (Simulation::check_cell_count): a box far
    // larger than its particles need is refused before the insertion.
    const double width = run.diameter_max + run.settings.skin;
    const double cells = std::max(1.0, std::floor(l.x / width)) * std::max(1.0, std::floor(l.y / width)) *
                         std::max(1.0, std::floor(l.z / width));
    const double allowed = std::max(double{1 << 21}, 64.0 * static_cast<double>(run.count));
    if (cells > allowed)
      throw ConfigError(c.describe("box.hi") + "the box is " + std::to_string(cells) + " cells of " +
                        millimetres(width) + " (largest diameter + skin); at most " + std::to_string(allowed) +
                        " for " + std::to_string(run.count) + " particles: shrink the box");
    const double phi = static_cast<double>(run.count) * pi / 6 *
                       mean_diameter_cubed(run) / (l.x * l.y * l.z);
    if (phi > 0.25)
      throw ConfigError(c.describe("particles.count") + "would fill the box to a volume fraction of " +
                        std::to_string(phi) + "; random insertion needs <= 0.25: enlarge the box or import a packing");
  }

  ScenarioSetup build(const Config& c, const RunParameters& run) override {
    ScenarioSetup s;
    s.gravity = vec(c.real3("box.gravity"));
    if (c.text("box.import").empty() && c.text("box.import_data").empty()) {
      s.domain.lo = vec(c.real3("box.lo"));
      s.domain.hi = vec(c.real3("box.hi"));
      const Bool3 p = c.bool3("box.periodic");
      s.domain.periodic = {p[0], p[1], p[2]};
      InsertionSpec ins;
      ins.count = run.count;
      ins.diameter_min = run.diameter_min;
      ins.diameter_max = run.diameter_max;
      ins.distribution = run.size_distribution;
      ins.seed = run.seed;
      s.particles = insert_random({s.domain.lo, s.domain.hi}, s.domain, ins);
    } else {
      const bool data = !c.text("box.import_data").empty();
      const DumpFrame dump = data ? read_data_file(c.text("box.import_data")) : read_dump(c.text("box.import"));
      s.domain = dump.domain;
      if (data) {  // a data file does not say which axes are periodic
        const Bool3 p = c.bool3("box.periodic");
        s.domain.periodic = {p[0], p[1], p[2]};
      }
      first_step_ = dump.step;
      const int free_type = static_cast<int>(c.integer("box.import_free_type"));
      int max_type = 1;
      for (const DumpParticle& d : dump.particles) {
        ParticleInit p = d.particle;
        p.mass = d.mass;
        p.material = std::max(d.type, 1) - 1;
        p.group = d.type == free_type ? Group::free : Group::kinematic;
        max_type = std::max(max_type, d.type);
        s.particles.push_back(p);
      }
      s.material_count = static_cast<std::size_t>(max_type);
    }
    if (c.boolean("box.bounded_axis_walls")) {
      for (int a = 0; a < 3; ++a) {
        if (s.domain.periodic[static_cast<std::size_t>(a)]) continue;
        Vec3d n{a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0};
        s.walls.push_back(Wall::plane(s.domain.lo, n));
        s.walls.push_back(Wall::plane(s.domain.hi, n));
      }
    }
    for (const PlaneWallSpec& w : c.walls("box.walls")) {
      // Scaled by its largest component first, so that 1e200 or 1e-200 normalise.
      const double scale = std::max({std::abs(w.normal.x), std::abs(w.normal.y), std::abs(w.normal.z)});
      const Vec3d n = (1 / scale) * w.normal;
      Wall plane = Wall::plane(w.point, (1 / std::sqrt(dot(n, n))) * n);
      plane.velocity = w.velocity;
      plane.translates = w.translates;
      s.walls.push_back(plane);
    }
    return s;
  }

  std::vector<std::string> series_columns() const override {
    return {"kinetic_energy", "mean_velocity_x", "mean_velocity_y", "mean_velocity_z", "contacts"};
  }

  std::vector<double> series_row(const Simulation& sim) override {
    const ParticleStore& s = sim.particles();
    Vec3d v{0, 0, 0};
    double free = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.is_free(i)) v = v + s.velocity(i), free += 1;
    if (free > 0) v = (1 / free) * v;
    return {sim.kinetic_energy(), v.x, v.y, v.z, static_cast<double>(sim.pair_contact_count())};
  }

  std::string input_source(const Config& c) const override {
    return c.text("box.import").empty() ? c.text("box.import_data") : c.text("box.import");
  }

  void check_output(const Config& c, const std::string& out_dir) const override {
    const std::string name = c.text("box.export");
    if (name.empty()) return;
    const std::filesystem::path target = export_path(name, out_dir);
    // --out itself is created once the run is set up (nothing is left by a failed one).
    if (target.parent_path() == std::filesystem::path(out_dir)) return;
    std::error_code error;
    const std::filesystem::path parent = target.parent_path().empty() ? "." : target.parent_path();
    if (!std::filesystem::is_directory(parent, error))
      throw ConfigError(c.describe("box.export") + "no directory " + parent.string() +
                        " to write it in (relative names are inside --out)");
  }

  void save_state(RunState& st) const override { st.set_int("box.first_step", first_step_); }
  void load_state(const RunState& st) override { first_step_ = st.get_int("box.first_step"); }

  void finish(const Simulation& sim, const Config& c, const std::string& out_dir) override {
    const std::string name = c.text("box.export");
    if (name.empty()) return;
    const std::filesystem::path path = export_path(name, out_dir);
    DumpFrame f = dump_frame(sim, first_step_ + sim.step(), [](const ParticleInit& p) { return p.material + 1; });
    number_ids_from_one(f);  // inserted particles count from 0; LIGGGHTS's read_data needs ids >= 1
    write_dump(path.string(), f);
  }

 private:
  int64_t first_step_ = 0;
};

}  // namespace

std::unique_ptr<Scenario> make_box() { return std::make_unique<Box>(); }

}  // namespace dilatant
