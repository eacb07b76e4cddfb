#include "dilatant/scenarios/particle_wall_cell.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/scenarios/cell_parameters.hpp"
#include "dilatant/scenarios/floating_wall.hpp"
#include "dilatant/scenarios/packing.hpp"
#include "dilatant/scenarios/run_parameters.hpp"
#include "dilatant/scenarios/run_state.hpp"
#include "dilatant/scenarios/sheared_bed.hpp"
#include "dilatant/scenarios/slab_profiles.hpp"

namespace dilatant {

namespace {

class ParticleWallCell : public Scenario {
 public:
  explicit ParticleWallCell(CellKind kind) : traits_(traits_of(kind)) {}

  std::string name() const override { return traits_.name; }

  void add_keys(Config& c) const override { add_cell_keys(c, traits_); }

  void check(const Config& c, const RunParameters& run) const override {
    const std::string p = name() + ".";
    const CellParameters q = CellParameters::read(c, traits_);
    for (const char* axis : {"length_x", "length_y"})
      if (c.real(p + axis) < 4 * run.diameter_max)
        throw ConfigError(c.describe(p + axis) + "the periodic cell must be at least 4 largest diameters (" +
                          millimetres(4 * run.diameter_max) + ") long");
    // Height of the packed bed (volume fraction ~0.6) against the two wall layers.
    const double v_mean = pi / 6 * mean_diameter_cubed(run);
    const double area = q.length_x * q.length_y;
    const double height = static_cast<double>(run.count) * v_mean / (0.6 * area);
    const double walls = 2 * q.wall_thickness * run.mean_diameter;
    const double need = walls + 4 * run.mean_diameter;
    if (height < need) {
      const auto min_count = static_cast<long long>(std::ceil(need * 0.6 * area / v_mean));
      throw ConfigError(c.describe("particles.count") + "a " + millimetres(q.length_x) + " x " +
                        millimetres(q.length_y) + " cell holds a bed only " + millimetres(height) +
                        " tall, too thin for two wall layers of " + millimetres(walls / 2) +
                        " and four free layers: need at least " + std::to_string(min_count) + " particles");
    }
  }

  // The bed: the settled packing (and, for the chute, its prepared flow). The cells'
  // bed does not depend on the wall speed, pressure or start profile, so runs that
  // differ only in those share it.
  std::vector<std::string> bed_keys(const Config& c) const override {
    const std::string p = name() + ".";
    if (traits_.prepared_flow) return common_bed_keys(c, name(), {p + "settle_max_time"});
    return common_bed_keys(c, name(),
                           {p + "settle_max_time", p + "gravity", p + "wall_pressure", p + "wall_velocity",
                            p + "initial_velocity", p + "wall_mass", p + "wall_damping_time", p + "wall_thickness"});
  }

  ShearedBedSpec bed_spec(const CellParameters& q, const RunParameters& run) const {
    ShearedBedSpec spec;
    spec.count = run.count;
    spec.length_x = q.length_x;
    spec.length_y = q.length_y;
    spec.mean_diameter = run.mean_diameter;
    spec.diameter_min = run.diameter_min;
    spec.diameter_max = run.diameter_max;
    spec.distribution = run.size_distribution;
    spec.settle_gravity = q.settle_gravity;
    spec.settle_max_time = q.settle_max_time;
    spec.settle_limit_key = name() + ".settle_max_time";
    spec.wall_velocity = q.wall_velocity;
    spec.wall_thickness = q.wall_thickness;
    spec.linear_profile = q.linear_start;
    spec.seed = run.seed;
    spec.threads = run.settings.threads;
    spec.timestep = run.settings.timestep;
    spec.material = run.material;
    spec.report = report_;
    return spec;
  }

  Bed prepare(const Config& c, const RunParameters& run) override {
    const CellParameters q = CellParameters::read(c, traits_);
    const ShearedBedSpec spec = bed_spec(q, run);
    ShearedBed settled = settle_sheared_bed(spec);
    if (!traits_.prepared_flow) return {settled.domain, settled.particles};
    // The chute's walls are frozen before its preparation, which is part of the bed.
    ShearedBed bed = freeze_sheared_bed(settled, spec);
    ScenarioSetup s;
    s.domain = bed.domain;
    s.gravity = {q.gravity[0], q.gravity[1], q.gravity[2]};
    s.particles = bed.particles;
    for (ParticleInit& p : s.particles) p.velocity = {0, 0, 0};
    if (q.prepare_pressure_ratio > 0 && q.prepare_time > 0)
      prepare_flow(s, q.prepare_pressure_ratio, q.prepare_time, run, report_);
    return {s.domain, s.particles};
  }

  ScenarioSetup from_bed(const Bed& prepared, const Config& c, const RunParameters& run) override {
    const CellParameters q = CellParameters::read(c, traits_);
    ScenarioSetup s;
    s.gravity = {q.gravity[0], q.gravity[1], q.gravity[2]};
    if (traits_.prepared_flow) {
      s.domain = prepared.domain;
      s.particles = prepared.particles;
      return s;
    }
    ShearedBed settled;
    settled.domain = prepared.domain;
    settled.particles = prepared.particles;
    const ShearedBed bed = freeze_sheared_bed(settled, bed_spec(q, run));
    s.domain = bed.domain;
    // Head room for the floating top wall: the bed may dilate when sheared.
    s.domain.hi.z += std::max(0.5 * bed.top_z, 10 * run.diameter_max);
    s.particles = bed.particles;
    return s;
  }

  void start(Simulation& sim, const Config& c) override {
    const CellParameters q = CellParameters::read(c, traits_);
    walls_ = split_at_mid_plane(sim.particles());
    area_ = sim.domain().length(0) * sim.domain().length(1);
    slabs_ = q.series_slabs;
    if (!traits_.floating_top_wall) return;
    FloatingWallLaw law{q.wall_pressure, area_, q.wall_mass, q.wall_damping_time, q.wall_velocity};
    if (law.mass == 0)
      for (int64_t id : walls_.top) law.mass += sim.particles().mass[sim.index_of(id)];
    top_wall_ = FloatingWall(walls_.top, law);
  }

  bool controls_each_step() const override { return traits_.floating_top_wall; }

  void after_step(Simulation& sim) override {
    const WallSums top = sum_over(sim, walls_.top), bottom = sum_over(sim, walls_.bottom);
    stresses_.add(top, bottom, area_);
    top_wall_.control(sim, top.fz);
  }

  std::vector<std::string> series_columns() const override {
    std::vector<std::string> out{"top_pressure", "top_shear_stress", "bottom_pressure", "bottom_shear_stress",
                                 "height",       "top_velocity_z",   "mean_velocity_x", "kinetic_energy"};
    for (std::string& column : slab_columns(slabs_, 0)) out.push_back(std::move(column));
    return out;
  }

  std::vector<double> series_row(const Simulation& sim) override {
    // Wall stresses: averages over the steps since the last row (instantaneous without control).
    if (stresses_.empty()) stresses_.add(sum_over(sim, walls_.top), sum_over(sim, walls_.bottom), area_);
    const WallStressSeries::Means wall = stresses_.take();
    const double height =
        sum_over(sim, walls_.top).z / static_cast<double>(std::max<std::size_t>(1, walls_.top.size())) -
        sum_over(sim, walls_.bottom).z / static_cast<double>(std::max<std::size_t>(1, walls_.bottom.size()));
    const ParticleStore& s = sim.particles();
    double vx = 0, free = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.is_free(i)) vx += s.vx[i], free += 1;
    std::vector<double> row{wall.top_pressure, wall.top_shear_stress, wall.bottom_pressure, wall.bottom_shear_stress,
                            height, top_wall_.velocity_z(), free > 0 ? vx / free : 0, sim.kinetic_energy()};
    append_slab_profiles(s, slab_layout(sim), row);
    return row;
  }

  void save_state(RunState& st) const override {
    st.set("cell.top_velocity_z", top_wall_.velocity_z());
    stresses_.save(st);
  }

  void load_state(const RunState& st) override {
    top_wall_.set_velocity_z(st.get("cell.top_velocity_z"));
    stresses_.load(st);
  }

 private:
  // The chute's preparation: with the run's gravity along x the bed flows while the top
  // layer floats in z under P0 = ratio * (the shear stress each wall must carry, free
  // mass |G| / 2A) by the shear cell's control law (Vw = 0, M its particles' mass,
  // tau 1 ms), so the bed dilates to a flowing packing fraction.
  // The top layer is then frozen where it is (moving it to its mean height would
  // change contact overlaps of nanometres by its fluctuations of micrometres: a kick
  // that stops and reverses the flow); the free particles keep their velocities.
  static void prepare_flow(ScenarioSetup& s, double ratio, double duration, const RunParameters& run,
                           const std::function<void(const SettleStatus&)>& report) {
    double zmin = 1e308, zmax = -1e308;
    for (const ParticleInit& p : s.particles) zmin = std::min(zmin, p.position.z), zmax = std::max(zmax, p.position.z);
    Domain d = s.domain;
    d.hi.z += std::max(0.5 * (zmax - zmin), 10 * run.diameter_max);  // head room for the dilating bed
    SimulationSettings settings = run.settings;
    settings.gravity = s.gravity;
    Simulation sim(d, {run.material}, settings);
    for (const ParticleInit& p : s.particles) sim.add_particle(p);
    const std::vector<int64_t> top = split_at_mid_plane(s.particles).top;
    sim.setup();
    FloatingWallLaw law;
    law.damping_time = 1e-3;
    for (int64_t id : top) law.mass += sim.particles().mass[sim.index_of(id)];
    law.area = d.length(0) * d.length(1);
    const double dt = settings.timestep;
    double free_mass = 0, free_count = 0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
      if (sim.particles().is_free(i)) free_mass += sim.particles().mass[i], free_count += 1;
    const double g_parallel = std::sqrt(s.gravity.x * s.gravity.x + s.gravity.y * s.gravity.y);
    law.pressure = ratio * free_mass * g_parallel / (2 * law.area);
    if (!(law.pressure > 0)) return;  // no gravity along the walls: nothing to flow, nothing to prepare
    FloatingWall wall(top, law);
    const auto steps = static_cast<int64_t>(std::llround(duration / dt));
    SettleStatus st;
    st.phase = "flowing under the floating top wall";
    st.max_time = duration;
    const double mean_mass = free_mass / std::max(1.0, free_count);
    for (int64_t k = 0; k < steps; ++k) {
      if (report && k % 250 == 0) {
        st.time = static_cast<double>(k) * dt;
        st.rms_speed = rms_speed(sim, mean_mass);
        report(st);
      }
      sim.run(1);
      wall.control(sim, sum_over(sim, top).fz);
    }
    s.particles = snapshot(sim);
    double z_top = -1e308;
    for (ParticleInit& p : s.particles) {
      p.position = {sim.domain().wrap(0, p.position.x), sim.domain().wrap(1, p.position.y), p.position.z};
      if (p.group != Group::free) p.velocity = p.angular_velocity = {0, 0, 0};
      z_top = std::max(z_top, p.position.z);
    }
    s.domain.hi.z = std::max(s.domain.hi.z, z_top + 2 * run.diameter_max);
  }

  // The slabs span the free bed: from the highest centre of the bottom wall to the
  // lowest of the top wall (which floats), so each slab keeps its place in the bed.
  SlabLayout slab_layout(const Simulation& sim) const {
    SlabLayout l;
    l.slabs = slabs_;
    l.area = area_;
    const ParticleStore& s = sim.particles();
    double lo = -1e308, hi = 1e308;
    for (int64_t id : walls_.bottom) lo = std::max(lo, s.z[sim.index_of(id)]);
    for (int64_t id : walls_.top) hi = std::min(hi, s.z[sim.index_of(id)]);
    l.z_lo = lo, l.z_hi = hi;
    if (walls_.bottom.empty() || walls_.top.empty() || !(hi > lo)) l.z_lo = l.z_hi = 0;
    return l;
  }

  const CellTraits& traits_;
  WallLayers walls_;
  double area_ = 0;
  std::size_t slabs_ = 0;
  FloatingWall top_wall_;
  WallStressSeries stresses_;
};

}  // namespace

std::unique_ptr<Scenario> make_particle_wall_cell(CellKind kind) { return std::make_unique<ParticleWallCell>(kind); }

}  // namespace dilatant
