#include "dilatant/scenarios/sheared_bed.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/scenarios/packing.hpp"

namespace dilatant {

ShearedBed settle_sheared_bed(const ShearedBedSpec& spec) {
  const bool explicit_range = spec.diameter_min > 0 && spec.diameter_max > 0;
  const double dmin = explicit_range ? spec.diameter_min : spec.mean_diameter * (1 - spec.diameter_spread);
  const double dmax = explicit_range ? spec.diameter_max : spec.mean_diameter * (1 + spec.diameter_spread);
  const double v_mean = pi / 6 * mean_diameter_cubed(dmin, dmax, spec.distribution);
  const double area = spec.length_x * spec.length_y;
  const double h_insert = static_cast<double>(spec.count) * v_mean / (spec.insert_fraction * area);

  Domain settle_box;
  settle_box.lo = {0, 0, -dmax};
  settle_box.hi = {spec.length_x, spec.length_y, h_insert + 2 * dmax};
  settle_box.periodic = {true, true, false};
  InsertionSpec ins;
  ins.count = spec.count;
  ins.diameter_min = dmin;
  ins.diameter_max = dmax;
  ins.distribution = spec.distribution;
  ins.seed = spec.seed;
  auto inserted = insert_random({{0, 0, 0}, {spec.length_x, spec.length_y, h_insert}}, settle_box, ins);
  // Instead of a free fall of the whole height (about 40 ms under 100 m/s^2 for the
  // default cell, and a hard landing), the loose packing is carried down to a
  // volume fraction of compaction_fraction in compaction_time and stopped there; then
  // gravity settles it.
  if (spec.compaction_time > 0) {
    const double ratio = spec.insert_fraction / spec.compaction_fraction;
    set_compaction_velocities(inserted, spec.compaction_time,
                              [ratio](const Vec3d& x) { return Vec3d{x.x, x.y, ratio * x.z}; });
  }

  SimulationSettings s;
  s.gravity = {0, 0, -spec.settle_gravity};
  s.timestep = spec.timestep;
  s.threads = spec.threads;
  Simulation sim(settle_box, {spec.material}, s);
  for (const ParticleInit& p : inserted) sim.add_particle(p);
  sim.add_wall(Wall::plane({0, 0, 0}, {0, 0, 1}));
  if (spec.compaction_time > 0) run_compaction(sim, spec.compaction_time, spec.material.density * v_mean, spec.report);
  SettleSpec settle_spec;
  settle_spec.gravity = spec.settle_gravity;
  settle_spec.mean_diameter = spec.mean_diameter;
  settle_spec.mean_mass = spec.material.density * v_mean;
  settle_spec.max_time = spec.settle_max_time;
  settle_spec.limit_key = spec.settle_limit_key;
  settle_spec.report = spec.report;
  settle(sim, settle_spec);

  ShearedBed bed;
  bed.particles = snapshot(sim);
  double z_top = 0;
  for (const ParticleInit& p : bed.particles) z_top = std::max(z_top, p.position.z);
  bed.domain.lo = {0, 0, -dmax};
  bed.domain.hi = {spec.length_x, spec.length_y, z_top + 2 * dmax};
  bed.domain.periodic = {true, true, false};
  return bed;
}

ShearedBed freeze_sheared_bed(const ShearedBed& settled, const ShearedBedSpec& spec) {
  ShearedBed bed = settled;
  double z_top = 0;
  for (const ParticleInit& p : bed.particles) z_top = std::max(z_top, p.position.z);
  const double layer = spec.wall_thickness * spec.mean_diameter;
  bed.bottom_z = layer;
  bed.top_z = z_top - layer;
  for (ParticleInit& p : bed.particles) {
    p.angular_velocity = {0, 0, 0};
    p.group = Group::free;
    if (p.position.z < bed.bottom_z) {
      p.group = Group::kinematic;
      p.velocity = {0, 0, 0};
    } else if (p.position.z > bed.top_z) {
      p.group = Group::kinematic;
      p.velocity = {spec.wall_velocity, 0, 0};
    } else if (spec.linear_profile) {
      p.velocity = {spec.wall_velocity * (p.position.z - bed.bottom_z) / (bed.top_z - bed.bottom_z), 0, 0};
    } else {
      p.velocity = {0, 0, 0};
    }
  }
  return bed;
}

ShearedBed build_sheared_bed(const ShearedBedSpec& spec) { return freeze_sheared_bed(settle_sheared_bed(spec), spec); }

ShearedBed tile_bed(const ShearedBed& bed, int nx, int ny) {
  ShearedBed out = bed;
  out.particles.clear();
  const double lx = bed.domain.length(0), ly = bed.domain.length(1);
  int64_t id_span = 0;
  for (const ParticleInit& p : bed.particles) id_span = std::max(id_span, p.id + 1);
  int64_t tile = 0;
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy, ++tile)
      for (ParticleInit p : bed.particles) {
        p.id += tile * id_span;
        p.position.x += ix * lx;
        p.position.y += iy * ly;
        out.particles.push_back(p);
      }
  out.domain.hi.x = bed.domain.lo.x + nx * lx;
  out.domain.hi.y = bed.domain.lo.y + ny * ly;
  return out;
}

}  // namespace dilatant
