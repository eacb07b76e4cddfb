#include "dilatant/analysis/coarse_grainer.hpp"

#include <cstddef>
#include <cstdint>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "dilatant/analysis/periodic_box.hpp"

namespace dilatant::analysis {

CoarseGrainer::CoarseGrainer(const CgFrame& frame, double cutoff, ContactWeight weight)
    : frame_(frame),
      kernel_(cutoff),
      weight_(weight),
      particle_cells_(frame.particles.position, frame.box, cutoff),
      // A segment can reach the kernel when its midpoint is within c + half its length.
      contact_cells_(frame.contacts.midpoint, frame.box, cutoff + frame.contacts.max_half_length),
      wall_cells_(frame.wall_contacts.midpoint, frame.box, cutoff + frame.wall_contacts.max_half_length) {}

void CoarseGrainer::add_segments(const CgSegments& s, const CellList& cells, const Eigen::Vector3d& probe,
                                 Eigen::Matrix3d& stress) const {
  cells.for_each_near(probe, [&](std::uint32_t k, const Eigen::Vector3d& to_midpoint) {
    const Eigen::Vector3d& b = s.branch[k];
    double psi = 0.0;
    if (weight_ == ContactWeight::line_integral) {
      // Segment from x_i = midpoint + b/2 to x_j = midpoint - b/2, seen from the probe.
      psi = kernel_.line_integral(to_midpoint - 0.5 * b, b);
    } else {
      const Eigen::Vector3d to_contact = frame_.box.minimum_image(probe - s.contact_point[k]);
      psi = kernel_.weight(to_contact.squaredNorm());
    }
    if (psi != 0.0) stress.noalias() += psi * s.force[k] * b.transpose();
  });
}

PointFields CoarseGrainer::at(const Eigen::Vector3d& probe) const {
  PointFields f;
  const CgParticles& p = frame_.particles;
  particle_cells_.for_each_near(probe, [&](std::uint32_t i, const Eigen::Vector3d& u) {
    const double w = kernel_.weight(u.squaredNorm());
    const Eigen::Vector3d grad = kernel_.gradient(u);  // d W(r - x_i) / d r
    const double m = p.mass[i];
    const Eigen::Vector3d& v = p.velocity[i];
    f.phi += p.volume[i] * w;
    f.rho += m * w;
    f.momentum += (m * w) * v;
    f.grad_rho += m * grad;
    f.grad_momentum.noalias() += m * v * grad.transpose();
    f.momentum_flux.noalias() += (m * w) * v * v.transpose();
    f.weight += w;
    f.diameter_weight += p.diameter[i] * w;
    f.volume_diameter += p.volume[i] * p.diameter[i] * w;
  });
  add_segments(frame_.contacts, contact_cells_, probe, f.contact_stress);
  add_segments(frame_.wall_contacts, wall_cells_, probe, f.wall_stress);
  return f;
}

std::vector<PointFields> CoarseGrainer::at(const std::vector<Eigen::Vector3d>& probes) const {
  std::vector<PointFields> fields(probes.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, probes.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) fields[k] = at(probes[k]);
  });
  return fields;
}

}  // namespace dilatant::analysis
