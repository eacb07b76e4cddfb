#include "dilatant/engine/simulation.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "dilatant/engine/error.hpp"
#include "dilatant/engine/integrator.hpp"
#include "dilatant/kernels/contact_settings.hpp"

namespace dilatant {

namespace {
constexpr std::size_t particle_chunk = 1024;
// The integrator's loops run one after another over blocks this small, so that a
// block's arrays are still in L1 for the next loop (in a large system they would
// otherwise come from memory once per loop).
constexpr std::size_t l1_block = 128;
static_assert(l1_block == NeighborList::check_block && particle_chunk % l1_block == 0,
              "the skin check's blocks are the integrator's");


std::string vec_text(const Vec3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
  return buf;
}
bool finite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

Simulation::Simulation(const Domain& domain, std::vector<Material> materials, const SimulationSettings& settings)
    : domain_(domain), materials_(std::move(materials)), settings_(settings), scheduler_(settings.threads) {
  if (materials_.empty()) throw SimulationError("at least one material is needed");
  for (int a = 0; a < 3; ++a)
    if (!(domain_.length(a) > 0)) throw SimulationError("domain: hi must exceed lo on every axis");
  if (!(settings_.timestep > 0)) throw SimulationError("timestep must be positive");
  if (!(settings_.skin >= 0)) throw SimulationError("skin must not be negative");
  const std::size_t m = materials_.size();
  material_pairs_.resize(m * m);
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b) material_pairs_[a * m + b] = combine(materials_[a], materials_[b]);
  pairs_.set_materials(material_pairs_, static_cast<int>(m));
  wall_contacts_.set_materials(material_pairs_, static_cast<int>(m));
  neighbors_.set_periodic(domain_.periodic);
}

void Simulation::choose_skin_rule() {
  // With LIGGGHTS's history kept until a rebuild, when lists are rebuilt is physics:
  // LIGGGHTS's own rule then. Otherwise the ranges too, and without walls (whose
  // candidate lists need every displacement within the skin) the blocks' local ranges.
  using Rule = NeighborList::SkinRule;
  neighbors_.set_skin_rule(settings_.contact.history == HistoryMode::keep_until_rebuild ? Rule::half_skin
                           : walls_.empty()                                             ? Rule::half_skin_or_ranges_or_local
                                                                                        : Rule::half_skin_or_ranges);
}

void Simulation::add_particle(const ParticleInit& p) {
  if (set_up_) throw SimulationError("particles must be added before the first step");
  if (!(p.radius > 0) || !std::isfinite(p.radius))
    throw SimulationError("particle id " + std::to_string(p.id) + ": radius must be positive and finite");
  if (p.id < 0) throw SimulationError("particle ids must not be negative (got " + std::to_string(p.id) + ")");
  if (p.material < 0 || static_cast<std::size_t>(p.material) >= materials_.size())
    throw SimulationError("particle id " + std::to_string(p.id) + ": material " + std::to_string(p.material) +
                          " does not exist");
  store_.add(p, materials_[static_cast<std::size_t>(p.material)].density);
}

std::size_t Simulation::add_wall(const Wall& w) {
  if (set_up_) throw SimulationError("walls must be added before the first step");
  if (w.material < 0 || static_cast<std::size_t>(w.material) >= materials_.size())
    throw SimulationError("wall material " + std::to_string(w.material) + " does not exist");
  walls_.push_back(w);
  return walls_.size() - 1;
}

void Simulation::update_kick_factors() {
  const double dtf = 0.5 * settings_.timestep;
  kick_v_.resize(store_.size());
  kick_w_.resize(store_.size());
  kinematic_.clear();
  for (std::size_t n = 0; n < store_.size(); ++n) {
    const bool free = store_.is_free(n);
    if (!free) kinematic_.push_back(n);
    const double m = store_.mass[n], r = store_.radius[n];
    kick_v_[n] = free ? dtf / m : 0.0;
    kick_w_[n] = free ? dtf / 0.4 / (r * r * m) : 0.0;
  }
}

void Simulation::update_index_of_id() { id_index_.build(store_.id.data(), store_.size()); }

std::size_t Simulation::index_of(int64_t id) const {
  const int64_t n = id_index_.find(id);
  if (n < 0) throw SimulationError("no particle has id " + std::to_string(id));
  return static_cast<std::size_t>(n);
}

void Simulation::setup() {
  if (set_up_) return;
  if (store_.size() == 0) throw SimulationError("no particles to simulate");
  update_index_of_id();
  check_positions_near_domain("");
  check_cell_count();
  choose_skin_rule();
  rebuild(true);
  compute_forces(ForcePass::setup);  // also reports overlaps beyond the sane fraction
  check_health("set-up");
  set_up_ = true;
}

void Simulation::rebuild(bool reorder) {
  // Pair state is carried by merging each particle's old and new rows when no
  // particle changes its index, and by particle id across a reorder, from the slots.
  pairs_.sync_histories(scheduler_);
  const bool same_indices = !reorder && neighbors_.builds() > 0 && neighbors_.particle_count() == store_.size() &&
                            pairs_.size() == neighbors_.pair_count();
  const CarriedHistories carried =
      same_indices ? CarriedHistories{}
                   : pairs_.touching_histories(neighbors_, store_, settings_.contact.history, scheduler_);
  scheduler_.for_chunks(store_.size(), particle_chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t n = begin; n < end; ++n) {
      store_.x[n] = domain_.wrap(0, store_.x[n]);
      store_.y[n] = domain_.wrap(1, store_.y[n]);
      store_.z[n] = domain_.wrap(2, store_.z[n]);
    }
  });
  check_health("neighbour rebuild");
  bin_grid();
  std::vector<std::size_t> order;
  if (reorder) {
    order.assign(grid_.cell_order().begin(), grid_.cell_order().end());
    store_.permute(order);
    update_index_of_id();
    update_kick_factors();
    bin_grid();
  }
  rows_.copy_all(store_, scheduler_);  // wrapped, perhaps reordered
  neighbors_.build(store_, domain_, grid_, settings_.skin, scheduler_);
  force_tasks_.build(neighbors_, scheduler_);
  if (same_indices)
    pairs_.adopt_same_indices(neighbors_, store_, rows_, domain_.minimum_image(), settings_, scheduler_);
  else
    pairs_.adopt(neighbors_, store_, rows_, domain_.minimum_image(), settings_, carried, id_index_, scheduler_);
  wall_contacts_.build(walls_, store_, grid_, settings_.skin, reorder ? &order : nullptr);
}

void Simulation::check_positions_near_domain(const std::string& context) const {
  // Within a box length of the domain (a periodic position drifts out by at most a
  // skin before it is wrapped), so that wrapping and binning them is well defined.
  for (std::size_t k = 0; k < store_.size(); ++k) {
    const double c[3] = {store_.x[k], store_.y[k], store_.z[k]};
    for (int a = 0; a < 3; ++a)
      if (!(c[a] >= domain_.lo_of(a) - domain_.length(a) && c[a] <= domain_.lo_of(a) + 2 * domain_.length(a)))
        throw SimulationError(context + "particle id " + std::to_string(store_.id[k]) + " at " +
                              vec_text({c[0], c[1], c[2]}) + " is far outside the domain " + vec_text(domain_.lo) +
                              " to " + vec_text(domain_.hi));
  }
}

void Simulation::check_cell_count() const {
  // The cell grid's tables (offsets, runs of adjacent cells, largest index) cost
  // about 100 bytes a cell: a box far larger than its particles need (1 m for
  // 0.8 mm grains) would ask for terabytes.
  const double rmax = *std::max_element(store_.radius.begin(), store_.radius.end());
  const double width = 2 * rmax + settings_.skin;
  double cells = 1;
  for (int a = 0; a < 3; ++a) cells *= std::max(1.0, std::floor(domain_.length(a) / width));
  const double allowed = std::max(double{1 << 21}, 64.0 * static_cast<double>(store_.size()));
  if (!(cells <= allowed)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.3g cells of %.3g m (2 x the largest radius + skin), at most %.3g for %zu particles",
                  cells, width, allowed, store_.size());
    throw SimulationError(std::string("domain ") + vec_text(domain_.lo) + " to " + vec_text(domain_.hi) + ": " + buf +
                          ": the box is far larger than its particles need (shrink it)");
  }
}

void Simulation::bin_grid() {
  const double rmax = store_.size() ? *std::max_element(store_.radius.begin(), store_.radius.end()) : 0.0;
  grid_.bin(store_, domain_, 2 * rmax + settings_.skin, scheduler_);
}

void Simulation::compute_forces(ForcePass pass, bool kinematic_drift_deferred) {
  const BlockFinisher finish({store_, rows_, neighbors_, force_tasks_, pairs_, walls_, wall_contacts_, settings_,
                              settings_.gravity, kick_v_.data(), kick_w_.data()},
                             pass, kinematic_drift_deferred);
  auto block = [&](std::size_t b, bool shared) {
    return finish(b * l1_block, std::min(store_.size(), (b + 1) * l1_block), shared);
  };

  // A block is finished by the last of the force tasks that read it, as soon as that
  // task's sums are stored: no task waits for another, no second pass over the
  // particles follows, and most blocks are finished by the core that just summed
  // them.
  const ForceTaskPlan& plan = force_tasks_;
  std::vector<std::atomic<int32_t>> readers_left(plan.shared_block_count());
  for (std::size_t q = 0; q < readers_left.size(); ++q)
    readers_left[q].store(plan.shared_block_readers(q), std::memory_order_relaxed);
  auto task_done = [&](std::size_t task) {
    const auto [first, end] = plan.task_blocks(task);
    for (std::size_t b = first; b < end; ++b)
      if (!plan.block_shared(b)) block(b, false);
    // acq_rel: the task finishing a shared block sees what every other reader wrote.
    for (std::size_t m = plan.task_shared_begin(task); m < plan.task_shared_end(task); ++m) {
      const std::size_t q = plan.task_shared(m);
      if (readers_left[q].fetch_sub(1, std::memory_order_acq_rel) == 1) block(plan.shared_block(q), true);
    }
  };
  // The contact forces kept for output are those of a run's last step: within a run
  // no one reads them.
  const bool update_history = pass != ForcePass::setup;
  const bool record_forces = pass != ForcePass::within_run;
  pairs_.compute(neighbors_, force_tasks_, store_, rows_, domain_.minimum_image(), settings_, update_history, record_forces,
                 scheduler_, task_done);
  check_overlaps();
  if (pass == ForcePass::within_run) translate_walls();
}

void Simulation::kick_and_drift(std::size_t begin, std::size_t end) {
  kick(store_, kick_v_.data(), kick_w_.data(), begin, end);
  const DisplacementBound step = drift(store_, settings_.timestep, begin, end);
  rows_.copy(store_, begin, end);
  neighbors_.widen_block(begin, step);
}

void Simulation::translate_walls() {
  for (Wall& w : walls_)
    if (w.translates) w.origin = w.origin + settings_.timestep * w.velocity;
}

void Simulation::initial_integrate() {
  scheduler_.for_chunks(store_.size(), particle_chunk, [&](std::size_t chunk_begin, std::size_t chunk_end) {
    for (std::size_t begin = chunk_begin; begin < chunk_end; begin += l1_block)
      kick_and_drift(begin, std::min(chunk_end, begin + l1_block));
  });
  translate_walls();
}

void Simulation::run(int64_t steps, KinematicControl* control) {
  setup();
  // The caller may have changed particles since the last run (ParticleRows).
  rows_.copy_all(store_, scheduler_);
  // Within a run, a step's last pass also does the next step's first
  // (ForcePass::within_run); the last step of the run ends at the step boundary.
  // With a control, the kinematic particles drift after it instead.
  bool integrated = false;
  for (int64_t s = 0; s < steps; ++s) {
    if (!integrated) initial_integrate();
    if (neighbors_.needs_rebuild(store_, scheduler_)) {
      const bool reorder = settings_.reorder_every > 0 &&
                           neighbors_.builds() % static_cast<std::size_t>(settings_.reorder_every) == 0;
      rebuild(reorder);
    } else if (!walls_.empty()) {
      wall_contacts_.refresh_if_moved(walls_, store_, grid_);
    }
    integrated = s + 1 < steps;
    compute_forces(integrated ? ForcePass::within_run : ForcePass::last_step, control != nullptr);
    ++step_;
    time_ += settings_.timestep;
    if (control) {
      control->after_forces(*this);
      if (integrated) drift_kinematic();
    }
    if (settings_.health_check_every > 0 && step_ % settings_.health_check_every == 0) check_health("step");
  }
}

void Simulation::drift_kinematic() {
  const double dt = settings_.timestep;
  ParticleStore& p = store_;
  for (std::size_t n : kinematic_) p.x[n] += dt * p.vx[n], p.y[n] += dt * p.vy[n], p.z[n] += dt * p.vz[n];
  rows_.copy(store_, kinematic_);  // their new positions and the velocities the control set
  neighbors_.include_displacements(store_, kinematic_);
}

// The first index in [0, n) for which bad(i) holds, or n; scanned in parallel chunks.
template <class Bad>
std::size_t first_bad(Scheduler& sched, std::size_t n, const Bad& bad) {
  constexpr std::size_t chunk = 4096;
  std::vector<std::size_t> first((n + chunk - 1) / chunk, n);
  sched.for_chunks(n, chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      if (bad(i)) {
        first[begin / chunk] = i;
        return;
      }
  });
  for (std::size_t f : first)
    if (f < n) return f;
  return n;
}

void Simulation::check_health(const char* where) {
  const ParticleStore& p = store_;
  auto fail = [&](std::size_t n, const std::string& what) {
    std::ostringstream msg;
    msg << "blow-up at step " << step_ << " (t = " << time_ << " s, " << where << "): particle id " << p.id[n]
        << " " << what << "; check the timestep against the contact duration, and the initial overlaps";
    throw SimulationError(msg.str());
  };
  auto outside = [&](std::size_t n, int a) {
    const double c = a == 0 ? p.x[n] : a == 1 ? p.y[n] : p.z[n];
    return !domain_.periodic[a] && (c < domain_.lo_of(a) || c > domain_.hi_of(a));
  };
  const std::size_t n = first_bad(scheduler_, p.size(), [&](std::size_t q) {
    return !finite(p.position(q)) || !finite(p.velocity(q)) || !finite(p.angular_velocity(q)) || outside(q, 0) ||
           outside(q, 1) || outside(q, 2);
  });
  if (n < p.size()) {
    if (!finite(p.position(n))) fail(n, "has a non-finite position " + vec_text(p.position(n)));
    if (!finite(p.velocity(n))) fail(n, "has a non-finite velocity " + vec_text(p.velocity(n)));
    if (!finite(p.angular_velocity(n))) fail(n, "has a non-finite angular velocity " + vec_text(p.angular_velocity(n)));
    for (int a = 0; a < 3; ++a)
      if (outside(n, a))
        fail(n, "left the bounded box along " + std::string(1, static_cast<char>('x' + a)) + " at " +
                    vec_text(p.position(n)));
  }
  // Overlaps beyond the sane fraction: the pair forces check every contact at every
  // step (check_overlaps).
}

void Simulation::check_overlaps() {
  const int64_t deep = pairs_.too_deep();
  if (deep < 0) return;
  // Reported from the positions after this step's drift (the force tasks drift the
  // blocks they finish): one step's motion off the overlap the pair loop found.
  const ParticleStore& p = store_;
  const auto k = static_cast<std::size_t>(deep);
  const auto a = static_cast<std::size_t>(neighbors_.i()[k]);
  const auto b = static_cast<std::size_t>(neighbors_.j()[k]);
  const Vec3d d = domain_.minimum_image(p.position(a), p.position(b));
  std::ostringstream msg;
  msg << "blow-up at step " << step_ << " (t = " << time_ << " s, pair forces): particle id " << p.id[a]
      << " overlaps particle id " << p.id[b] << " by " << p.radius[a] + p.radius[b] - std::sqrt(dot(d, d))
      << " m, more than " << settings_.max_overlap_fraction
      << " of the smaller radius; check the timestep against the contact duration, and the initial overlaps";
  throw SimulationError(msg.str());
}

std::vector<PairContactRecord> Simulation::pair_contact_records() const {
  std::vector<PairContactRecord> out;
  out.reserve(pair_contact_count());  // the hopper's 72,000: growing by doubling cost a third of this
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.touching(k)) continue;
    const auto a = static_cast<std::size_t>(neighbors_.i()[k]);
    const auto b = static_cast<std::size_t>(neighbors_.j()[k]);
    out.push_back({store_.id[a], store_.id[b], pairs_.force(k),
                   domain_.minimum_image(store_.position(a), store_.position(b))});
  }
  return out;
}

std::size_t Simulation::pair_contact_count() const {
  std::size_t n = 0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) n += pairs_.touching(k);
  return n;
}

std::vector<WallContactRecord> Simulation::wall_contact_records() const {
  std::vector<WallContactRecord> out;
  const WallContacts& c = wall_contacts_;
  for (std::size_t n = 0; n < store_.size(); ++n)
    for (std::size_t k = c.row_begin(n); k < c.row_end(n); ++k)
      if (c.touching(k)) out.push_back({store_.id[n], c.wall(k), c.force(k), c.point(k)});
  return out;
}

double Simulation::kinetic_energy() const {
  double e = 0;
  for (std::size_t n = 0; n < store_.size(); ++n) {
    if (!store_.is_free(n)) continue;
    e += 0.5 * store_.mass[n] * dot(store_.velocity(n), store_.velocity(n));
    e += 0.5 * store_.inertia[n] * dot(store_.angular_velocity(n), store_.angular_velocity(n));
  }
  return e;
}

}  // namespace dilatant

namespace dilatant {

namespace {
constexpr uint64_t checkpoint_magic = 0x544b43544e414c49ULL;  // "ILANTCKT"
// 2: walls through a candidate list; 3: the force task plan rebuilt on load, not stored;
// 4: the j-side histories of pairs across a periodic boundary; 5: a checksum at the end;
// 6: without the pair forces kept for output and the j-side sums (PairContacts::save),
// 39 % of the hopper's file, 15 % of it compressed. Version 5 still loads: the study's
// unfinished runs were stored in it.
constexpr uint32_t checkpoint_version = 6;
constexpr uint32_t oldest_readable_checkpoint = 5;
}  // namespace

void Simulation::save_checkpoint(const std::string& path) const {
  if (!set_up_) throw SimulationError(path + ": nothing to checkpoint before the first step");
  const std::string tmp = path + ".tmp";
  {
    BinaryWriter w(tmp);
    w.value(checkpoint_magic), w.value(checkpoint_version);
    w.value(step_), w.value(time_);
    w.value(static_cast<uint64_t>(walls_.size()));
    for (const Wall& wall : walls_) w.value(wall.origin);
    store_.save(w);
    neighbors_.save(w);
    pairs_.save(w);
    wall_contacts_.save(w);
    w.finish();
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw SimulationError(path + ": cannot move the checkpoint in place");
}

void Simulation::load_checkpoint(const std::string& path) {
  BinaryReader r(path);
  load_checkpoint(r);
}

void Simulation::load_checkpoint(BinaryReader& r) {
  const std::string& path = r.source();
  if (set_up_ || store_.size() != 0)
    throw SimulationError(path + ": load a checkpoint into a fresh simulation without particles");
  uint64_t magic = 0;
  uint32_t version = 0;
  r.value(magic), r.value(version);
  if (magic != checkpoint_magic) throw SimulationError(path + ": not a dilatant checkpoint");
  if (version < oldest_readable_checkpoint || version > checkpoint_version)
    throw SimulationError(path + ": checkpoint version " + std::to_string(version) + ", this build reads " +
                          std::to_string(oldest_readable_checkpoint) + " to " + std::to_string(checkpoint_version));
  r.verify_checksum();
  r.value(step_), r.value(time_);
  if (step_ < 0 || !std::isfinite(time_) || time_ < 0)
    throw SimulationError(path + ": corrupt checkpoint (step " + std::to_string(step_) + ", time " +
                          std::to_string(time_) + ")");
  uint64_t walls = 0;
  r.value(walls);
  if (walls != walls_.size())
    throw SimulationError(path + ": checkpoint has " + std::to_string(walls) + " walls, this run " +
                          std::to_string(walls_.size()));
  for (Wall& wall : walls_) r.value(wall.origin);
  store_.load(r);
  const std::size_t n = store_.size();
  if (n == 0) throw SimulationError(path + ": corrupt checkpoint (no particles)");
  for (std::size_t k = 0; k < n; ++k)
    if (store_.material[k] < 0 || static_cast<std::size_t>(store_.material[k]) >= materials_.size())
      throw SimulationError(path + ": corrupt checkpoint (particle " + std::to_string(k) + " has material " +
                            std::to_string(store_.material[k]) + " of " + std::to_string(materials_.size()) + ")");
  check_positions_near_domain(path + ": corrupt checkpoint: ");
  check_cell_count();
  neighbors_.load(r, n);
  force_tasks_.build(neighbors_, scheduler_);
  pairs_.load(r, neighbors_.pair_count(), settings_, version);
  wall_contacts_.load(r, walls_.size(), n);
  r.expect_end();
  update_index_of_id();
  update_kick_factors();
  bin_grid();  // read by the walls' candidate search between rebuilds (refresh_if_moved)
  choose_skin_rule();
  set_up_ = true;
}

}  // namespace dilatant
