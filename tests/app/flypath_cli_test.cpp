// End-to-end tests of the real `flypath` program (FLYPATH_BINARY): `sample` as CSV and JSON,
// to standard output and to files, `check`, exit statuses and messages for bad input, bad
// output folders and bad command lines. Every file is written under a fresh folder in the
// system's temporary directory, never into the source tree.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"

namespace {

using namespace flypath::testing;

// A path whose first three control points coincide: the velocity vanishes at frame 0.
const char* const kRestingStart = R"(fps: 10
frames: 11
timing: parameter
curve:
  type: bspline
  points: [[1, 1, 1], [1, 1, 1], [1, 1, 1], [5, 3, 2], [9, -2, 4]]
)";

// --- sample: CSV -------------------------------------------------------------------------

TEST_F(FlypathCli, SampleCsvHasTheExactHeaderAndOneParsableRowPerFrame) {
  const RunResult r = run({"sample", examplePath("flythrough.yaml")});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> rows = lines(r.out);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], kHeader);
  ASSERT_EQ(rows.size(), 1u + 145u);  // 6 s at 24 fps: frames 0 ... 144
  double previousS = -1.0;
  for (size_t j = 1; j < rows.size(); ++j) {
    const std::vector<std::string> fields = split(rows[j], ',');
    ASSERT_EQ(fields.size(), 15u) << rows[j];
    std::vector<double> v;
    for (const std::string& field : fields) {
      v.push_back(parseNumber(field));
      ASSERT_TRUE(std::isfinite(v.back())) << "field '" << field << "' of " << rows[j];
    }
    EXPECT_EQ(fields[0], std::to_string(j - 1));
    EXPECT_NEAR(v[1], (j - 1) / 24.0, 1e-15) << rows[j];
    EXPECT_GE(v[3], previousS) << rows[j];
    previousS = v[3];
    EXPECT_NEAR(std::hypot(v[7], v[8], v[9]), 1.0, 1e-15) << rows[j];     // unit gaze
    EXPECT_NEAR(std::hypot(v[10], v[11], v[12]), 1.0, 1e-15) << rows[j];  // unit up
    EXPECT_NEAR(v[7] * v[10] + v[8] * v[11] + v[9] * v[12], 0.0, 1e-15) << rows[j];
    EXPECT_GE(v[13], 0.0) << rows[j];
  }
  // Standard knots: the first and last rows are at the end control points.
  const std::vector<std::string> first = split(rows[1], ',');
  const std::vector<std::string> last = split(rows.back(), ',');
  EXPECT_NEAR(parseNumber(first[4]), -14.0, 1e-12);
  EXPECT_NEAR(parseNumber(first[5]), -10.0, 1e-12);
  EXPECT_NEAR(parseNumber(first[6]), 3.0, 1e-12);
  EXPECT_NEAR(parseNumber(last[4]), -5.0, 1e-12);
  EXPECT_NEAR(parseNumber(last[5]), -1.0, 1e-12);
  EXPECT_NEAR(parseNumber(last[6]), 3.0, 1e-12);
  EXPECT_EQ(last[1], "6");    // %.17g of 6.0
  EXPECT_EQ(first[13], "0");  // in_out easing starts at rest
}

TEST_F(FlypathCli, SampleCsvHasFullDoublePrecision) {
  const RunResult r = run({"sample", examplePath("orbit.yaml")});
  ASSERT_EQ(r.status, 0) << describe(r);
  const std::vector<std::string> rows = lines(r.out);
  ASSERT_EQ(rows.size(), 1u + 193u);
  // %.17g: every field reads back and prints again as the same text.
  for (size_t j = 1; j < rows.size(); ++j)
    for (const std::string& field : split(rows[j], ',')) {
      char again[64];
      std::snprintf(again, sizeof again, "%.17g", parseNumber(field));
      ASSERT_EQ(field, again) << rows[j];
    }
  // The speed column: 2 pi 12 / 8 s, constant.
  const double speed = 2 * M_PI * 12 / 8;
  for (size_t j = 1; j < rows.size(); ++j)
    EXPECT_NEAR(parseNumber(split(rows[j], ',')[13]), speed, 1e-9) << rows[j];
}

TEST_F(FlypathCli, SampleToStandardOutputWithDash) {
  const RunResult r = run({"sample", examplePath("bezier_arc.yaml"), "-o", "-"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(lines(r.out).size(), 1u + 96u);
  EXPECT_TRUE(workFiles().empty());
}

// --- sample: JSON ------------------------------------------------------------------------

TEST_F(FlypathCli, SampleJsonHasTheSummaryAndTheSameFramesAsCsv) {
  const RunResult json = run({"sample", examplePath("vertical_loop.yaml"), "--format", "json"});
  ASSERT_EQ(json.status, 0) << describe(json);
  const nlohmann::json doc = nlohmann::json::parse(json.out);
  ASSERT_TRUE(doc.contains("summary")) << json.out.substr(0, 500);
  ASSERT_TRUE(doc.contains("frames"));
  const nlohmann::json& summary = doc["summary"];
  for (const char* key :
       {"length", "duration", "frame_count", "min_speed", "max_speed", "velocity_fallback_frames"})
    EXPECT_TRUE(summary.contains(key)) << key << " in " << summary.dump();
  EXPECT_EQ(summary["frame_count"].get<int>(), 241);  // 8 s at 30 fps
  EXPECT_DOUBLE_EQ(summary["duration"].get<double>(), 8.0);
  EXPECT_EQ(summary["fps"].get<double>(), 30.0);
  EXPECT_EQ(summary["curve"], "bspline");
  EXPECT_TRUE(summary["velocity_fallback_frames"].is_array());
  EXPECT_TRUE(summary["velocity_fallback_frames"].empty());
  const double length = summary["length"].get<double>();
  EXPECT_NEAR(summary["min_speed"].get<double>(), length / 8.0, 1e-9 * length);
  EXPECT_NEAR(summary["max_speed"].get<double>(), length / 8.0, 1e-9 * length);

  const nlohmann::json& frames = doc["frames"];
  ASSERT_TRUE(frames.is_array());
  ASSERT_EQ(frames.size(), 241u);
  // The CSV of the same path: every value equal (both formats round-trip doubles exactly).
  const RunResult csv = run({"sample", examplePath("vertical_loop.yaml")});
  ASSERT_EQ(csv.status, 0) << describe(csv);
  const std::vector<std::string> rows = lines(csv.out);
  ASSERT_EQ(rows.size(), 242u);
  for (size_t j = 0; j < frames.size(); ++j) {
    const std::vector<std::string> fields = split(rows[j + 1], ',');
    ASSERT_EQ(fields.size(), kColumns.size());
    // The CSV's columns and the roll.
    ASSERT_EQ(frames[j].size(), kColumns.size() + 1) << frames[j].dump();
    EXPECT_EQ(frames[j]["roll"].get<double>(), 0.0);
    for (size_t c = 0; c < kColumns.size(); ++c) {
      ASSERT_TRUE(frames[j].contains(kColumns[c])) << frames[j].dump();
      EXPECT_EQ(frames[j][kColumns[c]].get<double>(), parseNumber(fields[c]))
          << "frame " << j << " column " << kColumns[c];
    }
  }
  EXPECT_EQ(frames.back()["s"].get<double>(), length);
}

TEST_F(FlypathCli, JsonListsVelocityFallbackFramesAndWarns) {
  writeFile(work_ / "rest.yaml", kRestingStart);
  const RunResult r = run({"sample", (work_ / "rest.yaml").string(), "--format", "json"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["summary"]["velocity_fallback_frames"], nlohmann::json::array({0}));
  EXPECT_EQ(doc["frames"][0]["speed"].get<double>(), 0.0);
  // The gaze at rest is the direction the camera leaves in: toward (5, 3, 2).
  const double n = std::sqrt(21.0);
  EXPECT_NEAR(doc["frames"][0]["gx"].get<double>(), 4 / n, 1e-12);
  EXPECT_NEAR(doc["frames"][0]["gy"].get<double>(), 2 / n, 1e-12);
  EXPECT_NEAR(doc["frames"][0]["gz"].get<double>(), 1 / n, 1e-12);
  EXPECT_EQ(r.err, (work_ / "rest.yaml").string() +
                       ":6:11: warning: the velocity vanishes at frame(s) 0; the gaze there is "
                       "the limit direction of the motion\n");
  // --quiet: no warning.
  const RunResult quiet = run({"sample", (work_ / "rest.yaml").string(), "-q"});
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.err, "");
}

// --- sample -o ---------------------------------------------------------------------------

TEST_F(FlypathCli, SampleWritesTheOutputFileAndNothingElse) {
  const fs::path output = work_ / "frames.csv";
  const RunResult r = run({"sample", examplePath("flythrough.yaml"), "-o", output.string()});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "wrote 145 frames to " + output.string() + "\n");
  EXPECT_EQ(workFiles(), std::set<std::string>{"frames.csv"});
  const std::string text = readFile(output);
  EXPECT_EQ(lines(text).size(), 146u);
  EXPECT_EQ(lines(text)[0], kHeader);
  // The same bytes as on standard output.
  EXPECT_EQ(text, run({"sample", examplePath("flythrough.yaml")}).out);
}

TEST_F(FlypathCli, OutputEndingInJsonIsJson) {
  const fs::path output = work_ / "frames.json";
  const RunResult r = run({"sample", examplePath("orbit.yaml"), "-o", output.string()});
  ASSERT_EQ(r.status, 0) << describe(r);
  const nlohmann::json doc = nlohmann::json::parse(readFile(output));
  EXPECT_EQ(doc["summary"]["frame_count"].get<int>(), 193);
  EXPECT_EQ(doc["frames"].size(), 193u);
  EXPECT_EQ(workFiles(), std::set<std::string>{"frames.json"});
}

TEST_F(FlypathCli, BadInputExitsWith2AndWritesNothing) {
  const fs::path input = work_ / "bad.yaml";
  writeFile(input, "fps: fast\nframes: 10\ncurve: {type: bezier, points: [[0,0,0], [1,1,1]]}\n");
  const fs::path output = work_ / "frames.csv";
  const RunResult r = run({"sample", input.string(), "-o", output.string()});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, input.string() + ":1:6: error: fps must be a number, got 'fast'\n");
  // No output and no temporary file: the folder holds only the input.
  EXPECT_EQ(workFiles(), std::set<std::string>{"bad.yaml"});
}

TEST_F(FlypathCli, BadInputLeavesAnExistingOutputUntouched) {
  const fs::path input = work_ / "bad.yaml";
  writeFile(input, "fps: 24\nframes: 10\ncurve: {type: bezier, points: [[1,1,1], [1,1,1]]}\n");
  const fs::path output = work_ / "frames.csv";
  writeFile(output, "old\n");
  const RunResult r = run({"sample", input.string(), "-o", output.string()});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, input.string() +
                       ":3:31: error: the curve has zero length (its control points coincide); a "
                       "camera path must move\n");
  EXPECT_EQ(readFile(output), "old\n");
  EXPECT_EQ(workFiles(), (std::set<std::string>{"bad.yaml", "frames.csv"}));
}

TEST_F(FlypathCli, EveryProblemIsReported) {
  const fs::path input = work_ / "bad.yaml";
  writeFile(input, "fsp: 24\nframes: 1\ncurve: {type: bsplin, points: [[0,0,0], [1,1,1]]}\n");
  const RunResult r = run({"sample", input.string(), "-o", (work_ / "out.csv").string()});
  EXPECT_EQ(r.status, 2) << describe(r);
  const std::string file = input.string();
  EXPECT_EQ(r.err,
            file + ":1:1: error: unknown key 'fsp' in the path; did you mean 'fps'?\n" + file +
                ":1:1: error: missing key 'fps'\n" + file +
                ":2:9: error: frames 1 is out of range; a path has 2 to 10000000 frames\n" + file +
                ":3:15: error: curve.type 'bsplin' is not known; it must be 'bezier', 'bspline', "
                "'nurbs', 'interpolate' or 'orbit' (did you mean 'bspline'?)\n");
  EXPECT_EQ(workFiles(), std::set<std::string>{"bad.yaml"});
}

TEST_F(FlypathCli, MissingInputFileExitsWith2) {
  const fs::path input = work_ / "nothing.yaml";
  const RunResult r = run({"sample", input.string(), "-o", (work_ / "out.csv").string()});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, input.string() + ": error: cannot read the file: No such file or directory\n");
  EXPECT_TRUE(workFiles().empty());
}

TEST_F(FlypathCli, OutputIntoAFolderThatIsAFileExitsWith1) {
  writeFile(work_ / "blocker", "");
  const fs::path output = work_ / "blocker" / "frames.csv";
  const RunResult r = run({"sample", examplePath("orbit.yaml"), "-o", output.string()});
  EXPECT_EQ(r.status, 1) << describe(r);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, output.string() + ": error: cannot write the file: " +
                       (work_ / "blocker").string() + " is a file, not a folder\n");
  EXPECT_EQ(workFiles(), std::set<std::string>{"blocker"});
}

// --- check -------------------------------------------------------------------------------

TEST_F(FlypathCli, CheckPrintsTheSummary) {
  const std::string file = examplePath("orbit.yaml");
  const RunResult r = run({"check", file});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, file +
                       ": ok\n"
                       "  curve      nurbs, order 3, 9 control points, parameter domain [0, 4]\n"
                       "  length     75.3982 units\n"
                       "  timing     arclength, easing none\n"
                       "  frames     193 (0-192) at 24 fps, duration 8 s\n"
                       "  speed      9.42478 to 9.42478 units/s\n"
                       "  camera     fov 40 deg, looking at [0, 0, 1], roll 0 deg\n"
                       "  fallbacks  vanishing velocity: none; near-vertical gaze: none\n"
                       "  gaze jumps none (turns of more than 45 degrees in one frame)\n");
}

TEST_F(FlypathCli, CheckReportsFallbacks) {
  writeFile(work_ / "rest.yaml", kRestingStart);
  const RunResult r = run({"check", (work_ / "rest.yaml").string()});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_NE(r.out.find("  fallbacks  vanishing velocity: 0; near-vertical gaze: none\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("warning: the velocity vanishes at frame(s) 0"), std::string::npos);
}

TEST_F(FlypathCli, CheckOfBadInputExitsWith2) {
  const fs::path input = work_ / "bad.yaml";
  writeFile(input,
            "fps: 24\nframes: 10\ncurve: {type: bezier, points: [[0,0,0], [1,1,1]]}\n"
            "camera: {look: {at: [1, 1, 1]}}\n");
  const RunResult r = run({"check", input.string()});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, input.string() +
                       ":4:21: error: camera.look.at is on the path: the camera reaches it at "
                       "frame 9 (t = 1); the look-at point must stay away from the camera\n");
}

// --- The command line --------------------------------------------------------------------

TEST_F(FlypathCli, UnknownCommandExitsWith2) {
  const RunResult r = run({"bogus"});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err.rfind("flypath: error: unknown command 'bogus'; the commands are ", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find("sample"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("check"), std::string::npos) << r.err;
}

TEST_F(FlypathCli, HelpExitsWith0) {
  const RunResult r = run({"--help"});
  EXPECT_EQ(r.status, 0) << describe(r);
  EXPECT_NE(r.out.find("sample"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("check"), std::string::npos) << r.out;
  const RunResult sampleHelp = run({"sample", "--help"});
  EXPECT_EQ(sampleHelp.status, 0) << describe(sampleHelp);
  EXPECT_NE(sampleHelp.out.find("--format"), std::string::npos) << sampleHelp.out;
  EXPECT_NE(sampleHelp.out.find(kHeader), std::string::npos) << sampleHelp.out;
}

TEST_F(FlypathCli, UsageErrorsExitWith2) {
  EXPECT_EQ(run({}).status, 2);
  EXPECT_EQ(run({"sample"}).status, 2);  // no path
  const RunResult format = run({"sample", examplePath("orbit.yaml"), "--format", "xml"});
  EXPECT_EQ(format.status, 2) << describe(format);
  EXPECT_EQ(format.out, "");
  EXPECT_EQ(run({"sample", examplePath("orbit.yaml"), "--bogus"}).status, 2);
  EXPECT_TRUE(workFiles().empty());
}

TEST_F(FlypathCli, VersionExitsWith0) {
  const RunResult r = run({"--version"});
  EXPECT_EQ(r.status, 0) << describe(r);
  EXPECT_FALSE(r.out.empty());
}

}  // namespace
