#include "dilatant/scenarios/packing.hpp"

#include "dilatant/scenarios/stop_request.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "dilatant/engine/error.hpp"
#include "dilatant/scenarios/counter_rng.hpp"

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
    const double r = 0.5 * rng.uniform(counter++, spec.diameter_min, spec.diameter_max);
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

void settle(Simulation& sim, double g, double mean_diameter, double mean_mass, int64_t max_steps) {
  const double v_settled = 0.01 * std::sqrt(g * mean_diameter);
  const double n = static_cast<double>(sim.particles().size());
  constexpr int64_t chunk = 1000, min_steps = 20000;
  for (int64_t done = 0; done < max_steps; done += chunk) {
    sim.run(chunk);
    if (stop_signal_number() != 0) throw StopRequested("stopped while settling the packing; nothing was written");
    const double v_rms = std::sqrt(2 * sim.kinetic_energy() / (mean_mass * n));
    if (done + chunk > min_steps && v_rms < v_settled) return;
  }
}

double solid_volume(const std::vector<ParticleInit>& particles) {
  const double pi = 3.14159265358979323846;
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
