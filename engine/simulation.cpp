#include "dilatant/engine/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <unordered_set>

#include "dilatant/engine/error.hpp"
#include "dilatant/kernels/simd.hpp"

namespace dilatant {

namespace {
constexpr std::size_t particle_chunk = 1024;
// The integrator's loops run one after another over blocks this small, so that a
// block's arrays are still in L1 for the next loop (in a large system they would
// otherwise come from memory once per loop).
constexpr std::size_t l1_block = 128;
static_assert(l1_block == NeighborList::check_block && particle_chunk % l1_block == 0,
              "the skin check's blocks are the integrator's");


// Half a velocity Verlet kick. The factors are fix nve/sphere's dt/2/m and
// dt/2/0.4/(r^2 m), computed with its arithmetic once per particle (the same values
// it recomputes every step), and zero for kinematic particles, which keep the
// velocity they were given.
// With `twice`, the step's last half kick and the next step's first, which use the
// same force: the same two additions, in one pass over the velocities.
template <bool Twice = false>
void kick(ParticleStore& p, const double* __restrict kv, const double* __restrict kw, std::size_t begin,
          std::size_t end) {
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict vz = p.vz.data();
  double* __restrict wx = p.wx.data();
  double* __restrict wy = p.wy.data();
  double* __restrict wz = p.wz.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict fz = p.fz.data();
  const double* __restrict tx = p.tx.data();
  const double* __restrict ty = p.ty.data();
  const double* __restrict tz = p.tz.data();
#pragma GCC ivdep  // the arrays are distinct (restrict on locals does not convince GCC 12)
  for (std::size_t n = begin; n < end; ++n) {
    const double ax = kv[n] * fx[n], ay = kv[n] * fy[n], az = kv[n] * fz[n];
    const double bx = kw[n] * tx[n], by = kw[n] * ty[n], bz = kw[n] * tz[n];
    if constexpr (Twice) {
      vx[n] = (vx[n] + ax) + ax, vy[n] = (vy[n] + ay) + ay, vz[n] = (vz[n] + az) + az;
      wx[n] = (wx[n] + bx) + bx, wy[n] = (wy[n] + by) + by, wz[n] = (wz[n] + bz) + bz;
    } else {
      vx[n] += ax, vy[n] += ay, vz[n] += az;
      wx[n] += bx, wy[n] += by, wz[n] += bz;
    }
  }
}

// m g on the free particles of [begin, end).
void add_gravity(ParticleStore& p, const Vec3d& g, std::size_t begin, std::size_t end) {
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  const Group* __restrict group = p.group.data();
  const double* __restrict mass = p.mass.data();
#pragma GCC ivdep
  for (std::size_t n = begin; n < end; ++n) {
    const bool free = group[n] == Group::free;
    fx[n] = free ? fx[n] + mass[n] * g.x : fx[n];
    fy[n] = free ? fy[n] + mass[n] * g.y : fy[n];
    fz[n] = free ? fz[n] + mass[n] * g.z : fz[n];
  }
}

// The drift of [begin, end): x += dt v. Returns a bound on how far it moved any of
// them: dt |v|max, with room for the rounding of dt v and of the sum (an ulp of the
// largest coordinate); NaN if a velocity is not finite. The bound is a second loop
// over the block, still in L1.
double drift(ParticleStore& p, double dt, std::size_t begin, std::size_t end) {
  double* __restrict x = p.x.data();
  double* __restrict y = p.y.data();
  double* __restrict z = p.z.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
#pragma GCC ivdep
  for (std::size_t n = begin; n < end; ++n) x[n] += dt * vx[n], y[n] += dt * vy[n], z[n] += dt * vz[n];
  // In SIMD batches by hand: GCC 12 does not vectorise max reductions of doubles
  // without -ffast-math. |v|^2 is not finite if a velocity is not.
  using simd::Batch;
  constexpr std::size_t w = simd::width;
  const Batch big(std::numeric_limits<double>::max());
  Batch v2max_b(0.0), xmax_b(0.0);
  auto not_finite_b = Batch(0.0) != Batch(0.0);
  std::size_t n = begin;
  for (; n + w <= end; n += w) {
    const Batch a = Batch::load_unaligned(vx + n), b = Batch::load_unaligned(vy + n), c = Batch::load_unaligned(vz + n);
    const Batch v2 = a * a + b * b + c * c;
    not_finite_b = not_finite_b | !(v2 <= big);
    v2max_b = simd::max(v2max_b, v2);
    xmax_b = simd::max(xmax_b, simd::max(simd::abs(Batch::load_unaligned(x + n)),
                                         simd::max(simd::abs(Batch::load_unaligned(y + n)),
                                                   simd::abs(Batch::load_unaligned(z + n)))));
  }
  alignas(64) double lanes[2][w];
  v2max_b.store_aligned(lanes[0]);
  xmax_b.store_aligned(lanes[1]);
  double v2max = 0, xmax = 0;
  bool not_finite = simd::any(not_finite_b);
  for (std::size_t l = 0; l < w; ++l) v2max = std::max(v2max, lanes[0][l]), xmax = std::max(xmax, lanes[1][l]);
  for (; n < end; ++n) {
    const double v2 = vx[n] * vx[n] + vy[n] * vy[n] + vz[n] * vz[n];
    not_finite |= !(v2 <= std::numeric_limits<double>::max());
    v2max = std::max(v2max, v2);
    xmax = std::max(xmax, std::max(std::fabs(x[n]), std::max(std::fabs(y[n]), std::fabs(z[n]))));
  }
  if (not_finite) return std::numeric_limits<double>::quiet_NaN();
  return dt * std::sqrt(v2max) * (1 + 1e-12) + 0x1p-51 * xmax;
}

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
  pair_settings_ = {settings_.model, settings_.contact, settings_.use_simd, settings_.timestep,
                    settings_.max_overlap_fraction};
  pairs_.set_materials(material_pairs_, static_cast<int>(m));
}

void Simulation::add_particle(const ParticleInit& p) {
  if (set_up_) throw SimulationError("particles must be added before the first step");
  if (!(p.radius > 0)) throw SimulationError("particle id " + std::to_string(p.id) + ": radius must be positive");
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
  for (std::size_t n = 0; n < store_.size(); ++n) {
    const bool free = store_.is_free(n);
    const double m = store_.mass[n], r = store_.radius[n];
    kick_v_[n] = free ? dtf / m : 0.0;
    kick_w_[n] = free ? dtf / 0.4 / (r * r * m) : 0.0;
  }
}

void Simulation::update_index_of_id() {
  int64_t max_id = -1;
  for (int64_t id : store_.id) max_id = std::max(max_id, id);
  index_of_id_.assign(static_cast<std::size_t>(max_id + 1), -1);
  for (std::size_t n = 0; n < store_.size(); ++n) {
    int64_t& slot = index_of_id_[static_cast<std::size_t>(store_.id[n])];
    if (slot >= 0) throw SimulationError("particle id " + std::to_string(store_.id[n]) + " is used twice");
    slot = static_cast<int64_t>(n);
  }
}

void Simulation::setup() {
  if (set_up_) return;
  if (store_.size() > 64 * (static_cast<std::size_t>(*std::max_element(store_.id.begin(), store_.id.end())) + 1))
    throw SimulationError("particle ids are too sparse");
  update_index_of_id();
  wall_contacts_.resize(walls_.size(), store_.size());
  rebuild(true);
  compute_forces(false, false);  // also reports overlaps beyond the sane fraction
  check_health("set-up");
  set_up_ = true;
}

void Simulation::rebuild(bool reorder) {
  // Pair state is carried by merging each particle's old and new rows when no
  // particle changes its index, and by particle id across a reorder.
  const bool same_indices = !reorder && neighbors_.row_start.size() == store_.size() + 1 &&
                            pairs_.size() == neighbors_.pair_count();
  const CarriedHistories carried =
      same_indices ? CarriedHistories{}
                   : pairs_.touching_histories(neighbors_, store_, pair_settings_.contact.history, scheduler_);
  scheduler_.for_chunks(store_.size(), particle_chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t n = begin; n < end; ++n) {
      store_.x[n] = domain_.wrap(0, store_.x[n]);
      store_.y[n] = domain_.wrap(1, store_.y[n]);
      store_.z[n] = domain_.wrap(2, store_.z[n]);
    }
  });
  check_health("neighbour rebuild");
  const double rmax = store_.size() ? *std::max_element(store_.radius.begin(), store_.radius.end()) : 0.0;
  const double cell = 2 * rmax + settings_.skin;
  grid_.bin(store_, domain_, cell);
  if (reorder) {
    std::vector<std::size_t> order(grid_.cell_order().begin(), grid_.cell_order().end());
    store_.permute(order);
    wall_contacts_.permute(order);
    update_index_of_id();
    update_kick_factors();
    grid_.bin(store_, domain_, cell);
  }
  neighbors_.build(store_, domain_, grid_, settings_.skin, scheduler_);
  if (same_indices)
    pairs_.adopt_same_indices(neighbors_, store_, domain_.minimum_image(), pair_settings_, scheduler_);
  else
    pairs_.adopt(neighbors_, store_, domain_.minimum_image(), pair_settings_, carried, index_of_id_, scheduler_);
}

bool Simulation::compute_forces(bool update_history, bool final_kick, bool then_integrate) {
  const Vec3d g = settings_.gravity;
  const int nmat = static_cast<int>(materials_.size());
  const bool integrate = final_kick && then_integrate;
  // Per particle, in this order: the pair forces of its own task (already in f and
  // t), what it receives as j from earlier tasks, gravity, walls, the half kick(s)
  // and, within a run, the next step's drift. Each is its own loop over an L1 block,
  // so that the plain ones vectorise. Whether the block moved beyond the skin check.
  // Only a shared block can hold a particle that receives from an earlier task.
  auto finish_block = [&](std::size_t begin, std::size_t end, bool shared) {
    ParticleStore& p = store_;
    for (std::size_t n = begin; shared && n < end; ++n) {
      if (!pairs_.receives_remote_as_j(neighbors_, n)) continue;
      Vec3d f = p.force(n), t = p.torque(n);
      pairs_.add_remote_as_j(neighbors_, n, f, t);
      p.fx[n] = f.x, p.fy[n] = f.y, p.fz[n] = f.z;
      p.tx[n] = t.x, p.ty[n] = t.y, p.tz[n] = t.z;
    }
    if (g.x != 0 || g.y != 0 || g.z != 0) add_gravity(p, g, begin, end);
    if (!walls_.empty())
      for (std::size_t n = begin; n < end; ++n) {
        if (!p.is_free(n)) continue;
        Vec3d f = p.force(n), t = p.torque(n);
        wall_contacts_.apply(walls_, material_pairs_, nmat, pair_settings_, p, n, update_history, f, t);
        p.fx[n] = f.x, p.fy[n] = f.y, p.fz[n] = f.z;
        p.tx[n] = t.x, p.ty[n] = t.y, p.tz[n] = t.z;
      }
    if (!final_kick) return false;
    if (!integrate) {
      kick(store_, kick_v_.data(), kick_w_.data(), begin, end);
      return false;
    }
    // This step's last half kick, then the next step's first half kick and drift.
    kick<true>(store_, kick_v_.data(), kick_w_.data(), begin, end);
    return drift_and_check(begin, end);
  };
  auto block = [&](std::size_t b, bool shared) {
    return finish_block(b * l1_block, std::min(store_.size(), (b + 1) * l1_block), shared);
  };

  // A block is finished by the last of the force tasks that read it, as soon as that
  // task's sums are stored: no task waits for another, no second pass over the
  // particles follows, and most blocks are finished by the core that just summed
  // them. Each particle gets the same arithmetic whichever thread does it.
  const NeighborList& nl = neighbors_;
  const std::size_t tasks = nl.task_start.size() - 1;
  std::vector<std::atomic<int32_t>> readers_left(nl.shared_blocks.size());
  for (std::size_t q = 0; q < readers_left.size(); ++q)
    readers_left[q].store(nl.shared_readers[q], std::memory_order_relaxed);
  std::vector<char> moved_in_task(tasks, 0);
  auto task_done = [&](std::size_t task) {
    bool moved = false;
    const auto [first, end] = nl.task_blocks(task);
    for (std::size_t b = first; b < end; ++b)
      if (!nl.block_shared[b]) moved |= block(b, false);
    // acq_rel: the task finishing a shared block sees what every other reader wrote.
    for (std::size_t m = nl.task_shared_start[task]; m < nl.task_shared_start[task + 1]; ++m) {
      const auto q = static_cast<std::size_t>(nl.task_shared[m]);
      if (readers_left[q].fetch_sub(1, std::memory_order_acq_rel) == 1) moved |= block(nl.shared_blocks[q], true);
    }
    moved_in_task[task] = moved;
  };
  // The contact forces kept for output are those of a run's last step: within a run
  // no one reads them.
  const bool record_forces = !integrate;
  pairs_.compute(neighbors_, store_, domain_.minimum_image(), pair_settings_, update_history, record_forces,
                 scheduler_, task_done);
  check_overlaps();
  if (integrate) translate_walls();
  return std::any_of(moved_in_task.begin(), moved_in_task.end(), [](char c) { return c != 0; });
}

bool Simulation::kick_and_drift(std::size_t begin, std::size_t end) {
  kick(store_, kick_v_.data(), kick_w_.data(), begin, end);
  return drift_and_check(begin, end);
}

bool Simulation::drift_and_check(std::size_t begin, std::size_t end) {
  const double step = drift(store_, settings_.timestep, begin, end);
  return neighbors_.moved_in_block(store_, begin, end, step);
}

void Simulation::translate_walls() {
  for (Wall& w : walls_)
    if (w.translates) w.origin = w.origin + settings_.timestep * w.velocity;
}

bool Simulation::initial_integrate() {
  std::vector<char> moved((store_.size() + particle_chunk - 1) / particle_chunk, 0);
  scheduler_.for_chunks(store_.size(), particle_chunk, [&](std::size_t chunk_begin, std::size_t chunk_end) {
    bool any = false;
    for (std::size_t begin = chunk_begin; begin < chunk_end; begin += l1_block)
      any |= kick_and_drift(begin, std::min(chunk_end, begin + l1_block));
    moved[chunk_begin / particle_chunk] = any;
  });
  translate_walls();
  return std::any_of(moved.begin(), moved.end(), [](char c) { return c != 0; });
}

void Simulation::run(int64_t steps) {
  setup();
  // Within a run, a step's last pass also does the next step's first (compute_forces
  // with then_integrate); the last step of the run ends at the step boundary.
  bool integrated = false, moved = false;
  for (int64_t s = 0; s < steps; ++s) {
    if (!integrated) moved = initial_integrate();
    if (moved) {
      const bool reorder = settings_.reorder_every > 0 &&
                           neighbors_.builds() % static_cast<std::size_t>(settings_.reorder_every) == 0;
      rebuild(reorder);
    }
    integrated = s + 1 < steps;
    moved = compute_forces(true, true, integrated);
    ++step_;
    time_ += settings_.timestep;
    if (settings_.health_check_every > 0 && step_ % settings_.health_check_every == 0) check_health("step");
  }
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
  const auto a = static_cast<std::size_t>(neighbors_.i[k]);
  const auto b = static_cast<std::size_t>(neighbors_.j[k]);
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
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.touching(k)) continue;
    const auto a = static_cast<std::size_t>(neighbors_.i[k]);
    const auto b = static_cast<std::size_t>(neighbors_.j[k]);
    out.push_back({store_.id[a], store_.id[b], pairs_.force(k),
                   domain_.minimum_image(store_.position(a), store_.position(b))});
  }
  return out;
}

std::vector<WallContactRecord> Simulation::wall_contact_records() const {
  std::vector<WallContactRecord> out;
  const auto& states = wall_contacts_.states();
  for (std::size_t n = 0; n < store_.size(); ++n)
    for (std::size_t w = 0; w < states.size(); ++w)
      if (states[w].touching[n])
        out.push_back({store_.id[n], static_cast<int>(w), {states[w].fx[n], states[w].fy[n], states[w].fz[n]},
                       {states[w].px[n], states[w].py[n], states[w].pz[n]}});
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
constexpr uint32_t checkpoint_version = 1;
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
  if (set_up_ || store_.size() != 0)
    throw SimulationError(path + ": load a checkpoint into a fresh simulation without particles");
  BinaryReader r(path);
  uint64_t magic = 0;
  uint32_t version = 0;
  r.value(magic), r.value(version);
  if (magic != checkpoint_magic) throw SimulationError(path + ": not a dilatant checkpoint");
  if (version != checkpoint_version)
    throw SimulationError(path + ": checkpoint version " + std::to_string(version) + ", this build reads " +
                          std::to_string(checkpoint_version));
  r.value(step_), r.value(time_);
  uint64_t walls = 0;
  r.value(walls);
  if (walls != walls_.size())
    throw SimulationError(path + ": checkpoint has " + std::to_string(walls) + " walls, this run " +
                          std::to_string(walls_.size()));
  for (Wall& wall : walls_) r.value(wall.origin);
  store_.load(r);
  neighbors_.load(r);
  pairs_.load(r);
  wall_contacts_.resize(walls_.size(), store_.size());
  wall_contacts_.load(r);
  update_index_of_id();
  update_kick_factors();
  set_up_ = true;
}

}  // namespace dilatant
