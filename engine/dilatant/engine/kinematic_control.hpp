#pragma once
// A law for kinematic particles applied between steps, such as a wall floating
// under a set pressure: after each step's forces it reads those forces and sets the
// velocities of kinematic particles, which the next step's drift uses.
//
// Simulation::run(n, control) keeps its one pass per step: the force pass goes on
// into the next step for the free particles, and only the kinematic particles wait
// for the control before they drift. So a control reads forces and kinematic
// particles only, and changes only kinematic velocities; the bytes are those of n
// calls of run(1), each followed by the control.
namespace dilatant {

class Simulation;

class KinematicControl {
 public:
  virtual ~KinematicControl() = default;
  /// Called once per step, after its forces (sim.step() already counts the step).
  virtual void after_forces(Simulation& sim) = 0;
};

}  // namespace dilatant
