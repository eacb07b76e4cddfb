#include "dilatant/common/constants.hpp"
#include "dilatant/scenarios/particle_wall_cell.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "dilatant/scenarios/packing.hpp"
#include "dilatant/scenarios/sheared_bed.hpp"
#include "dilatant/scenarios/slab_profiles.hpp"

namespace dilatant {

namespace {


// Sums over one wall's particles, in id order (independent of the engine's ordering).
struct WallSums {
  double fx = 0, fz = 0, z = 0;
};

class ParticleWallCell : public Scenario {
 public:
  explicit ParticleWallCell(CellKind kind) : kind_(kind) {}

  std::string name() const override {
    return kind_ == CellKind::shear_cell ? "shear_cell" : kind_ == CellKind::chute ? "chute" : "shear_cell_gravity";
  }

  void add_keys(Config& c) const override {
    const std::string p = name() + ".";
    c.add_real(p + "length_x", 9.6e-3, "m", "periodic length along x", Range::positive());
    c.add_real(p + "length_y", 9.6e-3, "m", "periodic length along y", Range::positive());
    c.add_real(p + "wall_thickness", 2.0, "1", "thickness of each frozen particle wall, in mean diameters",
               Range::positive());
    // The chute's walls stay where the packing put them, so its confining pressure is
    // the settling weight: settle under the chute's own 5 m/s^2, or the bed jams.
    c.add_real(p + "settle_gravity", kind_ == CellKind::chute ? 5.0 : 100.0, "m/s^2",
               "gravity along -z that settles the packing before the run", Range::positive());
    c.add_real(p + "settle_max_time", kind_ == CellKind::chute ? 1.0 : 0.3, "s",
               "limit on the simulated time of the settling (a longer one is an error: the bed is not at rest)",
               Range::positive());
    const Real3 g = kind_ == CellKind::shear_cell ? Real3{0, 0, 0}
                    : kind_ == CellKind::chute    ? Real3{5.0, 0, 0}
                                                  : Real3{0, 0, -9.81};
    c.add_real3(p + "gravity", g, "m/s^2", "gravity during the run");
    c.add_integer(p + "series_slabs", 8,
                  "slabs between the walls whose phi and mean vx each series row records (phi_slab_k, vx_slab_k; "
                  "0: none)",
                  Range::closed(0, 64));
    if (kind_ == CellKind::chute) {
      // Preparation (docs/scenarios.md): the settled bed flows under the run's gravity
      // with the top wall floating under this pressure, then the wall is frozen, so the
      // fixed walls hold a bed at its flowing packing fraction.
      c.add_real(p + "prepare_pressure_ratio", 0.8, "1",
                 "pressure on the floating top wall while preparing, as a fraction of the wall shear stress the "
                 "weight needs (free mass |G| / (2 Lx Ly)); 0: no preparation, walls frozen as settled",
                 Range::non_negative());
      c.add_real(p + "prepare_time", 0.05, "s",
                 "duration of the preparation, after which the top wall is frozen where it is", Range::non_negative());
      return;
    }
    c.add_real(p + "wall_pressure", kind_ == CellKind::shear_cell ? 300.0 : 200.0, "Pa",
               "pressure Pw applied on the top wall", Range::positive());
    c.add_real(p + "wall_velocity", kind_ == CellKind::shear_cell ? 1.5 : 4.0, "m/s",
               "top wall velocity Vw along x", Range::non_negative());
    // With gravity the shear localises under the top wall; from the linear profile the bed
    // below takes over a second to decelerate (docs/scenarios.md), from rest it only has
    // to creep.
    c.add_text(p + "initial_velocity", kind_ == CellKind::shear_cell ? "linear" : "rest",
               "velocity of the free particles at the start: 'linear' (the profile 0..Vw across the bed) or 'rest'",
               {"linear", "rest"});
    c.add_real(p + "wall_mass", 0.0, "kg", "mass M of the top wall in its z motion; 0: its particles' mass",
               Range::non_negative());
    c.add_real(p + "wall_damping_time", 1e-3, "s",
               "relaxation time tau of the top wall's z velocity (damping M/tau; 0: undamped)", Range::non_negative());
  }

  void check(const Config& c, const RunParameters& run) const override {
    const std::string p = name() + ".";
    for (const char* axis : {"length_x", "length_y"})
      if (c.real(p + axis) < 4 * run.diameter_max)
        throw ConfigError(c.describe(p + axis) + "the periodic cell must be at least 4 largest diameters (" +
                          millimetres(4 * run.diameter_max) + ") long");
    // Height of the packed bed (volume fraction ~0.6) against the two wall layers.
    const double v_mean = pi / 6 * mean_diameter_cubed(run.diameter_min, run.diameter_max);
    const double area = c.real(p + "length_x") * c.real(p + "length_y");
    const double height = static_cast<double>(run.count) * v_mean / (0.6 * area);
    const double walls = 2 * c.real(p + "wall_thickness") * run.mean_diameter;
    const double need = walls + 4 * run.mean_diameter;
    if (height < need) {
      const auto min_count = static_cast<long long>(std::ceil(need * 0.6 * area / v_mean));
      throw ConfigError(c.describe("particles.count") + "a " + millimetres(c.real(p + "length_x")) + " x " +
                        millimetres(c.real(p + "length_y")) + " cell holds a bed only " + millimetres(height) +
                        " tall, too thin for two wall layers of " + millimetres(walls / 2) +
                        " and four free layers: need at least " + std::to_string(min_count) + " particles");
    }
  }

  // The bed: the settled packing (and, for the chute, its prepared flow). The cells'
  // bed does not depend on the wall speed, pressure or start profile, so runs that
  // differ only in those share it.
  std::vector<std::string> bed_keys(const Config& c) const override {
    const std::string p = name() + ".";
    if (kind_ == CellKind::chute) return common_bed_keys(c, name(), {p + "settle_max_time"});
    return common_bed_keys(c, name(),
                           {p + "settle_max_time", p + "gravity", p + "wall_pressure", p + "wall_velocity",
                            p + "initial_velocity", p + "wall_mass", p + "wall_damping_time", p + "wall_thickness"});
  }

  ShearedBedSpec bed_spec(const Config& c, const RunParameters& run) const {
    const std::string p = name() + ".";
    ShearedBedSpec spec;
    spec.count = run.count;
    spec.length_x = c.real(p + "length_x");
    spec.length_y = c.real(p + "length_y");
    spec.mean_diameter = run.mean_diameter;
    spec.diameter_min = run.diameter_min;
    spec.diameter_max = run.diameter_max;
    spec.settle_gravity = c.real(p + "settle_gravity");
    spec.settle_max_time = c.real(p + "settle_max_time");
    spec.settle_limit_key = p + "settle_max_time";
    spec.wall_velocity = kind_ == CellKind::chute ? 0.0 : c.real(p + "wall_velocity");
    spec.wall_thickness = c.real(p + "wall_thickness");
    spec.linear_profile = kind_ != CellKind::chute && c.text(p + "initial_velocity") == "linear";
    spec.seed = run.seed;
    spec.threads = run.settings.threads;
    spec.timestep = run.settings.timestep;
    spec.material = run.material;
    spec.report = report_;
    return spec;
  }

  Bed prepare(const Config& c, const RunParameters& run) override {
    const ShearedBedSpec spec = bed_spec(c, run);
    ShearedBed settled = settle_sheared_bed(spec);
    if (kind_ != CellKind::chute) return {settled.domain, settled.particles};
    // The chute's walls are frozen before its preparation, which is part of the bed.
    ShearedBed bed = freeze_sheared_bed(settled, spec);
    ScenarioSetup s;
    s.domain = bed.domain;
    const Real3 g = c.real3("chute.gravity");
    s.gravity = {g[0], g[1], g[2]};
    s.particles = bed.particles;
    for (ParticleInit& q : s.particles) q.velocity = {0, 0, 0};
    if (c.real("chute.prepare_pressure_ratio") > 0 && c.real("chute.prepare_time") > 0)
      prepare_chute(s, c.real("chute.prepare_pressure_ratio"), c.real("chute.prepare_time"), run, report_);
    return {s.domain, s.particles};
  }

  ScenarioSetup from_bed(const Bed& prepared, const Config& c, const RunParameters& run) override {
    const std::string p = name() + ".";
    ScenarioSetup s;
    const Real3 g = c.real3(p + "gravity");
    s.gravity = {g[0], g[1], g[2]};
    if (kind_ == CellKind::chute) {
      s.domain = prepared.domain;
      s.particles = prepared.particles;
      return s;
    }
    ShearedBed settled;
    settled.domain = prepared.domain;
    settled.particles = prepared.particles;
    const ShearedBed bed = freeze_sheared_bed(settled, bed_spec(c, run));
    s.domain = bed.domain;
    // Head room for the floating top wall: the bed may dilate when sheared.
    s.domain.hi.z += std::max(0.5 * bed.top_z, 10 * run.diameter_max);
    s.particles = bed.particles;
    return s;
  }

  void start(Simulation& sim, const Config& c) override {
    const std::string p = name() + ".";
    const ParticleStore& s = sim.particles();
    double zmin = 1e308, zmax = -1e308;
    for (std::size_t i = 0; i < s.size(); ++i) zmin = std::min(zmin, s.z[i]), zmax = std::max(zmax, s.z[i]);
    const double mid = 0.5 * (zmin + zmax);
    bottom_.clear(), top_.clear();
    for (std::size_t i = 0; i < s.size(); ++i)
      if (!s.is_free(i)) (s.z[i] < mid ? bottom_ : top_).push_back(s.id[i]);
    std::sort(bottom_.begin(), bottom_.end());
    std::sort(top_.begin(), top_.end());
    area_ = sim.domain().length(0) * sim.domain().length(1);
    slabs_ = static_cast<std::size_t>(c.integer(p + "series_slabs"));
    if (kind_ == CellKind::chute) return;
    pressure_ = c.real(p + "wall_pressure");
    velocity_x_ = c.real(p + "wall_velocity");
    mass_ = c.real(p + "wall_mass");
    damping_time_ = c.real(p + "wall_damping_time");
    if (mass_ == 0)
      for (int64_t id : top_) mass_ += s.mass[sim.index_of(id)];
  }

  bool controls_each_step() const override { return kind_ != CellKind::chute; }

  void after_step(Simulation& sim) override {
    const WallSums top = sums(sim, top_), bottom = sums(sim, bottom_);
    accumulate(top, bottom);
    const double damping = damping_time_ > 0 ? top_vz_ / damping_time_ : 0.0;
    top_vz_ += sim.settings().timestep * ((top.fz - pressure_ * area_) / mass_ - damping);
    ParticleStore& s = sim.particles();
    for (int64_t id : top_) {
      const std::size_t i = sim.index_of(id);
      s.vx[i] = velocity_x_;
      s.vz[i] = top_vz_;
    }
  }

  std::vector<std::string> series_columns() const override {
    std::vector<std::string> out{"top_pressure", "top_shear_stress", "bottom_pressure", "bottom_shear_stress",
                                 "height",       "top_velocity_z",   "mean_velocity_x", "kinetic_energy"};
    for (std::string& column : slab_columns(slabs_, 0)) out.push_back(std::move(column));
    return out;
  }

  std::vector<double> series_row(const Simulation& sim) override {
    // Wall stresses: averages over the steps since the last row (instantaneous without control).
    if (samples_ == 0) accumulate(sums(sim, top_), sums(sim, bottom_));
    const double n = static_cast<double>(samples_);
    const double height = sums(sim, top_).z / static_cast<double>(std::max<std::size_t>(1, top_.size())) -
                          sums(sim, bottom_).z / static_cast<double>(std::max<std::size_t>(1, bottom_.size()));
    const ParticleStore& s = sim.particles();
    double vx = 0, free = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.is_free(i)) vx += s.vx[i], free += 1;
    std::vector<double> row{acc_[0] / n, acc_[1] / n, acc_[2] / n, acc_[3] / n,
                            height,      top_vz_,     free > 0 ? vx / free : 0, sim.kinetic_energy()};
    acc_[0] = acc_[1] = acc_[2] = acc_[3] = 0;
    samples_ = 0;
    append_slab_profiles(s, slab_layout(sim), row);
    return row;
  }

  void save_state(RunState& st) const override {
    st.set("cell.top_velocity_z", top_vz_);
    for (int k = 0; k < 4; ++k) st.set("cell.sum." + std::to_string(k), acc_[k]);
    st.set_int("cell.samples", samples_);
  }

  void load_state(const RunState& st) override {
    top_vz_ = st.get("cell.top_velocity_z");
    for (int k = 0; k < 4; ++k) acc_[k] = st.get("cell.sum." + std::to_string(k));
    samples_ = st.get_int("cell.samples");
  }

 private:
  // The chute's preparation: with the run's gravity along x the bed flows while the top
  // layer floats in z under P0 = ratio * (the shear stress each wall must carry, free
  // mass |G| / 2A) by the shear cell's control law (Vw = 0, M its particles' mass,
  // tau 1 ms), so the bed dilates to a flowing packing fraction.
  // The top layer is then frozen where it is (moving it to its mean height would
  // change contact overlaps of nanometres by its fluctuations of micrometres: a kick
  // that stops and reverses the flow); the free particles keep their velocities.
  static void prepare_chute(ScenarioSetup& s, double ratio, double duration, const RunParameters& run,
                            const std::function<void(const SettleStatus&)>& report) {
    double zmin = 1e308, zmax = -1e308;
    for (const ParticleInit& q : s.particles) zmin = std::min(zmin, q.position.z), zmax = std::max(zmax, q.position.z);
    const double mid = 0.5 * (zmin + zmax);
    Domain d = s.domain;
    d.hi.z += std::max(0.5 * (zmax - zmin), 10 * run.diameter_max);  // head room for the dilating bed
    SimulationSettings settings = run.settings;
    settings.gravity = s.gravity;
    Simulation sim(d, {run.material}, settings);
    std::vector<int64_t> top;
    for (const ParticleInit& q : s.particles) {
      sim.add_particle(q);
      if (q.group != Group::free && q.position.z > mid) top.push_back(q.id);
    }
    sim.setup();
    double mass = 0;
    for (int64_t id : top) mass += sim.particles().mass[sim.index_of(id)];
    const double area = d.length(0) * d.length(1), dt = settings.timestep, tau = 1e-3;
    double free_mass = 0, free_count = 0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
      if (sim.particles().is_free(i)) free_mass += sim.particles().mass[i], free_count += 1;
    const double g_parallel = std::sqrt(s.gravity.x * s.gravity.x + s.gravity.y * s.gravity.y);
    const double pressure = ratio * free_mass * g_parallel / (2 * area);
    if (!(pressure > 0)) return;  // no gravity along the walls: nothing to flow, nothing to prepare
    const auto steps = static_cast<int64_t>(std::llround(duration / dt));
    double w = 0;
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
      const WallSums t = sums(sim, top);
      w += dt * ((t.fz - pressure * area) / mass - w / tau);
      ParticleStore& ps = sim.particles();
      for (int64_t id : top) {
        const std::size_t i = sim.index_of(id);
        ps.vx[i] = ps.vy[i] = 0;
        ps.vz[i] = w;
      }
    }
    s.particles = snapshot(sim);
    double z_top = -1e308;
    for (ParticleInit& q : s.particles) {
      q.position = {sim.domain().wrap(0, q.position.x), sim.domain().wrap(1, q.position.y), q.position.z};
      if (q.group != Group::free) q.velocity = q.angular_velocity = {0, 0, 0};
      z_top = std::max(z_top, q.position.z);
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
    for (int64_t id : bottom_) lo = std::max(lo, s.z[sim.index_of(id)]);
    for (int64_t id : top_) hi = std::min(hi, s.z[sim.index_of(id)]);
    l.z_lo = lo, l.z_hi = hi;
    if (bottom_.empty() || top_.empty() || !(hi > lo)) l.z_lo = l.z_hi = 0;
    return l;
  }

  static WallSums sums(const Simulation& sim, const std::vector<int64_t>& ids) {
    WallSums w;
    const ParticleStore& s = sim.particles();
    for (int64_t id : ids) {
      const std::size_t i = sim.index_of(id);
      w.fx += s.fx[i], w.fz += s.fz[i], w.z += s.z[i];
    }
    return w;
  }

  // Stresses the bed exerts: compression and the drag against each wall's motion positive.
  void accumulate(const WallSums& top, const WallSums& bottom) {
    acc_[0] += top.fz / area_;
    acc_[1] += -top.fx / area_;
    acc_[2] += -bottom.fz / area_;
    acc_[3] += bottom.fx / area_;
    ++samples_;
  }

  CellKind kind_;
  std::vector<int64_t> bottom_, top_;
  double area_ = 0, pressure_ = 0, velocity_x_ = 0, mass_ = 0, damping_time_ = 0;
  double top_vz_ = 0;
  std::size_t slabs_ = 0;
  double acc_[4] = {0, 0, 0, 0};
  int64_t samples_ = 0;
};

}  // namespace

std::unique_ptr<Scenario> make_particle_wall_cell(CellKind kind) { return std::make_unique<ParticleWallCell>(kind); }

}  // namespace dilatant
