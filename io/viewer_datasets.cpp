#include "viewer_datasets.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "dilatant/io/io_error.hpp"

namespace dilatant::io::detail {

namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

ViewerDatasets viewer_datasets(const Frame& f, const std::string& file) {
  ViewerDatasets v;
  const std::size_t n = f.id.size();
  v.point_rows.resize(n);
  std::vector<std::pair<std::int64_t, std::int64_t>> row_of_id(n);  // (id, row), sorted by id
  for (std::size_t r = 0; r < n; ++r) {
    v.point_rows[r] = static_cast<std::int64_t>(r);
    row_of_id[r] = {f.id[r], static_cast<std::int64_t>(r)};
  }
  std::sort(row_of_id.begin(), row_of_id.end());
  auto row = [&](std::int64_t id) {
    const auto it = std::lower_bound(row_of_id.begin(), row_of_id.end(), std::make_pair(id, std::int64_t{-1}));
    if (it == row_of_id.end() || it->first != id) {
      throw IoError(file + ": frame at step " + std::to_string(f.step) + ": contact names particle id " +
                    std::to_string(id) + ", which is not in the frame");
    }
    return it->second;
  };
  v.contact_rows.reserve(f.contact_ids.size());
  v.contact_normal_force.reserve(f.contact_ids.size());
  for (std::size_t k = 0; k < f.contact_ids.size(); ++k) {
    const std::int64_t i = row(f.contact_ids[k][0]), j = row(f.contact_ids[k][1]);
    const Vec3& b = f.contact_branch[k];
    const double length = std::sqrt(dot(b, b));
    // Centres a box length apart (a pair across a periodic boundary): a line between
    // them would cross the box, so the contact is drawn as a point at i.
    const Vec3& xi = f.position[static_cast<std::size_t>(i)];
    const Vec3& xj = f.position[static_cast<std::size_t>(j)];
    const Vec3 gap{xi[0] - xj[0] - b[0], xi[1] - xj[1] - b[1], xi[2] - xj[2] - b[2]};
    const bool across = std::sqrt(dot(gap, gap)) > 0.5 * length;
    v.contact_rows.push_back({i, across ? i : j});
    v.contact_normal_force.push_back(length > 0.0 ? dot(f.contact_force[k], b) / length : 0.0);
  }
  return v;
}

}  // namespace dilatant::io::detail
