#pragma once
// A frame rearranged for coarse graining: particles, and every contact as a force on a
// segment (its branch), with the particle ids resolved. Built from io::Frame only.
#include <Eigen/Core>
#include <vector>

#include "dilatant/analysis/periodic_box.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::analysis {

struct CgParticles {
  std::vector<Eigen::Vector3d> position;
  std::vector<Eigen::Vector3d> velocity;
  std::vector<double> mass;
  std::vector<double> volume;    // 4/3 pi r^3
  std::vector<double> diameter;
};

// A contact force f acting along branch b: contributes f (x) b psi to the stress, with
// psi the kernel integrated over the segment from `start` to `start - b`.
struct CgSegments {
  std::vector<Eigen::Vector3d> midpoint;  // binned in the cell list
  std::vector<Eigen::Vector3d> branch;    // pair: x_i - x_j; wall: x_i - contact point
  std::vector<Eigen::Vector3d> force;     // on particle i
  std::vector<Eigen::Vector3d> contact_point;  // used by the contact-point approximation
  double max_half_length = 0.0;
};

struct CgFrame {
  PeriodicBox box;
  double time = 0.0;
  CgParticles particles;
  CgSegments contacts;
  CgSegments wall_contacts;
  double max_radius = 0.0;  // over free particles
};

// Throws std::runtime_error if a contact names an unknown particle id.
CgFrame make_cg_frame(const io::Frame& frame, const io::Domain& domain);

}  // namespace dilatant::analysis
