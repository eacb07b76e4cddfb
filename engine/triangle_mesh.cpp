#include "dilatant/engine/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "dilatant/common/constants.hpp"

namespace dilatant {

std::vector<Wall> triangle_mesh(const std::vector<std::array<Vec3d, 3>>& triangles, int mesh, int material,
                                double coplanar_degrees) {
  if (mesh < 0) throw std::invalid_argument("triangle_mesh: the mesh tag must be >= 0");
  std::vector<Wall> walls;
  walls.reserve(triangles.size());
  for (const auto& t : triangles) {
    walls.push_back(Wall::triangle(t[0], t[1], t[2], material));
    walls.back().mesh = mesh;
  }

  // Vertex ids by exact coordinates.
  std::map<std::tuple<double, double, double>, int> vertex_id;
  std::vector<std::array<int, 3>> corner(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3d& v = triangles[t][static_cast<std::size_t>(k)];
      const auto key = std::make_tuple(v.x, v.y, v.z);
      const auto it = vertex_id.emplace(key, static_cast<int>(vertex_id.size())).first;
      corner[t][static_cast<std::size_t>(k)] = it->second;
    }

  // Edges: (lower vertex, higher vertex) -> the (triangle, local edge) that have it, by triangle.
  std::map<std::pair<int, int>, std::vector<std::pair<std::size_t, int>>> edges;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = corner[t][static_cast<std::size_t>(k)], b = corner[t][static_cast<std::size_t>((k + 1) % 3)];
      edges[{std::min(a, b), std::max(a, b)}].push_back({t, k});
    }
  const double cos_coplanar = std::cos(coplanar_degrees * pi / 180.0);
  std::vector<bool> vertex_has_feature_edge(vertex_id.size(), false);
  for (const auto& [key, users] : edges) {
    const bool flat = users.size() == 2 &&
                      std::fabs(dot(walls[users[0].first].normal, walls[users[1].first].normal)) >= cos_coplanar;
    for (std::size_t u = 0; u < users.size(); ++u)
      if (flat || u > 0) walls[users[u].first].inactive |= 1u << users[u].second;
    if (!flat) vertex_has_feature_edge[static_cast<std::size_t>(key.first)] =
                   vertex_has_feature_edge[static_cast<std::size_t>(key.second)] = true;
  }

  // Corners: contacts in the first triangle only, none inside a flat region (every
  // edge at the vertex shared by two coplanar triangles).
  std::vector<bool> vertex_claimed(vertex_id.size(), false);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(corner[t][static_cast<std::size_t>(k)]);
      if (vertex_claimed[v] || !vertex_has_feature_edge[v]) walls[t].inactive |= 1u << (3 + k);
      vertex_claimed[v] = true;
    }
  return walls;
}

}  // namespace dilatant
