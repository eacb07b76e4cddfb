#include "dilatant/scenarios/floating_wall.hpp"

#include <algorithm>
#include <cstddef>
#include <memory>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/scenarios/run_state.hpp"

namespace dilatant {

namespace {

template <class ZOf, class IsWall, class IdOf>
WallLayers split(std::size_t n, ZOf z, IsWall is_wall, IdOf id) {
  double zmin = 1e308, zmax = -1e308;
  for (std::size_t i = 0; i < n; ++i) zmin = std::min(zmin, z(i)), zmax = std::max(zmax, z(i));
  const double mid = 0.5 * (zmin + zmax);
  WallLayers w;
  for (std::size_t i = 0; i < n; ++i)
    if (is_wall(i)) (z(i) < mid ? w.bottom : w.top).push_back(id(i));
  std::sort(w.bottom.begin(), w.bottom.end());
  std::sort(w.top.begin(), w.top.end());
  return w;
}

}  // namespace

WallLayers split_at_mid_plane(const ParticleStore& s) {
  return split(
      s.size(), [&](std::size_t i) { return s.z[i]; }, [&](std::size_t i) { return !s.is_free(i); },
      [&](std::size_t i) { return s.id[i]; });
}

WallLayers split_at_mid_plane(const std::vector<ParticleInit>& p) {
  return split(
      p.size(), [&](std::size_t i) { return p[i].position.z; }, [&](std::size_t i) { return p[i].group != Group::free; },
      [&](std::size_t i) { return p[i].id; });
}

WallSums sum_over(const Simulation& sim, const std::vector<int64_t>& ids) {
  WallSums w;
  const ParticleStore& s = sim.particles();
  for (int64_t id : ids) {
    const std::size_t i = sim.index_of(id);
    w.fx += s.fx[i], w.fz += s.fz[i], w.z += s.z[i];
  }
  return w;
}

void FloatingWall::control(Simulation& sim, double force_z) {
  const double damping = law_.damping_time > 0 ? w_ / law_.damping_time : 0.0;
  w_ += sim.settings().timestep * ((force_z - law_.pressure * law_.area) / law_.mass - damping);
  ParticleStore& s = sim.particles();
  for (int64_t id : ids_) {
    const std::size_t i = sim.index_of(id);
    s.vx[i] = law_.velocity_x;
    s.vy[i] = 0;
    s.vz[i] = w_;
  }
}

void WallStressSeries::add(const WallSums& top, const WallSums& bottom, double area) {
  top_pressure_ += top.fz / area;
  top_shear_ += -top.fx / area;
  bottom_pressure_ += -bottom.fz / area;
  bottom_shear_ += bottom.fx / area;
  ++samples_;
}

WallStressSeries::Means WallStressSeries::take() {
  const double n = static_cast<double>(samples_);
  const Means m{top_pressure_ / n, top_shear_ / n, bottom_pressure_ / n, bottom_shear_ / n};
  *this = WallStressSeries{};
  return m;
}

// The run state's keys are those of earlier checkpoints ("cell.sum.0" to "cell.sum.3",
// in the order of the series columns), so that stored runs continue.
void WallStressSeries::save(RunState& st) const {
  st.set("cell.sum.0", top_pressure_);
  st.set("cell.sum.1", top_shear_);
  st.set("cell.sum.2", bottom_pressure_);
  st.set("cell.sum.3", bottom_shear_);
  st.set_int("cell.samples", samples_);
}

void WallStressSeries::load(const RunState& st) {
  top_pressure_ = st.get("cell.sum.0");
  top_shear_ = st.get("cell.sum.1");
  bottom_pressure_ = st.get("cell.sum.2");
  bottom_shear_ = st.get("cell.sum.3");
  samples_ = st.get_int("cell.samples");
}

}  // namespace dilatant
