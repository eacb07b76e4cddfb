#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace dilatant {

class RunState;
class Simulation;
struct ParticleInit;
class ParticleStore;

/// The ids of the wall particles (kinematic) below and above the mid-plane between
/// the lowest and the highest particle centre, ascending.
struct WallLayers {
  std::vector<int64_t> bottom, top;
};
WallLayers split_at_mid_plane(const ParticleStore& store);
WallLayers split_at_mid_plane(const std::vector<ParticleInit>& particles);

/// Sums over one wall's particles, in id order (independent of the engine's ordering).
struct WallSums {
  double fx = 0, fz = 0, z = 0;
};
WallSums sum_over(const Simulation& sim, const std::vector<int64_t>& ids);

/// The top layer as one rigid body of mass M moving at (Vx, 0, w) under the pressure
/// Pw on the area A. After every step,
///   w += dt * ((F_z - Pw A) / M - w / tau)   (no damping term when tau = 0),
/// and w becomes the z velocity of every top-layer particle for the next step.
struct FloatingWallLaw {
  double pressure = 0;      // Pa
  double area = 0;          // m^2
  double mass = 0;          // kg
  double damping_time = 0;  // s; 0: undamped
  double velocity_x = 0;    // m/s
};

class FloatingWall {
 public:
  FloatingWall() = default;
  FloatingWall(std::vector<int64_t> ids, FloatingWallLaw law) : ids_(std::move(ids)), law_(law) {}

  /// One step of the law from the z force on the wall's particles, then their
  /// velocities set to (Vx, 0, w).
  void control(Simulation& sim, double force_z);
  double velocity_z() const { return w_; }
  void set_velocity_z(double w) { w_ = w; }
  const std::vector<int64_t>& ids() const { return ids_; }

 private:
  std::vector<int64_t> ids_;
  FloatingWallLaw law_;
  double w_ = 0;
};

/// The mean stresses the bed exerts on the walls since the last series row:
/// compression and the drag against each wall's motion positive.
class WallStressSeries {
 public:
  struct Means {
    double top_pressure, top_shear_stress, bottom_pressure, bottom_shear_stress;
  };
  void add(const WallSums& top, const WallSums& bottom, double area);
  bool empty() const { return samples_ == 0; }
  /// The means, and the sums cleared for the next row.
  Means take();
  void save(RunState& st) const;
  void load(const RunState& st);

 private:
  double top_pressure_ = 0, top_shear_ = 0, bottom_pressure_ = 0, bottom_shear_ = 0;
  int64_t samples_ = 0;
};

}  // namespace dilatant
