#include "geometry/mesh_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/geometric.hpp>

namespace flypath::geometry {

glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                  const glm::dvec3& c) {
  // Vertex region of a.
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  // Vertex region of b.
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  // Edge region of ab.
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    return den > 0.0 ? a + (d1 / den) * ab : a;
  }
  // Vertex region of c.
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  // Edge region of ac.
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    return den > 0.0 ? a + (d2 / den) * ac : a;
  }
  // Edge region of bc.
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0.0 ? b + ((d4 - d3) / den) * (c - b) : b;
  }
  // Face region (va + vb + vc > 0 here unless the triangle is degenerate).
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {
    // A degenerate triangle: the nearest of its three edges.
    const auto onSegment = [&](const glm::dvec3& s, const glm::dvec3& e) {
      const glm::dvec3 d = e - s;
      const double len2 = glm::dot(d, d);
      const double u = len2 > 0.0 ? std::clamp(glm::dot(p - s, d) / len2, 0.0, 1.0) : 0.0;
      return s + u * d;
    };
    glm::dvec3 best = onSegment(a, b);
    for (const glm::dvec3& q : {onSegment(b, c), onSegment(c, a)})
      if (glm::dot(q - p, q - p) < glm::dot(best - p, best - p)) best = q;
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  return a + v * ab + w * ac;
}

namespace {

double boxDistance2(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 d = glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0));
  return glm::dot(d, d);
}

}  // namespace

TriangleBvh::TriangleBvh(const TriangleMesh& mesh) : mesh_(mesh) {
  const unsigned n = static_cast<unsigned>(mesh.triangles.size());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  if (n == 0) return;
  std::vector<glm::dvec3> centroids(n);
  for (unsigned i = 0; i < n; ++i) {
    const glm::uvec3& t = mesh.triangles[i];
    centroids[i] = (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0;
  }
  nodes_.reserve(2 * (n / 2 + 1));
  nodes_.emplace_back();
  build(0, 0, n, centroids);
}

void TriangleBvh::build(unsigned node, unsigned begin, unsigned end,
                        std::vector<glm::dvec3>& centroids) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  glm::dvec3 clo = lo, chi = hi;
  for (unsigned i = begin; i < end; ++i) {
    const glm::uvec3& t = mesh_.triangles[order_[i]];
    for (int k = 0; k < 3; ++k) {
      lo = glm::min(lo, mesh_.positions[t[k]]);
      hi = glm::max(hi, mesh_.positions[t[k]]);
    }
    clo = glm::min(clo, centroids[order_[i]]);
    chi = glm::max(chi, centroids[order_[i]]);
  }
  nodes_[node].lo = lo;
  nodes_[node].hi = hi;
  if (end - begin <= 4) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  // Split at the median centroid along the axis where the centroids spread most.
  const glm::dvec3 spread = chi - clo;
  const int axis =
      spread.x >= spread.y && spread.x >= spread.z ? 0 : (spread.y >= spread.z ? 1 : 2);
  const unsigned mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](unsigned a, unsigned b) { return centroids[a][axis] < centroids[b][axis]; });
  const unsigned left = static_cast<unsigned>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node].first = left;
  nodes_[node].count = 0;
  build(left, begin, mid, centroids);
  build(left + 1, mid, end, centroids);
}

double TriangleBvh::distance(const glm::dvec3& p) const {
  double best2 = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best2;
  unsigned stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (boxDistance2(p, node.lo, node.hi) >= best2) continue;
    if (node.count > 0) {
      for (unsigned i = node.first; i < node.first + node.count; ++i) {
        const glm::uvec3& t = mesh_.triangles[order_[i]];
        const glm::dvec3 q = closestPointOnTriangle(p, mesh_.positions[t.x], mesh_.positions[t.y],
                                                    mesh_.positions[t.z]);
        best2 = std::min(best2, glm::dot(q - p, q - p));
      }
      continue;
    }
    // The nearer child is searched first (pushed last).
    const unsigned a = node.first, b = node.first + 1;
    const double da = boxDistance2(p, nodes_[a].lo, nodes_[a].hi);
    const double db = boxDistance2(p, nodes_[b].lo, nodes_[b].hi);
    if (da <= db) {
      if (db < best2) stack[top++] = b;
      if (da < best2) stack[top++] = a;
    } else {
      if (da < best2) stack[top++] = a;
      if (db < best2) stack[top++] = b;
    }
  }
  return std::sqrt(best2);
}

double oneSidedHausdorff(const TriangleMesh& from, const TriangleMesh& to) {
  if (from.triangles.empty()) return 0.0;
  const TriangleBvh bvh(to);
  double worst = 0.0;
  for (const glm::dvec3& p : from.positions) worst = std::max(worst, bvh.distance(p));
  for (const glm::uvec3& t : from.triangles) {
    const glm::dvec3 &a = from.positions[t.x], &b = from.positions[t.y], &c = from.positions[t.z];
    for (const glm::dvec3& p : {(a + b + c) / 3.0, 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)})
      worst = std::max(worst, bvh.distance(p));
  }
  return worst;
}

double hausdorffDistance(const TriangleMesh& a, const TriangleMesh& b) {
  return std::max(oneSidedHausdorff(a, b), oneSidedHausdorff(b, a));
}

}  // namespace flypath::geometry
