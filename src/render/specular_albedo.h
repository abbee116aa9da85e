#pragma once

// The directional albedo of the GGX specular lobe, E(mu, alpha, f0) = the fraction of light
// arriving from a direction with cos(theta) = mu that the lobe reflects (single scattering).
// Schlick's Fresnel is affine in f0, so E = f0 A(mu, r) + B(mu, r) with two tables over mu and
// the roughness r (the split of Karis, "Real Shading in Unreal Engine 4", 2013). The BSDF
// uses them to give the diffuse base exactly the energy the specular lobe leaves (Kelemen and
// Szirmay-Kalos 2001) and to restore the energy a rough metal loses to multiple scattering
// (Kulla and Conty, "Revisiting Physically Based Shading at Imageworks", 2017).

#include <algorithm>
#include <array>
#include <string>

namespace flypath::render {

class SpecularAlbedo {
 public:
  static constexpr int kMuCount = 32;         // mu nodes at (i + 0.5) / kMuCount
  static constexpr int kRoughnessCount = 33;  // roughness nodes at j / (kRoughnessCount - 1)

  struct Terms {
    float a = 0.0f;  // E = f0 * a + b
    float b = 0.0f;
  };

  // The tables, as committed in specular_albedo_table.inc: integrated() computed them once and
  // for all, since its 1.1 million GGX samples cost 50-100 ms of every render's start-up, on
  // one thread. render_test's SpecularAlbedoTable tests prove the two bit for bit the same
  // (and rewrite the file when asked to).
  static const SpecularAlbedo& instance() {
    static const SpecularAlbedo tables = committed();  // thread-safe, single initialization
    return tables;
  }
  // The tables computed by stratified sampling of visible normals: 1024 samples per node, the
  // same in every process.
  static SpecularAlbedo integrated();
  // The C++ text of specular_albedo_table.inc holding these tables (hexadecimal floats: exact).
  std::string tableSource() const;

  // A row of the table at one roughness, for a material to keep.
  struct Row {
    int j0 = 0;
    float wj = 0.0f;  // weight of node j0 + 1
  };
  static Row row(float roughness);

  // E's terms at mu = cos(theta) in [0, 1] (bilinear, clamped at the ends). Inline: the BSDF
  // looks it up twice per light sample.
  Terms directional(const Row& row, float mu) const {
    const float x = std::clamp(mu * kMuCount - 0.5f, 0.0f, float(kMuCount - 1));
    const int i0 = std::min(int(x), kMuCount - 2);
    const float wi = x - float(i0);
    const Terms* r0 = &table_[row.j0 * kMuCount + i0];
    const Terms* r1 = r0 + kMuCount;
    const float w00 = (1.0f - row.wj) * (1.0f - wi), w01 = (1.0f - row.wj) * wi;
    const float w10 = row.wj * (1.0f - wi), w11 = row.wj * wi;
    return {w00 * r0[0].a + w01 * r0[1].a + w10 * r1[0].a + w11 * r1[1].a,
            w00 * r0[0].b + w01 * r0[1].b + w10 * r1[0].b + w11 * r1[1].b};
  }
  // The cosine-weighted hemispherical average 2 * integral of E(mu) mu dmu, of the same
  // interpolated table, so that diffuse and multiple-scattering lobes built from it conserve
  // energy exactly.
  Terms average(const Row& row) const;

 private:
  SpecularAlbedo() = default;
  static SpecularAlbedo committed();
  void computeTables();
  std::array<Terms, kMuCount * kRoughnessCount> table_{};  // [j * kMuCount + i]
  std::array<Terms, kRoughnessCount> average_{};
};

}  // namespace flypath::render
