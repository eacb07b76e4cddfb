#include "dilatant/scenarios/hopper.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/error.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/id_index.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/scenarios/lammps_data.hpp"
#include "dilatant/scenarios/lammps_dump.hpp"
#include "dilatant/scenarios/packing.hpp"
#include "dilatant/scenarios/run_parameters.hpp"
#include "dilatant/scenarios/scenario.hpp"
#include "dilatant/scenarios/slab_profiles.hpp"

namespace dilatant {

namespace {

struct HopperShape {
  double outlet = 0, tan_angle = 0, wall_height = 0, depth = 0;
  double half_width(double z) const { return 0.5 * outlet + z * tan_angle; }
  // Height a bed of volume `bulk` fills: outlet*h + tan*h^2 = bulk / depth.
  double fill_height(double bulk) const {
    const double a = tan_angle, b = outlet, c = -bulk / depth;
    return a > 0 ? (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a) : -c / b;
  }
  std::vector<Wall> walls(double height) const {
    const double top = half_width(height) - half_width(0);
    return {Wall::rectangle({0.5 * outlet, 0, 0}, {top, 0, height}, {0, depth, 0}),
            Wall::rectangle({-0.5 * outlet, 0, 0}, {-top, 0, height}, {0, depth, 0})};
  }
};

class Hopper : public Scenario {
 public:
  std::string name() const override { return "hopper"; }

  void add_keys(Config& c) const override {
    c.set_default("particles.count", int64_t{53125});
    c.add_real("hopper.outlet_width", 6.4e-3, "m", "outlet width W along x at z = 0", Range::positive());
    c.add_real("hopper.half_angle_deg", 5.0, "degrees", "angle of each wall from the vertical",
               Range{0, 80, false, false});
    c.add_real("hopper.wall_height", 0.2, "m", "height of the walls above the outlet", Range::positive());
    c.add_real("hopper.depth", 8e-3, "m", "periodic width along y", Range::positive());
    c.add_real("hopper.fall_below", 0.02, "m", "free-fall space below the outlet (periodic z wraps it to the top)",
               Range::positive());
    c.add_real("hopper.fall_above", 0.02, "m", "free-fall space above the walls", Range::non_negative());
    c.add_real("hopper.settle_gravity", 50.0, "m/s^2", "gravity that settles the fill with the outlet closed",
               Range::positive());
    c.add_real("hopper.settle_max_time", 0.5, "s",
               "limit on the simulated time of the filling (a longer one is an error: the fill is not at rest)",
               Range::positive());
    c.add_real3("hopper.gravity", {0, 0, -9.81}, "m/s^2", "gravity during the discharge");
    c.add_integer("hopper.series_slabs", 8,
                  "slabs along z in the column above the outlet (|x| < W/2) whose phi and mean vz each series row "
                  "records (phi_slab_k, vz_slab_k; 0: none)",
                  Range::closed(0, 64));
    c.add_real("hopper.series_slab_height", 0.04, "m",
               "height of that column above the outlet (at most half of hopper.wall_height is used)",
               Range::positive());
    c.add_text("hopper.import", "",
               "LIGGGHTS/LAMMPS dump to start from instead of filling (every particle free; the box and walls "
               "come from the hopper.* keys; particles.count is ignored)");
    c.add_text("hopper.import_data", "", "LIGGGHTS data file (atom_style granular) to start from instead of filling");
  }

  static HopperShape shape(const Config& c) {
    return {c.real("hopper.outlet_width"), std::tan(c.real("hopper.half_angle_deg") * pi / 180),
            c.real("hopper.wall_height"), c.real("hopper.depth")};
  }

  static double solid_volume(const RunParameters& run) {
    return static_cast<double>(run.count) * pi / 6 * mean_diameter_cubed(run);
  }

  void check(const Config& c, const RunParameters& run) const override {
    if (!c.text("hopper.import").empty() && !c.text("hopper.import_data").empty())
      throw ConfigError(c.describe("hopper.import_data") + "hopper.import = '" + c.text("hopper.import") +
                        "' is set too: start from a dump or from a data file, not both");
    for (const char* key : {"hopper.import", "hopper.import_data"})
      if (!c.text(key).empty() && !std::filesystem::exists(c.text(key)))
        throw ConfigError(c.describe(key) + "no such file");
    if (c.real("hopper.outlet_width") < 5 * run.mean_diameter)
      throw ConfigError(c.describe("hopper.outlet_width") + "must be at least 5 mean diameters (" +
                        millimetres(5 * run.mean_diameter) + "), narrower outlets clog");
    if (c.real("hopper.depth") < 4 * run.diameter_max)
      throw ConfigError(c.describe("hopper.depth") + "the periodic depth must be at least 4 largest diameters (" +
                        millimetres(4 * run.diameter_max) + ")");
    const HopperShape h = shape(c);
    const double fill = h.fill_height(solid_volume(run) / 0.6);
    if (fill > h.wall_height - 5 * run.mean_diameter)
      throw ConfigError(c.describe("particles.count") + "fills the hopper to about " + millimetres(fill) +
                        ", above its walls less 5 diameters (hopper.wall_height = " + millimetres(h.wall_height) +
                        "): use fewer particles or taller walls");
  }

  // The run's box: periodic in y and z (the recycling), walls from the outlet up.
  static void run_box(const Config& c, const RunParameters& run, ScenarioSetup& out) {
    const HopperShape h = shape(c);
    const double x_run = h.half_width(h.wall_height) + 2 * run.diameter_max;
    out.domain.lo = {-x_run, 0, -c.real("hopper.fall_below")};
    out.domain.hi = {x_run, h.depth, h.wall_height + c.real("hopper.fall_above")};
    out.domain.periodic = {false, true, true};
    const Real3 gr = c.real3("hopper.gravity");
    out.gravity = {gr[0], gr[1], gr[2]};
    out.walls = h.walls(h.wall_height);
  }

  // A state from a file (e.g. the benchmarks' cached discharge): every particle free.
  static ScenarioSetup imported(const Config& c, const RunParameters& run) {
    const bool data = !c.text("hopper.import_data").empty();
    const std::string path = data ? c.text("hopper.import_data") : c.text("hopper.import");
    const DumpFrame f = data ? read_data_file(path) : read_dump(path);
    ScenarioSetup out;
    run_box(c, run, out);
    for (const DumpParticle& d : f.particles) {
      ParticleInit p = d.particle;
      p.mass = d.mass;
      p.material = 0;
      p.group = Group::free;
      for (int a = 0; a < 3; ++a) {
        const double x = a == 0 ? p.position.x : a == 1 ? p.position.y : p.position.z;
        if (x < out.domain.lo_of(a) || x > out.domain.hi_of(a))
          throw SimulationError(path + ": particle " + std::to_string(p.id) + " lies outside the hopper's box");
      }
      out.particles.push_back(p);
    }
    return out;
  }

  // The bed is the settled fill with the outlet closed; an imported state has none.
  std::vector<std::string> bed_keys(const Config& c) const override {
    if (!c.text("hopper.import").empty() || !c.text("hopper.import_data").empty()) return {};
    return common_bed_keys(c, "hopper",
                           {"hopper.settle_max_time", "hopper.gravity", "hopper.import", "hopper.import_data",
                            "hopper.fall_below", "hopper.fall_above"});
  }

  ScenarioSetup build(const Config& c, const RunParameters& run) override {
    if (!c.text("hopper.import").empty() || !c.text("hopper.import_data").empty()) return imported(c, run);
    return from_bed(prepare(c, run), c, run);
  }

  Bed prepare(const Config& c, const RunParameters& run) override {
    const HopperShape h = shape(c);
    const double dmax = run.diameter_max;
    // Random insertion into a wedge jams near a volume fraction of 0.25: insert into
    // a taller wedge at 0.18, carry it down to 0.5 (compaction velocities, below jamming),
    // settle with the outlet closed, then open it.
    const double insert_fraction = 0.18, compact_fraction = 0.5, compaction_time = 0.02;
    const double insert_height = h.fill_height(solid_volume(run) / insert_fraction);
    const double settle_height = std::max(insert_height, h.wall_height) + 2 * dmax;
    const double x_half = h.half_width(settle_height) + 2 * dmax;

    Domain settle_box;
    settle_box.lo = {-x_half, 0, -dmax};
    settle_box.hi = {x_half, h.depth, settle_height + 2 * dmax};
    settle_box.periodic = {false, true, false};
    InsertionSpec ins;
    ins.count = run.count;
    ins.diameter_min = run.diameter_min;
    ins.diameter_max = run.diameter_max;
    ins.distribution = run.size_distribution;
    ins.seed = run.seed;
    const double cos_angle = 1 / std::sqrt(1 + h.tan_angle * h.tan_angle);
    ins.accept = [&](const Vec3d& x, double r) { return std::abs(x.x) <= h.half_width(x.z) - r / cos_angle; };
    auto inserted = insert_random({{-x_half, 0, 0}, {x_half, h.depth, insert_height}}, settle_box, ins);
    // Each height z maps to the height z' below which the wedge holds the same solid
    // at compact_fraction (a uniform compaction), and x scales with the wedge's width.
    const double ratio = insert_fraction / compact_fraction;
    set_compaction_velocities(inserted, compaction_time, [&](const Vec3d& x) {
      const double z = std::max(0.0, x.z);
      const double z_to = h.fill_height(ratio * (h.outlet * z + h.tan_angle * z * z) * h.depth);
      return Vec3d{x.x * h.half_width(z_to) / h.half_width(z), x.y, z_to};
    });

    SimulationSettings s = run.settings;
    const double g = c.real("hopper.settle_gravity");
    s.gravity = {0, 0, -g};
    Simulation sim(settle_box, {run.material}, s);
    for (const ParticleInit& p : inserted) sim.add_particle(p);
    for (const Wall& w : h.walls(settle_height)) sim.add_wall(w);
    sim.add_wall(Wall::plane({0, 0, 0}, {0, 0, 1}));  // closes the outlet while settling
    const double mean_mass = run.material.density * solid_volume(run) / static_cast<double>(run.count);
    run_compaction(sim, compaction_time, mean_mass, report_);
    SettleSpec settle_spec;
    settle_spec.phase = "filling";
    settle_spec.gravity = g;
    settle_spec.mean_diameter = run.mean_diameter;
    settle_spec.mean_mass = mean_mass;
    settle_spec.max_time = c.real("hopper.settle_max_time");
    settle_spec.limit_key = "hopper.settle_max_time";
    settle_spec.report = report_;
    settle(sim, settle_spec);

    Bed bed;
    bed.domain = settle_box;
    bed.particles = snapshot(sim);
    double top = 0;
    for (ParticleInit& p : bed.particles) {
      p.velocity = p.angular_velocity = {0, 0, 0};
      top = std::max(top, p.position.z + p.radius);
    }
    if (top > h.wall_height)
      throw SimulationError("hopper: the settled fill reaches " + millimetres(top) + ", above hopper.wall_height = " +
                            millimetres(h.wall_height));
    return bed;
  }

  ScenarioSetup from_bed(const Bed& bed, const Config& c, const RunParameters& run) override {
    ScenarioSetup out;
    out.particles = bed.particles;
    run_box(c, run, out);
    return out;
  }

  void start(Simulation& sim, const Config& c) override {
    wall_height_ = c.real("hopper.wall_height");
    // A fixed column (from the keys, not from the state: a resumed run writes the same
    // columns); its x edges cut spheres by their centres, a small bias for a steadiness test.
    slabs_.slabs = static_cast<std::size_t>(c.integer("hopper.series_slabs"));
    slabs_.z_lo = 0;
    slabs_.z_hi = std::min(c.real("hopper.series_slab_height"), 0.5 * wall_height_);
    slabs_.x_lo = -0.5 * c.real("hopper.outlet_width");
    slabs_.x_hi = 0.5 * c.real("hopper.outlet_width");
    slabs_.area = c.real("hopper.outlet_width") * sim.domain().length(1);
    slabs_.velocity_axis = 2;
    remember_heights(sim);
  }

  std::vector<std::string> series_columns() const override {
    std::vector<std::string> out{"particles",       "below_outlet",  "discharge_rate", "fill_height",
                                 "mean_velocity_z", "kinetic_energy"};
    for (std::string& column : slab_columns(slabs_.slabs, 2)) out.push_back(std::move(column));
    return out;
  }

  std::vector<double> series_row(const Simulation& sim) override {
    // Mass that crossed z = 0 downwards since the last row, per second.
    const ParticleStore& s = sim.particles();
    double crossed = 0, below = 0, vz = 0, free = 0;
    std::vector<double> heights;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.is_free(i)) continue;
      const double z = sim.domain().wrap(2, s.z[i]);
      if (z < 0) below += 1;
      if (z < 0) {
        const int64_t then = ids_then_.find(s.id[i]);
        if (then >= 0 && above_[static_cast<std::size_t>(then)]) crossed += s.mass[i];
      }
      vz += s.vz[i], free += 1;
      if (z >= 0 && z <= wall_height_) heights.push_back(z);
    }
    const double interval = sim.time() - last_time_;
    remember_heights(sim);
    double fill = 0;
    if (!heights.empty()) {  // the bed's top, past the few recycled particles falling in
      const std::size_t k = heights.size() * 98 / 100;
      std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(k), heights.end());
      fill = heights[k];
    }
    std::vector<double> row{static_cast<double>(s.size()), below, interval > 0 ? crossed / interval : 0, fill,
                            free > 0 ? vz / free : 0, sim.kinetic_energy()};
    append_slab_profiles(s, slabs_, row);
    return row;
  }

 private:
  // Whether each particle was above the outlet at the last row, in that row's store
  // order (ids_then_ finds a particle there by id: the store may reorder between
  // rows). A restart recomputes this from the checkpoint, which falls on a row.
  void remember_heights(const Simulation& sim) {
    const ParticleStore& s = sim.particles();
    ids_then_.build(s.id.data(), s.size());
    above_.assign(s.size(), 0);
    for (std::size_t i = 0; i < s.size(); ++i) above_[i] = sim.domain().wrap(2, s.z[i]) >= 0;
    last_time_ = sim.time();
  }

  IdIndex ids_then_;
  std::vector<char> above_;
  SlabLayout slabs_;
  double last_time_ = 0, wall_height_ = 0;
};

}  // namespace

std::unique_ptr<Scenario> make_hopper() { return std::make_unique<Hopper>(); }

}  // namespace dilatant
