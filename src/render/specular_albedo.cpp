#include "render/specular_albedo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "render/ggx.h"

namespace flypath::render {

namespace {

#include "render/specular_albedo_table.inc"

constexpr int kStrata = 32;  // kStrata^2 samples per node

// A and B at one (mu, alpha) node: the mean of G2/G1 weighted by 1 - (1 - wo.h)^5 and by
// (1 - wo.h)^5 over visible normals, which is the estimator of E with f0 = 1 and f0 = 0 parts.
SpecularAlbedo::Terms integrate(float mu, float alpha) {
  const glm::vec3 wo(std::sqrt(std::max(0.0f, 1.0f - mu * mu)), 0.0f, mu);
  const float lambdaO = ggx::lambda(mu, alpha);
  double a = 0.0, b = 0.0;
  for (int s = 0; s < kStrata; ++s)
    for (int t = 0; t < kStrata; ++t) {
      const float u1 = (float(s) + 0.5f) / kStrata;
      const float u2 = (float(t) + 0.5f) / kStrata;
      const glm::vec3 h = ggx::sampleVisibleNormal(wo, alpha, u1, u2);
      const float cosD = glm::dot(wo, h);
      const glm::vec3 wi = 2.0f * cosD * h - wo;
      if (wi.z <= 0.0f) continue;  // reflected below the surface: lost
      const float weight = (1.0f + lambdaO) / (1.0f + lambdaO + ggx::lambda(wi.z, alpha));
      const float s5 = ggx::schlickWeight(cosD);
      a += double(weight) * (1.0 - s5);
      b += double(weight) * s5;
    }
  const double n = double(kStrata) * kStrata;
  return {float(a / n), float(b / n)};
}

}  // namespace

SpecularAlbedo SpecularAlbedo::committed() {
  SpecularAlbedo tables;
  static_assert(std::size(kCommittedTable) == kMuCount * kRoughnessCount);
  static_assert(std::size(kCommittedAverage) == kRoughnessCount);
  for (std::size_t k = 0; k < std::size(kCommittedTable); ++k)
    tables.table_[k] = {kCommittedTable[k][0], kCommittedTable[k][1]};
  for (std::size_t k = 0; k < std::size(kCommittedAverage); ++k)
    tables.average_[k] = {kCommittedAverage[k][0], kCommittedAverage[k][1]};
  return tables;
}

std::string SpecularAlbedo::tableSource() const {
  std::string text =
      "// The GGX albedo tables of render/specular_albedo.h, as SpecularAlbedo::integrated()\n"
      "// computes them. Generated: "
      "FLYPATH_WRITE_ALBEDO_TABLE=src/render/specular_albedo_table.inc\n"
      "// build/tests/render/render_test --gtest_filter='SpecularAlbedoTable.*'; do not edit.\n"
      "// {a, b} per node, E = f0 a + b; rows of constant roughness.\n"
      "constexpr float kCommittedTable[][2] = {\n";
  char line[96];
  for (const Terms& t : table_) {
    std::snprintf(line, sizeof line, "    {%a, %a},\n", double(t.a), double(t.b));
    text += line;
  }
  text +=
      "};\n// Their cosine-weighted averages, per roughness.\nconstexpr float "
      "kCommittedAverage[][2] = {\n";
  for (const Terms& t : average_) {
    std::snprintf(line, sizeof line, "    {%a, %a},\n", double(t.a), double(t.b));
    text += line;
  }
  return text + "};\n";
}

SpecularAlbedo SpecularAlbedo::integrated() {
  SpecularAlbedo tables;
  tables.computeTables();
  return tables;
}

void SpecularAlbedo::computeTables() {
  for (int j = 0; j < kRoughnessCount; ++j) {
    const float alpha = ggx::alphaFromRoughness(float(j) / float(kRoughnessCount - 1));
    for (int i = 0; i < kMuCount; ++i)
      table_[j * kMuCount + i] = integrate((float(i) + 0.5f) / kMuCount, alpha);
  }
  // The averages of the interpolated table (midpoint rule; the integrand is piecewise
  // quadratic in mu, so 512 points leave an error far below the table's own).
  constexpr int kSteps = 512;
  for (int j = 0; j < kRoughnessCount; ++j) {
    const Row row{std::min(j, kRoughnessCount - 2), j == kRoughnessCount - 1 ? 1.0f : 0.0f};
    double a = 0.0, b = 0.0;
    for (int k = 0; k < kSteps; ++k) {
      const float mu = (float(k) + 0.5f) / kSteps;
      const Terms e = directional(row, mu);
      a += 2.0 * double(e.a) * mu;
      b += 2.0 * double(e.b) * mu;
    }
    average_[j] = {float(a / kSteps), float(b / kSteps)};
  }
}

SpecularAlbedo::Row SpecularAlbedo::row(float roughness) {
  const float y = std::clamp(roughness, 0.0f, 1.0f) * float(kRoughnessCount - 1);
  const int j0 = std::min(int(y), kRoughnessCount - 2);
  return {j0, y - float(j0)};
}

SpecularAlbedo::Terms SpecularAlbedo::average(const Row& row) const {
  const Terms& e0 = average_[row.j0];
  const Terms& e1 = average_[row.j0 + 1];
  return {(1.0f - row.wj) * e0.a + row.wj * e1.a, (1.0f - row.wj) * e0.b + row.wj * e1.b};
}

}  // namespace flypath::render
