#include "dilatant/scenarios/packing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/counter_rng.hpp"
#include "dilatant/common/error.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/scenarios/stop_request.hpp"

namespace dilatant {

namespace {

// A hash grid of placed spheres for the overlap test.
class PlacementGrid {
 public:
  PlacementGrid(const Domain& d, double cell) : domain_(d), cell_(cell) {
    for (int a = 0; a < 3; ++a) dims_[a] = std::max<int64_t>(1, static_cast<int64_t>(std::floor(d.length(a) / cell)));
  }
  void add(const Vec3d& x, double r) {
    spheres_.push_back({x, r});
    cells_[key(index(x))].push_back(spheres_.size() - 1);
  }
  bool overlaps(const Vec3d& x, double r) const {
    const auto c = index(x);
    for (int64_t dz = -1; dz <= 1; ++dz)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dx = -1; dx <= 1; ++dx) {
          std::array<int64_t, 3> k{c[0] + dx, c[1] + dy, c[2] + dz};
          for (int a = 0; a < 3; ++a)
            if (domain_.periodic[a]) k[a] = (k[a] % dims_[a] + dims_[a]) % dims_[a];
          const auto it = cells_.find(key(k));
          if (it == cells_.end()) continue;
          for (std::size_t s : it->second) {
            const Vec3d d = domain_.minimum_image(x, spheres_[s].first);
            const double rr = r + spheres_[s].second;
            if (dot(d, d) < rr * rr) return true;
          }
        }
    return false;
  }

 private:
  std::array<int64_t, 3> index(const Vec3d& x) const {
    const double c[3] = {x.x, x.y, x.z};
    std::array<int64_t, 3> k{};
    for (int a = 0; a < 3; ++a) {
      k[a] = static_cast<int64_t>(std::floor((c[a] - domain_.lo_of(a)) / cell_));
      if (domain_.periodic[a]) k[a] = (k[a] % dims_[a] + dims_[a]) % dims_[a];
    }
    return k;
  }
  static int64_t key(const std::array<int64_t, 3>& k) { return (k[2] * 1000003 + k[1]) * 1000003 + k[0]; }

  const Domain& domain_;
  double cell_;
  std::array<int64_t, 3> dims_{};
  std::vector<std::pair<Vec3d, double>> spheres_;
  std::unordered_map<int64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

std::vector<ParticleInit> insert_random(const InsertionRegion& region, const Domain& domain,
                                        const InsertionSpec& spec, const std::vector<ParticleInit>& existing) {
  if (!(spec.diameter_min > 0) || spec.diameter_max < spec.diameter_min)
    throw SimulationError("insertion: need 0 < diameter_min <= diameter_max");
  double rmax = 0.5 * spec.diameter_max;
  for (const ParticleInit& p : existing) rmax = std::max(rmax, p.radius);
  PlacementGrid grid(domain, 2 * rmax);
  for (const ParticleInit& p : existing) grid.add(p.position, p.radius);

  const CounterRng rng(spec.seed, 0x1a5e47);
  std::vector<ParticleInit> out;
  out.reserve(spec.count);
  uint64_t counter = 0;
  for (std::size_t n = 0; n < spec.count; ++n) {
    const double r = 0.5 * diameter_at(rng.uniform(counter++), spec.diameter_min, spec.diameter_max, spec.distribution);
    // On a periodic axis the whole period is available; on a bounded one the sphere must fit.
    const double lo[3] = {region.lo.x, region.lo.y, region.lo.z}, hi[3] = {region.hi.x, region.hi.y, region.hi.z};
    double a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      const bool full_period = domain.periodic[k] && lo[k] <= domain.lo_of(k) && hi[k] >= domain.hi_of(k);
      a[k] = full_period ? lo[k] : lo[k] + r;
      b[k] = full_period ? hi[k] : hi[k] - r;
      if (b[k] < a[k]) throw SimulationError("insertion: region is thinner than a particle along an axis");
    }
    bool placed = false;
    for (std::size_t attempt = 0; attempt < spec.max_attempts_per_particle && !placed; ++attempt) {
      const Vec3d x{rng.uniform(counter++, a[0], b[0]), rng.uniform(counter++, a[1], b[1]),
                    rng.uniform(counter++, a[2], b[2])};
      if ((spec.accept && !spec.accept(x, r)) || grid.overlaps(x, r)) continue;
      grid.add(x, r);
      ParticleInit p;
      p.id = spec.first_id + static_cast<int64_t>(n);
      p.position = x;
      p.radius = r;
      p.material = spec.material;
      out.push_back(p);
      placed = true;
    }
    if (!placed) {
      const Vec3d l = region.hi - region.lo;
      std::ostringstream msg;
      msg << "insertion: could only place " << n << " of " << spec.count << " particles in a region of "
          << l.x * 1e3 << " x " << l.y * 1e3 << " x " << l.z * 1e3
          << " mm (random insertion jams near a volume fraction of 0.35): enlarge the region";
      throw SimulationError(msg.str());
    }
  }
  return out;
}

double rms_speed(const Simulation& sim, double mean_mass) {
  const ParticleStore& s = sim.particles();
  double sum = 0, n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.is_free(i)) sum += s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]), n += 1;
  return n > 0 ? std::sqrt(sum / (mean_mass * n)) : 0.0;
}

double settle(Simulation& sim, const SettleSpec& spec) {
  const double dt = sim.settings().timestep;
  const double target = spec.rest_fraction * std::sqrt(spec.gravity * spec.mean_diameter);
  const auto chunk = std::max<int64_t>(1, std::llround(spec.check_every / dt));
  const double t0 = sim.time();
  SettleStatus st;
  st.phase = spec.phase;
  st.max_time = spec.max_time;
  st.target = target;
  for (;;) {
    sim.run(chunk);
    if (stop_signal_number() != 0) throw StopRequested("stopped while settling the packing; nothing was written");
    st.time = sim.time() - t0;
    st.rms_speed = rms_speed(sim, spec.mean_mass);
    if (spec.report) spec.report(st);
    if (st.time >= spec.min_time && st.rms_speed < target) return st.time;
    if (st.time >= spec.max_time) {
      std::ostringstream msg;
      msg << spec.phase << ": the packing is not at rest after " << st.time << " s of simulated time (rms speed "
          << st.rms_speed << " m/s, settled below " << target << " m/s)";
      if (!spec.limit_key.empty()) msg << "; raise " << spec.limit_key << " = " << spec.max_time << " s to wait longer";
      throw SimulationError(msg.str());
    }
  }
}

void run_compaction(Simulation& sim, double duration, double mean_mass,
                    const std::function<void(const SettleStatus&)>& report) {
  const double dt = sim.settings().timestep;
  const auto steps = std::max<int64_t>(1, std::llround(duration / dt));
  const int64_t chunk = std::max<int64_t>(1, std::llround(2.5e-4 / dt));
  SettleStatus st;
  st.phase = "compacting";
  st.max_time = duration;
  for (int64_t done = 0; done < steps;) {
    const int64_t n = std::min(chunk, steps - done);
    sim.run(n);
    done += n;
    st.time = static_cast<double>(done) * dt;
    st.rms_speed = rms_speed(sim, mean_mass);
    if (report) report(st);
  }
  stop_free_particles(sim);
}

void stop_free_particles(Simulation& sim) {
  ParticleStore& s = sim.particles();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.is_free(i)) s.vx[i] = s.vy[i] = s.vz[i] = s.wx[i] = s.wy[i] = s.wz[i] = 0;
}

void set_compaction_velocities(std::vector<ParticleInit>& particles, double duration,
                               const std::function<Vec3d(const Vec3d&)>& target) {
  for (ParticleInit& p : particles) p.velocity = (1.0 / duration) * (target(p.position) - p.position);
}

double solid_volume(const std::vector<ParticleInit>& particles) {
  double v = 0;
  for (const ParticleInit& p : particles) v += 4.0 / 3.0 * pi * p.radius * p.radius * p.radius;
  return v;
}

std::vector<ParticleInit> snapshot(const Simulation& sim) {
  const ParticleStore& s = sim.particles();
  std::vector<ParticleInit> out(s.size());
  for (std::size_t n = 0; n < s.size(); ++n) {
    ParticleInit& p = out[n];
    p.id = s.id[n];
    p.position = s.position(n);
    p.velocity = s.velocity(n);
    p.angular_velocity = s.angular_velocity(n);
    p.radius = s.radius[n];
    p.material = s.material[n];
    p.group = s.group[n];
  }
  std::sort(out.begin(), out.end(), [](const ParticleInit& a, const ParticleInit& b) { return a.id < b.id; });
  return out;
}

}  // namespace dilatant
