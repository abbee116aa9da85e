// The GGX albedo tables every render uses are committed (render/specular_albedo_table.inc)
// rather than integrated at start-up: they must be bit for bit what the integration gives.
// With FLYPATH_WRITE_ALBEDO_TABLE=FILE the test writes the integrated tables' source to FILE
// (how the committed file is regenerated after a change to the integration).

#include "render/specular_albedo.h"

#include <cstdlib>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace flypath::render {
namespace {

TEST(SpecularAlbedoTable, CommittedTablesAreTheIntegratedOnesBitForBit) {
  const SpecularAlbedo integrated = SpecularAlbedo::integrated();
  if (const char* file = std::getenv("FLYPATH_WRITE_ALBEDO_TABLE")) {
    std::ofstream(file) << integrated.tableSource();
    GTEST_SKIP() << "wrote the integrated tables to " << file << "; rebuild and run again";
  }
  // Hexadecimal floats: equal texts are equal bits.
  EXPECT_EQ(SpecularAlbedo::instance().tableSource(), integrated.tableSource());
}

TEST(SpecularAlbedoTable, LooksUpTheCommittedNodes) {
  const SpecularAlbedo& tables = SpecularAlbedo::instance();
  const SpecularAlbedo integrated = SpecularAlbedo::integrated();
  // At a node (mu = (i + 0.5) / 32, roughness j / 32) the lookup is the node itself.
  for (int j : {0, 7, 16, 32})
    for (int i : {0, 13, 31}) {
      const SpecularAlbedo::Row row = SpecularAlbedo::row(float(j) / 32.0f);
      const float mu = (float(i) + 0.5f) / 32.0f;
      const SpecularAlbedo::Terms a = tables.directional(row, mu);
      const SpecularAlbedo::Terms b = integrated.directional(row, mu);
      EXPECT_EQ(a.a, b.a) << i << " " << j;
      EXPECT_EQ(a.b, b.b) << i << " " << j;
      // A white mirror-ish lobe reflects at most everything, and something.
      EXPECT_GT(a.a + a.b, 0.0f);
      EXPECT_LE(a.a + a.b, 1.0f + 1e-6f);
    }
}

}  // namespace
}  // namespace flypath::render
