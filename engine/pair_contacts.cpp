#include "dilatant/engine/pair_contacts.hpp"

#include <algorithm>
#include <string>
#include <type_traits>

#include "dilatant/engine/contact_model.hpp"
#include "dilatant/engine/contact_sources.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/kernels/pair_kernel.hpp"

namespace dilatant {

CarriedHistories PairContacts::touching_histories(const NeighborList& nl, const ParticleStore& p, HistoryMode mode,
                                                  Scheduler& sched) const {
  const bool keep_separated = mode == HistoryMode::keep_until_rebuild;
  // Collected per chunk of slots in parallel.
  constexpr std::size_t chunk = 4096;
  CarriedHistories parts((size() + chunk - 1) / chunk);
  sched.for_chunks(size(), chunk, [&](std::size_t begin, std::size_t end) {
    std::vector<CarriedHistory>& out = parts[begin / chunk];
    for (std::size_t k = begin; k < end; ++k) {
      const bool sheared = shear_x_[k] != 0 || shear_y_[k] != 0 || shear_z_[k] != 0 ||
                           (two_sided_ && (shear_jx_[k] != 0 || shear_jy_[k] != 0 || shear_jz_[k] != 0));
      if (!touching(k) && !(keep_separated && sheared)) continue;
      const auto a = static_cast<std::size_t>(nl.i()[k]), b = static_cast<std::size_t>(nl.j()[k]);
      CarriedHistory h{p.id[a], p.id[b], shear(k), shear_j(k), {}};
      for (int q = 0; q < max_pair_constants; ++q) {
        const UninitializedVector<double>& c = constants_[static_cast<std::size_t>(q)];
        h.constants[q] = c.empty() ? 0.0 : c[k];  // a law uses the first constant_count
      }
      out.push_back(h);
    }
  });
  return parts;
}

namespace {

double effective_mass(const ParticleStore& p, std::size_t a, std::size_t b) {
  // A kinematic (wall) particle is infinitely heavy: m* is the free partner's mass.
  if (!p.is_free(a)) return p.mass[b];
  if (!p.is_free(b)) return p.mass[a];
  return p.mass[a] * p.mass[b] / (p.mass[a] + p.mass[b]);
}

constexpr std::size_t slot_chunk = 4096;

// Working space of one force task: the compacted contacts and their results. Reused
// by whichever thread runs the next task (its contents never outlive a task), so it
// stays in cache; the results do not depend on which thread ran what.
struct TaskScratch {
  AlignedVector<int32_t> slot, i, j, separated, started;
  AlignedVector<double> dx, dy, dz, rsq, ri, rj;
  // Where each contact's state is read (PairStateView::source, plain).
  AlignedVector<int32_t> source;
  AlignedVector<uint8_t> plain;
  // The task's particle sums, one 64-byte line per particle (force, torque, padding):
  // a contact's six additions to one particle touch one cache line, not six arrays.
  AlignedVector<double> sums;
  void reserve(std::size_t n, std::size_t particles) {
    if (slot.size() < n) {
      for (auto* v : {&slot, &i, &j, &separated, &started, &source}) v->resize(n);
      plain.resize(n / simd::width + 1);
      for (auto* v : {&dx, &dy, &dz, &rsq, &ri, &rj}) v->resize(n);
    }
    if (sums.size() < 8 * particles) sums.resize(8 * particles);
  }
};

static_assert(ParticleRows::position_stride == PairParticleView::position_stride &&
                  ParticleRows::motion_stride == PairParticleView::motion_stride,
              "the rows are laid out as the kernels read them");

PairParticleView particle_view(const ParticleStore& p, const ParticleRows& rows) {
  return {p.x.data(),  p.y.data(),  p.z.data(),  p.vx.data(),     p.vy.data(),      p.vz.data(),
          p.wx.data(), p.wy.data(), p.wz.data(), p.radius.data(), rows.positions(), rows.motions()};
}

// Makes v hold n elements whose values the caller overwrites. Growing reallocates to
// n plus an eighth without copying the old contents (resize alone would copy them
// and double the capacity); shrinking keeps the storage.
template <class V>
void size_for_slots(V& v, std::size_t n) {
  if (v.capacity() < n) {
    V fresh;
    fresh.reserve(n + n / 8);
    v.swap(fresh);
  }
  v.resize(n);
}

}  // namespace

void PairContacts::set_law_constants(std::size_t k, const NeighborList& nl, const ParticleStore& p,
                                     const ForceSettings& s) {
  const auto a = static_cast<std::size_t>(nl.i()[k]);
  const auto b = static_cast<std::size_t>(nl.j()[k]);
  const MaterialPair& m = materials_[static_cast<std::size_t>(p.material[a] * material_count_ + p.material[b])];
  const double reff = p.radius[a] * p.radius[b] / (p.radius[a] + p.radius[b]);
  with_contact_law(s.model, [&](auto law) {
    using Law = decltype(law);
    const auto c = Law::pair_constants(s.contact, m, reff, effective_mass(p, a, b));
    for (int q = 0; q < Law::constant_count; ++q) constants_[q][k] = c[static_cast<std::size_t>(q)];
  });
}

int PairContacts::size_state(std::size_t n, const ForceSettings& s) {
  table_begin_.clear(), table_count_.clear();  // a new list: the next pass reads the slots
  // Sized without copying or zeroing (the caller sets every slot).
  for (auto* v : {&shear_x_, &shear_y_, &shear_z_, &force_x_, &force_y_, &force_z_}) size_for_slots(*v, n);
  two_sided_ = s.two_sided_periodic_pairs;
  for (auto* v : {&shear_jx_, &shear_jy_, &shear_jz_}) size_for_slots(*v, two_sided_ ? n : 0);
  // One material: one friction for every pair, and no per-slot array to fill and read.
  size_for_slots(friction_, material_count_ > 1 ? n : 0);
  size_for_slots(j_side_, n);
  size_for_slots(flag_, n);
  const int constant_count = with_contact_law(s.model, [](auto law) { return static_cast<int>(decltype(law)::constant_count); });
  for (int c = 0; c < max_pair_constants; ++c) size_for_slots(constants_[c], c < constant_count ? n : 0);
  return constant_count;
}

void PairContacts::adopt_same_indices(const NeighborList& nl, const ParticleStore& p, const ParticleRows& rows,
                                      const MinimumImage& box,
                                      const ForceSettings& s, Scheduler& sched) {
  // The previous slots' state moves to previous_, whose storage (the list before's)
  // the new slots take.
  SlotHistories& before = previous_;
  for (int c = 0; c < max_pair_constants; ++c) before.constants[c].swap(constants_[c]);
  before.shear_x.swap(shear_x_), before.shear_y.swap(shear_y_), before.shear_z.swap(shear_z_);
  before.shear_jx.swap(shear_jx_), before.shear_jy.swap(shear_jy_), before.shear_jz.swap(shear_jz_);
  before.flag.swap(flag_);
  const int constant_count = size_state(nl.pair_count(), s);
  const PairParticleView pv = particle_view(p, rows);
  const bool keep_separated = s.contact.history == HistoryMode::keep_until_rebuild;
  const int32_t *i = nl.i(), *j = nl.j(), *previous_j = nl.previous_j();
  sched.for_chunks(nl.particle_count(), NeighborList::chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t a = begin; a < end; ++a) {
      std::size_t old = nl.previous_row_begin(a);
      const std::size_t old_end = nl.previous_row_end(a);
      const std::size_t row_end = nl.row_end(a);
      for (std::size_t k = nl.row_begin(a); k < row_end; ++k) {
        clear_slot(k, nl, p, constant_count);
        while (old < old_end && previous_j[old] < j[k]) ++old;
        if (old == old_end || previous_j[old] != j[k]) continue;  // a new pair
        // What touching_histories would carry, restored as adopt restores it.
        const bool carried =
            before.flag[old] != 0 ||
            (keep_separated && (before.shear_x[old] != 0 || before.shear_y[old] != 0 || before.shear_z[old] != 0 ||
                                (two_sided_ && (before.shear_jx[old] != 0 || before.shear_jy[old] != 0 || before.shear_jz[old] != 0))));
        if (!carried || (keep_separated && !detail::overlaps(pv, box, i, j, k))) continue;
        shear_x_[k] = before.shear_x[old], shear_y_[k] = before.shear_y[old], shear_z_[k] = before.shear_z[old];
        if (two_sided_) shear_jx_[k] = before.shear_jx[old], shear_jy_[k] = before.shear_jy[old], shear_jz_[k] = before.shear_jz[old];
        for (int q = 0; q < constant_count; ++q) constants_[q][k] = before.constants[q][old];
        flag_[k] = 1;
      }
    }
  });
}

void PairContacts::adopt(const NeighborList& nl, const ParticleStore& p, const ParticleRows& rows,
                         const MinimumImage& box,
                         const ForceSettings& s, const CarriedHistories& carried,
                         const IdIndex& index_of_id, Scheduler& sched) {
  const std::size_t n = nl.pair_count();
  const int constant_count = size_state(n, s);
  sched.for_chunks(n, slot_chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) clear_slot(k, nl, p, constant_count);
  });

  // Restore histories and touch flags. Each carried pair lands in its own slot.
  const int32_t *i = nl.i(), *j = nl.j();
  auto find_in_row = [&](std::size_t a, int32_t b) -> int64_t {
    const int32_t* last = j + nl.row_end(a);
    const int32_t* it = std::lower_bound(j + nl.row_begin(a), last, b);
    return (it != last && *it == b) ? static_cast<int64_t>(it - j) : -1;
  };
  const PairParticleView pv = particle_view(p, rows);
  const bool only_overlapping = s.contact.history == HistoryMode::keep_until_rebuild;
  sched.for_chunks(carried.size(), 1, [&](std::size_t part, std::size_t) {
    for (const CarriedHistory& h : carried[part]) {
      const auto a = static_cast<int32_t>(index_of_id.find(h.id_i));
      const auto b = static_cast<int32_t>(index_of_id.find(h.id_j));
      // The pair may now be stored the other way round: then i's side is the old j
      // side (for a pair within the box, -shear: the sign flips with i and j).
      const bool same_order = a < b;
      const int64_t k = same_order ? find_in_row(static_cast<std::size_t>(a), b) : find_in_row(static_cast<std::size_t>(b), a);
      if (k < 0) continue;  // cannot happen for a touching pair: it lies within the skin
      const auto kk = static_cast<std::size_t>(k);
      // The same overlap test as find_touching's.
      if (only_overlapping && !detail::overlaps(pv, box, i, j, kk)) continue;
      const Vec3d& si = same_order ? h.shear : h.shear_j;
      const Vec3d& sj = same_order ? h.shear_j : h.shear;
      shear_x_[kk] = si.x, shear_y_[kk] = si.y, shear_z_[kk] = si.z;
      if (two_sided_) shear_jx_[kk] = sj.x, shear_jy_[kk] = sj.y, shear_jz_[kk] = sj.z;
      for (int q = 0; q < constant_count; ++q) constants_[q][kk] = h.constants[q];
      flag_[kk] = 1;
    }
  });
}

void PairContacts::compute(const NeighborList& nl, const ForceTaskPlan& plan, ParticleStore& p,
                           const ParticleRows& rows, const MinimumImage& box, const ForceSettings& s, bool update_history, bool record_forces,
                           Scheduler& sched, const std::function<void(std::size_t task)>& task_done) {
  const PairParticleView pv = particle_view(p, rows);
  const bool zero_separated = s.contact.history == HistoryMode::zero_on_separation;
  const bool two_sided = two_sided_;
  const std::size_t tasks = plan.task_count();
  const int32_t *li = nl.i(), *lj = nl.j(), *column_of_slot = nl.column_of_slot();
  std::vector<int64_t> too_deep(tasks, -1);
  const int constant_count =
      with_contact_law(s.model, [](auto law) { return static_cast<int>(decltype(law)::constant_count); });

  // The previous pass's table, if it was made for this list and plan.
  bool have_table = table_begin_.size() == tasks;
  for (std::size_t t = 0; have_table && t < tasks; ++t) have_table = table_begin_[t] == nl.row_begin(plan.task_begin(t));
  const ContactTable& old = table_[current_];
  ContactTable& fresh = table_[1 - current_];
  const std::size_t table_size = nl.pair_count() + 8;  // + 8: whole batches may be read past a task's last
  size_for_slots(fresh.slot, table_size);
  for (auto& v : fresh.shear) size_for_slots(v, table_size);
  for (int q = 0; q < max_pair_constants; ++q) size_for_slots(fresh.constants[q], q < constant_count ? table_size : 0);
  std::vector<std::size_t> begin_of(tasks), count_of(tasks);

  TaskTimeLog* times = task_times_.get();
  if (times) times->begin_pass(tasks);
  with_contact_law(s.model, [&](auto law) {
    using Law = decltype(law);
    sched.for_tasks(tasks, [&](std::size_t task) {
      const TaskTimeLog::Clock::time_point started_at = times ? TaskTimeLog::Clock::now() : TaskTimeLog::Clock::time_point{};
      const std::size_t pa = plan.task_begin(task), pb = plan.task_end(task);
      const std::size_t sa = nl.row_begin(pa), sb = nl.row_begin(pb);
      thread_local TaskScratch w;
      w.reserve(sb - sa + 8, pb - pa);  // + 8: find_touching writes whole groups of 8
      const TouchingList t{w.slot.data(), w.i.data(),   w.j.data(),  w.dx.data(),
                           w.dy.data(),   w.dz.data(),  w.rsq.data(), w.ri.data(), w.rj.data()};
      std::size_t separated = 0, started = 0;
      const std::size_t count =
          s.use_simd ? find_touching<true>(pv, box, li, lj, sa, sb, flag_.data(), t, w.separated.data(), separated,
                                           w.started.data(), started)
                     : find_touching<false>(pv, box, li, lj, sa, sb, flag_.data(), t, w.separated.data(), separated,
                                            w.started.data(), started);
      for (std::size_t q = 0; q < started; ++q) set_law_constants(static_cast<std::size_t>(w.started[q]), nl, p, s);
      // A separated pair's history goes back to its slot: zero, or (LIGGGHTS's history
      // kept until the rebuild, or a pass that does not advance histories) as it was.
      const bool zero = zero_separated && update_history;
      auto to_slot = [&](std::size_t k, double hx, double hy, double hz) {
        shear_x_[k] = zero ? 0.0 : hx, shear_y_[k] = zero ? 0.0 : hy, shear_z_[k] = zero ? 0.0 : hz;
        if (zero && two_sided_) shear_jx_[k] = shear_jy_[k] = shear_jz_[k] = 0;
      };
      for (std::size_t q = 0; q < separated; ++q) {
        const auto k = static_cast<std::size_t>(w.separated[q]);
        j_side_[static_cast<std::size_t>(column_of_slot[k])] = JSide{};
        if (!have_table) to_slot(k, shear_x_[k], shear_y_[k], shear_z_[k]);  // the slot holds the latest
      }
      // Where this pass's contacts find their state: the previous table, where they
      // were touching then, else their slot (they start touching now, or there is no
      // table). Both tables are in slot order and differ by the started and the
      // separated contacts (about 1 % of them a step in the hopper), so the sources
      // are runs of consecutive entries between those events.
      const int32_t* old_slot = old.slot.data() + sa;
      const std::size_t old_count = have_table ? table_count_[task] : 0;
      std::copy(t.slot, t.slot + count, fresh.slot.data() + sa);
      int32_t* source = w.source.data();
      uint8_t* plain = w.plain.data();
      if (have_table) {
        contact_sources(old_slot, old_count, w.separated.data(), separated, w.started.data(), started, count,
                        source, plain, [&](std::size_t o) {
                          to_slot(static_cast<std::size_t>(old_slot[o]), old.shear[0][sa + o], old.shear[1][sa + o],
                                  old.shear[2][sa + o]);
                        });
      } else {
        std::fill(source, source + count, -1);
        std::fill(plain, plain + count / simd::width + 1, uint8_t{0});
      }
      begin_of[task] = sa, count_of[task] = count;

      PairStateView sv{};
      sv.shear_x = fresh.shear[0].data() + sa, sv.shear_y = fresh.shear[1].data() + sa,
      sv.shear_z = fresh.shear[2].data() + sa;
      sv.source = source, sv.plain = plain;
      sv.slot_shear_x = shear_x_.data(), sv.slot_shear_y = shear_y_.data(), sv.slot_shear_z = shear_z_.data();
      // Without a table no contact reads it: the slots stand in for its pointers.
      sv.previous_shear_x = have_table ? old.shear[0].data() + sa : shear_x_.data();
      sv.previous_shear_y = have_table ? old.shear[1].data() + sa : shear_y_.data();
      sv.previous_shear_z = have_table ? old.shear[2].data() + sa : shear_z_.data();
      for (int q = 0; q < constant_count; ++q) {
        sv.constants[q] = fresh.constants[q].data() + sa;
        sv.slot_constants[q] = constants_[q].data();
        sv.previous_constants[q] = have_table ? old.constants[q].data() + sa : constants_[q].data();
      }
      sv.friction = material_count_ > 1 ? friction_.data() : nullptr;
      sv.uniform_friction = materials_.empty() ? 0.0 : materials_.front().friction;
      // Null unless two-sided: then the kernel evaluates every pair once (pair_kernel.hpp).
      sv.shear_jx = two_sided_ ? shear_jx_.data() : nullptr;
      sv.shear_jy = two_sided_ ? shear_jy_.data() : nullptr;
      sv.shear_jz = two_sided_ ? shear_jz_.data() : nullptr;
      // Sums onto this task's particles, in contact (slot) order: i's own row comes
      // after the rows where it is j. A j beyond the task is left for add_remote_as_j.
      double* sum = w.sums.data();
      std::fill(sum, sum + 8 * (pb - pa), 0.0);
      // A block of contacts at a time, as a plain loop: a callback per contact, with
      // its forces passed through memory, was a call GCC would not inline well.
      using B = ContactForceBlock;
      auto evaluate = [&](auto record) {
        auto add = [&](std::size_t first, std::size_t n, const B& b) {
          for (std::size_t q = 0; q < n; ++q) {
            const std::size_t c = first + q;
            const auto k = static_cast<std::size_t>(t.slot[c]);
            const double fx = b.f[B::fx][q], fy = b.f[B::fy][q], fz = b.f[B::fz][q];
            if constexpr (decltype(record)::value) force_x_[k] = fx, force_y_[k] = fy, force_z_[k] = fz;
            double* si = sum + 8 * (static_cast<std::size_t>(t.i[c]) - pa);
            si[0] += fx, si[1] += fy, si[2] += fz;
            si[3] += b.f[B::tix][q], si[4] += b.f[B::tiy][q], si[5] += b.f[B::tiz][q];
            const auto j = static_cast<std::size_t>(t.j[c]);
            if (j < pb) {
              double* sj = sum + 8 * (j - pa);
              if (two_sided)
                sj[0] += b.f[B::fjx][q], sj[1] += b.f[B::fjy][q], sj[2] += b.f[B::fjz][q];
              else
                sj[0] -= fx, sj[1] -= fy, sj[2] -= fz;
              sj[3] += b.f[B::tjx][q], sj[4] += b.f[B::tjy][q], sj[5] += b.f[B::tjz][q];
            } else {
              const double jx = two_sided ? b.f[B::fjx][q] : -fx, jy = two_sided ? b.f[B::fjy][q] : -fy,
                           jz = two_sided ? b.f[B::fjz][q] : -fz;
              j_side_[static_cast<std::size_t>(column_of_slot[k])] = {{jx, jy, jz},
                                                                      {b.f[B::tjx][q], b.f[B::tjy][q], b.f[B::tjz][q]}};
            }
          }
        };
        const int64_t deep =
            s.use_simd ? touching_pair_forces<Law, true>(s.contact, pv, sv, box, t, count, add, s.timestep,
                                                         update_history, s.max_overlap_fraction)
                       : touching_pair_forces<Law, false>(s.contact, pv, sv, box, t, count, add, s.timestep,
                                                          update_history, s.max_overlap_fraction);
        if (deep >= 0) too_deep[task] = t.slot[deep];
      };
      // Recording each contact's force for output costs three stores per contact; such
      // a pass (a run's first and last) also leaves every history in its slot.
      if (record_forces) {
        evaluate(std::true_type{});
        histories_to_slots(fresh, sa, count);
      } else {
        evaluate(std::false_type{});
      }
      for (std::size_t n = pa; n < pb; ++n) {
        const double* sn = sum + 8 * (n - pa);
        p.fx[n] = sn[0], p.fy[n] = sn[1], p.fz[n] = sn[2], p.tx[n] = sn[3], p.ty[n] = sn[4], p.tz[n] = sn[5];
      }
      if (task_done) task_done(task);
      if (times) times->record(task, started_at);
    });
  });
  current_ = 1 - current_;
  table_begin_ = std::move(begin_of), table_count_ = std::move(count_of);
  too_deep_ = -1;
  for (int64_t k : too_deep)
    if (k >= 0) {
      too_deep_ = k;
      break;
    }
}

void PairContacts::histories_to_slots(const ContactTable& t, std::size_t begin, std::size_t count) {
  for (std::size_t c = begin; c < begin + count; ++c) {
    const auto k = static_cast<std::size_t>(t.slot[c]);
    shear_x_[k] = t.shear[0][c], shear_y_[k] = t.shear[1][c], shear_z_[k] = t.shear[2][c];
  }
}

void PairContacts::sync_histories(Scheduler& sched) {
  sched.for_chunks(table_begin_.size(), 1, [&](std::size_t task, std::size_t) {
    histories_to_slots(table_[current_], table_begin_[task], table_count_[task]);
  });
}

void PairContacts::save(BinaryWriter& w) const {
  for (const auto& c : constants_) w.array(c);
  w.array(friction_), w.array(shear_x_), w.array(shear_y_), w.array(shear_z_), w.array(flag_);
  w.array(shear_jx_), w.array(shear_jy_), w.array(shear_jz_);
}

void PairContacts::load(BinaryReader& r, std::size_t slots, const ForceSettings& s, uint32_t version) {
  for (auto& c : constants_) r.array(c);
  r.array(friction_), r.array(shear_x_), r.array(shear_y_), r.array(shear_z_), r.array(flag_);
  r.array(shear_jx_), r.array(shear_jy_), r.array(shear_jz_);
  bool consistent = true;
  if (version == 5) {  // then dropped: nothing reads them before the next step rewrites them
    UninitializedVector<double> stored_force[3];
    UninitializedVector<JSide> stored_j_side;
    for (auto& f : stored_force) r.array(f);
    r.array(stored_j_side);
    for (const auto& f : stored_force) consistent = consistent && f.size() == slots;
    consistent = consistent && stored_j_side.size() == slots;
  }
  force_x_.assign(slots, 0.0), force_y_.assign(slots, 0.0), force_z_.assign(slots, 0.0);
  j_side_.assign(slots, JSide{});
  // The sizes size_state gives these arrays for this run's settings.
  const int constant_count =
      with_contact_law(s.model, [](auto law) { return static_cast<int>(decltype(law)::constant_count); });
  const std::size_t j_slots = s.two_sided_periodic_pairs ? slots : 0;
  consistent = consistent && friction_.size() == (material_count_ > 1 ? slots : 0) && flag_.size() == slots;
  for (const auto* v : {&shear_x_, &shear_y_, &shear_z_})
    consistent = consistent && v->size() == slots;
  for (const auto* v : {&shear_jx_, &shear_jy_, &shear_jz_}) consistent = consistent && v->size() == j_slots;
  for (int c = 0; c < max_pair_constants; ++c)
    consistent = consistent && constants_[c].size() == (c < constant_count ? slots : 0);
  if (!consistent)
    throw SimulationError(r.source() + ": corrupt checkpoint (the pair state does not fit the neighbour list and "
                                       "this run's contact settings)");
  two_sided_ = s.two_sided_periodic_pairs;
  table_begin_.clear(), table_count_.clear();  // the next pass reads the slots
}

}  // namespace dilatant
