#include "dilatant/analysis/cg_frame.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dilatant/analysis/periodic_box.hpp"
#include "dilatant/common/constants.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::analysis {

namespace {

Eigen::Vector3d vec(const io::Vec3& v) { return {v[0], v[1], v[2]}; }

// id -> index, dense table when ids are compact (the usual case), hash map otherwise.
class IdLookup {
 public:
  explicit IdLookup(const std::vector<std::int64_t>& ids) {
    const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
    if (ids.empty()) return;
    offset_ = *lo;
    if (*hi - *lo < static_cast<std::int64_t>(4 * ids.size() + 16)) {
      dense_.assign(static_cast<std::size_t>(*hi - *lo + 1), -1);
      for (std::size_t i = 0; i < ids.size(); ++i) dense_[static_cast<std::size_t>(ids[i] - offset_)] = static_cast<long>(i);
    } else {
      for (std::size_t i = 0; i < ids.size(); ++i) sparse_.emplace(ids[i], static_cast<long>(i));
    }
  }
  std::size_t index_of(std::int64_t id, std::int64_t step) const {
    long found = -1;
    if (!dense_.empty()) {
      const std::int64_t k = id - offset_;
      if (k >= 0 && k < static_cast<std::int64_t>(dense_.size())) found = dense_[static_cast<std::size_t>(k)];
    } else if (const auto it = sparse_.find(id); it != sparse_.end()) {
      found = it->second;
    }
    if (found < 0) {
      throw std::runtime_error("frame at step " + std::to_string(step) + ": contact names unknown particle id " +
                               std::to_string(id));
    }
    return static_cast<std::size_t>(found);
  }

 private:
  std::int64_t offset_ = 0;
  std::vector<long> dense_;
  std::unordered_map<std::int64_t, long> sparse_;
};

void add_segment(CgSegments& s, const Eigen::Vector3d& start, const Eigen::Vector3d& branch,
                 const Eigen::Vector3d& force, const Eigen::Vector3d& contact_point, const PeriodicBox& box) {
  s.midpoint.push_back(box.wrap(start - 0.5 * branch));
  s.branch.push_back(branch);
  s.force.push_back(force);
  s.contact_point.push_back(box.wrap(contact_point));
  s.max_half_length = std::max(s.max_half_length, 0.5 * branch.norm());
}

}  // namespace

CgFrame make_cg_frame(const io::Frame& f, const io::Domain& domain) {
  CgFrame cg;
  cg.box = PeriodicBox::from_domain(domain);
  cg.time = f.time;
  const std::size_t n = f.id.size();
  if (f.velocity.size() != n) throw std::runtime_error("coarse graining needs particle velocities");
  CgParticles& p = cg.particles;
  for (std::size_t i = 0; i < n; ++i) {
    p.position.push_back(vec(f.position[i]));
    p.velocity.push_back(vec(f.velocity[i]));
    p.mass.push_back(f.mass[i]);
    const double r = f.radius[i];
    p.volume.push_back(4.0 / 3.0 * pi * r * r * r);
    p.diameter.push_back(2.0 * r);
    if (f.group[i] == io::group_free) cg.max_radius = std::max(cg.max_radius, r);
  }
  const IdLookup lookup(f.id);
  for (std::size_t c = 0; c < f.contact_ids.size(); ++c) {
    const std::size_t i = lookup.index_of(f.contact_ids[c][0], f.step);
    const std::size_t j = lookup.index_of(f.contact_ids[c][1], f.step);
    const Eigen::Vector3d b = vec(f.contact_branch[c]);
    // Contact point on the branch: r_i - overlap/2 from the centre of i.
    const double distance = b.norm();
    const double overlap = f.radius[i] + f.radius[j] - distance;
    const double from_i = distance > 0.0 ? (f.radius[i] - 0.5 * overlap) / distance : 0.5;
    add_segment(cg.contacts, p.position[i], b, vec(f.contact_force[c]), p.position[i] - from_i * b, cg.box);
  }
  for (std::size_t k = 0; k < f.wall_contact_id.size(); ++k) {
    const std::size_t i = lookup.index_of(f.wall_contact_id[k], f.step);
    const Eigen::Vector3d point = vec(f.wall_contact_point[k]);
    const Eigen::Vector3d a = cg.box.minimum_image(p.position[i] - point);
    add_segment(cg.wall_contacts, p.position[i], a, vec(f.wall_contact_force[k]), point, cg.box);
  }
  return cg;
}

}  // namespace dilatant::analysis
