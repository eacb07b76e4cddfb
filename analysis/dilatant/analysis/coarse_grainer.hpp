#pragma once
// Evaluates the linear coarse-grained fields of one frame at probe points.
#include <Eigen/Core>
#include <vector>

#include "dilatant/analysis/cell_list.hpp"
#include "dilatant/analysis/cg_frame.hpp"
#include "dilatant/analysis/lucy_kernel.hpp"
#include "dilatant/analysis/point_fields.hpp"

namespace dilatant::analysis {

enum class ContactWeight {
  line_integral,  // psi = exact integral of W along the branch (default; momentum balance exact)
  contact_point,  // psi = W at the contact point (cheaper, balance only approximate)
};

class CoarseGrainer {
 public:
  // Keeps references to `frame`; it must outlive the CoarseGrainer.
  CoarseGrainer(const CgFrame& frame, double cutoff, ContactWeight weight = ContactWeight::line_integral);

  PointFields at(const Eigen::Vector3d& probe) const;

  // All probes, TBB-parallel; each probe sums in a fixed order, so the result does not
  // depend on the number of threads.
  std::vector<PointFields> at(const std::vector<Eigen::Vector3d>& probes) const;

  const LucyKernel& kernel() const { return kernel_; }

 private:
  void add_segments(const CgSegments& segments, const CellList& cells, const Eigen::Vector3d& probe,
                    Eigen::Matrix3d& stress) const;

  const CgFrame& frame_;
  LucyKernel kernel_;
  ContactWeight weight_;
  CellList particle_cells_;
  CellList contact_cells_;
  CellList wall_cells_;
};

}  // namespace dilatant::analysis
