// The authored paths end to end: the bundled waypoint and orbit paths check and sample, the
// CSV and JSON agree on the new fields, and `sample --curve` writes path YAML that samples the
// very same frames (byte for byte) for every kind of curve.

#include <nlohmann/json.hpp>

#include "cli_test_support.h"

namespace flypath::testing {
namespace {

const char* const kKinds[][2] = {
    {"timed", R"(fps: 24
curve: {type: interpolate, points: [[0,0,2], [10,0,3], [10,10,4], [0,10,5]], times: [0, 1.5, 4, 6],
        tangents: {0: [5, 0, 0]}}
camera: {fov: [{time: 0, value: 50}, {time: 3, value: 30, ease: in_out}], roll: 5}
)"},
    {"loop", R"(fps: 24
duration: 3
curve: {type: interpolate, closed: true, points: [[0,0,2], [10,0,3], [10,10,6], [0,10,5]]}
)"},
    {"timed_loop", R"(fps: 10
curve: {type: interpolate, closed: true, points: [[0,0,2], [10,0,3], [10,10,6]], times: [0, 1, 2, 4]}
timing: parameter
)"},
    {"orbit_target", R"(fps: 24
duration: 2
curve: {type: orbit, center: [0, 0, 3], radius: 6, turns: 1}
camera: {look: {curve: {type: interpolate, points: [[0,0,0], [1,1,1], [0,2,0]], times: [0, 1, 2]}}}
)"},
    {"bezier_eased", R"(fps: 30
frames: 31
curve: {type: bezier, points: [[0,0,0], [3,4,0], [6,0,1]]}
easing: in_out
camera: {look: {at: [3, 10, 0]}}
)"},
};

TEST_F(FlypathCli, SampleCurveWritesPathYamlThatSamplesTheSameFrames) {
  for (const auto& [name, yaml] : kKinds) {
    const fs::path original = work_ / (std::string(name) + ".yaml");
    const fs::path explicitFile = work_ / (std::string(name) + "-explicit.yaml");
    writeFile(original, yaml);
    const RunResult curve =
        run({"sample", original.string(), "--curve", "-o", explicitFile.string()});
    ASSERT_EQ(curve.status, 0) << name << describe(curve);
    const std::string text = readFile(explicitFile);
    EXPECT_NE(text.find("knots: ["), std::string::npos) << text;
    EXPECT_EQ(text.find("type: interpolate"), std::string::npos) << text;
    EXPECT_EQ(text.find("type: orbit"), std::string::npos) << text;
    const RunResult a = run({"sample", original.string()});
    const RunResult b = run({"sample", explicitFile.string()});
    ASSERT_EQ(a.status, 0) << describe(a);
    ASSERT_EQ(b.status, 0) << name << "\n" << text << describe(b);
    // The same curve, knots and timing: the same frames. Byte for byte where the curve was a
    // B-spline already; a Bezier curve evaluated as a B-spline differs in the last bits.
    if (std::string(name) != "bezier_eased") {
      EXPECT_EQ(a.out, b.out) << name << "\n" << text;
    }
    const std::vector<std::string> rowsA = lines(a.out), rowsB = lines(b.out);
    ASSERT_EQ(rowsA.size(), rowsB.size()) << name;
    for (size_t j = 1; j < rowsA.size(); ++j) {
      const std::vector<std::string> fa = split(rowsA[j], ','), fb = split(rowsB[j], ',');
      ASSERT_EQ(fa.size(), fb.size());
      for (size_t c = 0; c < fa.size(); ++c)
        EXPECT_NEAR(parseNumber(fa[c]), parseNumber(fb[c]),
                    1e-12 * (1 + std::abs(parseNumber(fa[c]))))
            << name << " row " << j << " column " << c;
    }
  }
}

TEST_F(FlypathCli, BundledWaypointAndOrbitPathsCheckAndCarryFovAndTargets) {
  for (const char* file : {"waypoints.yaml", "orbit_keys.yaml"}) {
    const RunResult check = run({"check", examplePath(file)});
    ASSERT_EQ(check.status, 0) << describe(check);
    EXPECT_EQ(check.err, "") << file;  // no warnings: nothing reached, no fallbacks
    const RunResult json = run({"sample", examplePath(file), "--format", "json"});
    ASSERT_EQ(json.status, 0) << describe(json);
    const nlohmann::json doc = nlohmann::json::parse(json.out);
    const RunResult csv = run({"sample", examplePath(file)});
    const std::vector<std::string> rows = lines(csv.out);
    ASSERT_EQ(rows.size(), doc["frames"].size() + 1);
    for (size_t j = 0; j < doc["frames"].size(); ++j) {
      const nlohmann::json& frame = doc["frames"][j];
      const std::vector<std::string> fields = split(rows[j + 1], ',');
      EXPECT_EQ(frame["fov"].get<double>(), parseNumber(fields[14])) << file << " frame " << j;
      // The gaze is the unit vector toward the target, to rounding.
      const double dx = frame["tx"].get<double>() - frame["x"].get<double>();
      const double dy = frame["ty"].get<double>() - frame["y"].get<double>();
      const double dz = frame["tz"].get<double>() - frame["z"].get<double>();
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      EXPECT_NEAR(frame["gx"].get<double>(), dx / d, 1e-12) << file << " frame " << j;
      EXPECT_NEAR(frame["gy"].get<double>(), dy / d, 1e-12) << file << " frame " << j;
      EXPECT_NEAR(frame["gz"].get<double>(), dz / d, 1e-12) << file << " frame " << j;
    }
    EXPECT_GT(doc["summary"]["fov_max"].get<double>(), doc["summary"]["fov_min"].get<double>());
  }
  const nlohmann::json orbit = nlohmann::json::parse(
      run({"sample", examplePath("orbit_keys.yaml"), "--format", "json"}).out);
  EXPECT_EQ(orbit["summary"]["closed"], true);
  EXPECT_EQ(orbit["summary"]["frame_count"], 192);  // 8 s at 24 fps, frame 192 = frame 0
}

}  // namespace
}  // namespace flypath::testing
