// parse::parseCameraPath and parse::YamlDocument: path files from strings, every bad input
// with its whole located message (file:line:col: error: ...), and the example paths/*.yaml.
// Lines and columns are 1-based; the expected ones were counted in the texts below.

#include "parse/path_loader.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "parse/yaml_document.h"
#include "path/frame_sampler.h"

namespace flypath::parse {
namespace {

path::CameraPath parse(const std::string& text) {
  YamlDocument doc = YamlDocument::fromString(text, "x.yaml");
  return parseCameraPath(doc);
}

// The whole error text of loading `text` as x.yaml and sampling it (samplePath finds the
// zero-length curve and the look-at point on the path), or "no error".
std::string errorOf(const std::string& text) {
  try {
    const path::CameraPath path = parse(text);
    path::samplePath(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// A valid path's first lines; the cases below add or replace the rest.
const std::string kHead = "fps: 24\nframes: 10\n";
const std::string kLine = "curve: {type: bezier, points: [[0,0,0], [1,1,1]]}\n";

// --- Valid files -------------------------------------------------------------------------

TEST(PathLoader, ReadsEveryKey) {
  const path::CameraPath path = parse(R"(description: every key
fps: 30
duration: 2
curve:
  type: nurbs
  order: 3
  knots: [0, 0, 0, 0.5, 2, 2, 2]
  points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 1]]
  weights: [1, 2, 0.5, 1]
timing: parameter
easing: in_out
camera:
  fov: 35.5
  up: [0, 2, 0]
  look: {at: [5, 5, 5]}
  roll: -12
)");
  EXPECT_EQ(path.fps, 30.0);
  EXPECT_EQ(path.frameCount, 61);  // 2 s at 30 fps: frames 0 ... 60
  EXPECT_DOUBLE_EQ(path.durationSeconds(), 2.0);
  EXPECT_EQ(path.timing, path::Timing::Parameter);
  EXPECT_EQ(path.easing, path::Easing::InOut);
  EXPECT_EQ(path.curve.type(), path::CurveType::Nurbs);
  EXPECT_EQ(path.curve.order(), 3);
  EXPECT_EQ(path.curve.knots(), (std::vector<double>{0, 0, 0, 0.5, 2, 2, 2}));
  EXPECT_EQ(path.curve.weights(), (std::vector<double>{1, 2, 0.5, 1}));
  ASSERT_EQ(path.curve.controlPoints().size(), 4u);
  EXPECT_EQ(path.curve.controlPoints()[3], glm::dvec3(3, 1, 1));
  EXPECT_EQ(path.camera.fovYDegrees.valueAt(0), 35.5);
  EXPECT_EQ(path.camera.worldUp, glm::dvec3(0, 1, 0));  // normalized
  ASSERT_TRUE(path.camera.lookAt.has_value());
  EXPECT_EQ(*path.camera.lookAt, glm::dvec3(5, 5, 5));
  EXPECT_EQ(path.camera.rollDegrees.valueAt(0), -12.0);
  // Where later checks point: curve.points at 8:11, camera.look.at at 15:14.
  EXPECT_EQ(path.source.curve.toString(), "x.yaml:8:11");
  EXPECT_EQ(path.source.lookAt.toString(), "x.yaml:15:14");
}

TEST(PathLoader, Defaults) {
  const path::CameraPath path = parse(kHead + R"(curve:
  type: bspline
  points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 1], [4, 0, 0]]
)");
  EXPECT_EQ(path.frameCount, 10);
  EXPECT_DOUBLE_EQ(path.durationSeconds(), 9.0 / 24.0);
  EXPECT_EQ(path.curve.order(), 4);
  EXPECT_EQ(path.curve.knots(), (std::vector<double>{0, 0, 0, 0, 1, 2, 2, 2, 2}));  // standard
  EXPECT_EQ(path.timing, path::Timing::ArcLength);
  EXPECT_EQ(path.easing, path::Easing::None);
  EXPECT_EQ(path.camera.fovYDegrees.valueAt(0), 50.0);
  EXPECT_EQ(path.camera.worldUp, glm::dvec3(0, 0, 1));
  EXPECT_FALSE(path.camera.lookAt.has_value());
  EXPECT_EQ(path.camera.rollDegrees.valueAt(0), 0.0);
}

TEST(PathLoader, ExplicitAndUniformKnots) {
  const path::CameraPath explicitKnots =
      parse(kHead +
            "curve: {type: bspline, order: 3, knots: [0, 0, 0, 0.5, 2, 2, 2], "
            "points: [[0,0,0], [1,0,0], [2,1,0], [3,1,1]]}\n");
  EXPECT_EQ(explicitKnots.curve.knots(), (std::vector<double>{0, 0, 0, 0.5, 2, 2, 2}));
  EXPECT_EQ(explicitKnots.curve.domain().end, 2.0);
  const path::CameraPath uniform = parse(kHead +
                                         "curve: {type: bspline, order: 2, knots: uniform, "
                                         "points: [[0,0,0], [1,1,1], [2,0,0]]}\n");
  EXPECT_EQ(uniform.curve.knots(), (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(uniform.curve.domain().begin, 1.0);
  EXPECT_EQ(uniform.curve.domain().end, 3.0);
}

TEST(PathLoader, BezierOrderMayBeGivenIfItMatches) {
  const path::CameraPath path =
      parse(kHead + "curve: {type: bezier, order: 3, points: [[0,0,0], [1,1,1], [2,0,0]]}\n");
  EXPECT_EQ(path.curve.type(), path::CurveType::Bezier);
  EXPECT_EQ(path.curve.order(), 3);
}

TEST(PathLoader, DurationRoundsToWholeFrames) {
  EXPECT_EQ(parse("fps: 24\nduration: 10\n" + kLine).frameCount, 241);
  EXPECT_EQ(parse("fps: 24\nduration: 1.01\n" + kLine).frameCount, 25);  // 1 s, not 1.01
  EXPECT_EQ(parse("fps: 2.5\nduration: 2\n" + kLine).frameCount, 6);
}

TEST(PathLoader, TinyAndSubnormalNumbersAreNumbers) {
  const path::CameraPath path =
      parse(kHead + "curve: {type: bezier, points: [[0,0,0], [1,1,1e-310], [2,2,1e-400]]}\n");
  EXPECT_EQ(path.curve.controlPoints()[1].z, 1e-310);
  EXPECT_EQ(path.curve.controlPoints()[2].z, 0.0);
}

TEST(PathLoader, LookVelocityIsTheDefault) {
  EXPECT_FALSE(parse(kHead + kLine + "camera: {look: velocity}\n").camera.lookAt.has_value());
}

// --- YAML syntax -------------------------------------------------------------------------

TEST(PathLoaderErrors, YamlSyntaxError) {
  // yaml-cpp notices the unclosed list at the end of the text.
  EXPECT_EQ(errorOf("fps: 24\nframes: [10\n"),
            "x.yaml:3:1: error: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, points: [[0,0,0], [1,1,1]]\n"),
            "x.yaml:4:1: error: invalid YAML: end of map flow not found");
}

TEST(PathLoaderErrors, TabIndentation) {
  EXPECT_EQ(errorOf(kHead + "curve:\n\ttype: bezier\n"),
            "x.yaml:4:6: error: invalid YAML: illegal map value");
}

TEST(PathLoaderErrors, NotAMapping) {
  EXPECT_EQ(errorOf("- 1\n- 2\n"),
            "x.yaml:1:1: error: the path must be a mapping of keys to values, got a list");
  EXPECT_EQ(errorOf(kHead + "curve: [1, 2]\n"),
            "x.yaml:3:8: error: curve must be a mapping of keys to values, got a list");
}

TEST(PathLoaderErrors, EmptyFile) {
  // No line to point at.
  EXPECT_EQ(errorOf(""),
            "x.yaml: error: the path must be a mapping of keys to values, got nothing");
}

// --- Wrong types ---------------------------------------------------------------------------

TEST(PathLoaderErrors, WrongTypes) {
  EXPECT_EQ(errorOf("fps: fast\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps must be a number, got 'fast'");
  EXPECT_EQ(errorOf("fps: true\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps must be a number, got 'true'");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, points: 5}\ncamera: 5\n"),
            "x.yaml:3:31: error: curve.points must be a list of points [[x, y, z], ...], got '5'\n"
            "x.yaml:4:9: error: camera must be a mapping of keys to values, got '5'");
  EXPECT_EQ(errorOf(kHead + "description: [1]\n" + kLine),
            "x.yaml:3:14: error: description must be a text value, got a list");
  EXPECT_EQ(errorOf(kHead + kLine + "camera: {look: [1, 2, 3]}\n"),
            "x.yaml:4:16: error: camera.look must be 'velocity', {at: [x, y, z]} or {curve: {...}}");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bspline, points: [[0,0,0], [1,1,1], [2,0,0], "
                            "[3,3,3]], knots: {a: 1}}\n"),
            "x.yaml:3:77: error: curve.knots must be 'standard', 'uniform' or a list of L+m+1 "
            "non-decreasing numbers");
  EXPECT_EQ(errorOf(kHead + "curve: {type: nurbs, order: 2, points: [[0,0,0], [1,1,1]], "
                            "weights: 1}\n"),
            "x.yaml:3:69: error: curve.weights must be a list of numbers, got '1'");
}

TEST(PathLoaderErrors, HexNumbersAreNotAllowed) {
  EXPECT_EQ(errorOf("fps: 0x18\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps must be a number, got '0x18'");
}

TEST(PathLoaderErrors, QuotedNumbersAreText) {
  EXPECT_EQ(errorOf("fps: \"24\"\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps must be a number, got '24'");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, points: [[0,0,0], [\"1\",1,1]]}\n"),
            "x.yaml:3:42: error: curve.points[1][0] must be a number, got '1'");
}

TEST(PathLoaderErrors, WholeNumbers) {
  EXPECT_EQ(errorOf("fps: 24\nframes: 2.5\n" + kLine),
            "x.yaml:2:9: error: frames must be a whole number, got 2.5");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bspline, order: 4.5, points: [[0,0,0], [1,1,1]]}\n"),
            "x.yaml:3:31: error: curve.order must be a whole number, got 4.5");
}

TEST(PathLoaderErrors, PointsMustHaveThreeCoordinates) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, points: [[0,0], [1,1,1]]}\n"),
            "x.yaml:3:32: error: curve.points[0] must be a list of three numbers [x, y, z], got a "
            "list of 2");
  EXPECT_EQ(errorOf(kHead + kLine + "camera: {up: [0, 0, 1, 0]}\n"),
            "x.yaml:4:14: error: camera.up must be a list of three numbers [x, y, z], got a list "
            "of 4");
}

TEST(PathLoaderErrors, EmptyValueIsLocatedAtItsKey) {
  // yaml-cpp marks an empty value where the next line starts; the error points at the key.
  EXPECT_EQ(errorOf("fps:\nframes: 10\n" + kLine),
            "x.yaml:1:1: error: fps must be a number, got nothing");
  EXPECT_EQ(errorOf(kHead + "curve:\n  type: bezier\n  points:\ncamera:\n  fov: ~\n"),
            "x.yaml:5:3: error: curve.points must be a list of points [[x, y, z], ...], got "
            "nothing\n"
            "x.yaml:7:3: error: camera.fov must be a number, got nothing");
}

// --- Missing keys --------------------------------------------------------------------------

TEST(PathLoaderErrors, MissingKeysAreReportedAtTheirMapping) {
  EXPECT_EQ(errorOf("frames: 10\n" + kLine), "x.yaml:1:1: error: missing key 'fps'");
  EXPECT_EQ(errorOf("fps: 24\n" + kLine),
            "x.yaml:1:1: error: missing key 'duration' (seconds) or 'frames' (a frame count)");
  EXPECT_EQ(errorOf(kHead), "x.yaml:1:1: error: missing key 'curve'");
  EXPECT_EQ(errorOf(kHead + "curve: {points: [[0,0,0], [1,1,1]]}\n"),
            "x.yaml:3:8: error: missing key 'curve.type'");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier}\n"),
            "x.yaml:3:8: error: missing key 'curve.points'");
  EXPECT_EQ(errorOf(kHead + "curve: {type: nurbs, order: 2, points: [[0,0,0], [1,1,1]]}\n"),
            "x.yaml:3:8: error: missing key 'curve.weights'");
  EXPECT_EQ(errorOf(kHead + kLine + "camera: {look: {}}\n"),
            "x.yaml:4:16: error: missing key 'camera.look.at'");
}

// --- Unknown and duplicate keys --------------------------------------------------------------

TEST(PathLoaderErrors, UnknownKeysWithSuggestions) {
  EXPECT_EQ(errorOf("fsp: 24\nframes: 10\n" + kLine),
            "x.yaml:1:1: error: unknown key 'fsp' in the path; did you mean 'fps'?\n"
            "x.yaml:1:1: error: missing key 'fps'");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, pionts: [[0,0,0], [1,1,1]]}\n"),
            "x.yaml:3:8: error: missing key 'curve.points'\n"
            "x.yaml:3:23: error: unknown key 'pionts' in curve; did you mean 'points'?");
  EXPECT_EQ(errorOf(kHead + kLine + "Fps: 3\n"),
            "x.yaml:4:1: error: unknown key 'Fps' in the path; did you mean 'fps'?");
  EXPECT_EQ(errorOf(kHead + kLine + "camera: {look: {at: [1, 2, 3], from: [0, 0, 0]}}\n"),
            "x.yaml:4:32: error: unknown key 'from' in camera.look; allowed keys are 'at' or 'curve'");
}

TEST(PathLoaderErrors, UnknownKeyWithoutAClosePeerListsTheAllowedOnes) {
  EXPECT_EQ(errorOf(kHead + kLine + "camera: {lense: 1}\n"),
            "x.yaml:4:10: error: unknown key 'lense' in camera; allowed keys are 'fov', 'up', "
            "'look', 'roll', 'aperture' or 'focus'");
}

TEST(PathLoaderErrors, SectionKeyAtTheTopLevelIsPointedToItsSection) {
  EXPECT_EQ(errorOf(kHead + kLine + "up: [0, 0, 1]\n"),
            "x.yaml:4:1: error: unknown key 'up' in the path; did you mean 'camera.up'?");
  EXPECT_EQ(errorOf(kHead + kLine + "weights: [1, 1]\n"),
            "x.yaml:4:1: error: unknown key 'weights' in the path; did you mean "
            "'curve.weights'?");
}

TEST(PathLoaderErrors, ShortUnknownKeyFarFromEveryKeyListsThemAll) {
  EXPECT_EQ(errorOf(kHead + kLine + "zz: 1\n"),
            "x.yaml:4:1: error: unknown key 'zz' in the path; allowed keys are 'fps', "
            "'duration', 'frames', 'curve', 'timing', 'easing', 'camera' or 'description'");
}

TEST(PathLoaderErrors, DuplicateKey) {
  EXPECT_EQ(errorOf(kHead + "fps: 30\n" + kLine),
            "x.yaml:3:1: error: duplicate key 'fps' in the path");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, type: bspline, points: [[0,0,0], [1,1,1]]}\n"),
            "x.yaml:3:23: error: duplicate key 'type' in curve");
}

TEST(PathLoaderErrors, UnknownChoicesWithSuggestions) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: bsplin, points: [[0,0,0], [1,1,1]]}\n"),
            "x.yaml:3:15: error: curve.type 'bsplin' is not known; it must be 'bezier', "
            "'bspline', 'nurbs', 'interpolate' or 'orbit' (did you mean 'bspline'?)");
  EXPECT_EQ(errorOf(kHead + "curve: {type: 7, points: [[0,0,0], [1,1,1]]}\n"),
            "x.yaml:3:15: error: curve.type '7' is not known; it must be 'bezier', 'bspline', "
            "'nurbs', 'interpolate' or 'orbit'");
  EXPECT_EQ(errorOf(kHead + "easing: inout\n" + kLine),
            "x.yaml:3:9: error: easing 'inout' is not known; it must be 'none', 'in', 'out' or "
            "'in_out' (did you mean 'in_out'?)");
  EXPECT_EQ(errorOf(kHead + "timing: arclen\n" + kLine),
            "x.yaml:3:9: error: timing 'arclen' is not known; it must be 'arclength' or "
            "'parameter'");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bspline, knots: random, points: [[0,0,0], [1,1,1], "
                            "[2,0,0], [3,3,3]]}\n"),
            "x.yaml:3:31: error: curve.knots 'random' is not known; it must be 'standard' or "
            "'uniform'");
  EXPECT_EQ(errorOf(kHead + kLine + "camera: {look: sideways}\n"),
            "x.yaml:4:16: error: camera.look 'sideways' is not known; it must be 'velocity'");
}

// --- NaN and infinity --------------------------------------------------------------------

TEST(PathLoaderErrors, NotANumberAndInfinity) {
  EXPECT_EQ(errorOf("fps: .nan\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps is .nan; it must be a finite number");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, points: [[0,0,0], [1,.inf,1]]}\n"),
            "x.yaml:3:44: error: curve.points[1][1] is .inf; it must be a finite number");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, points: [[0,0,0], [1,1,-.Inf]]}\n"),
            "x.yaml:3:46: error: curve.points[1][2] is -.Inf; it must be a finite number");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bspline, knots: [0,0,0,0,1,1,1,.nan], points: "
                            "[[0,0,0], [1,1,1], [2,0,0], [3,3,3]]}\n"),
            "x.yaml:3:46: error: curve.knots[7] is .nan; it must be a finite number");
  EXPECT_EQ(errorOf(kHead + "curve: {type: nurbs, order: 2, points: [[0,0,0], [1,1,1]], "
                            "weights: [1, .nan]}\n"),
            "x.yaml:3:73: error: curve.weights[1] is .nan; it must be a finite number");
  EXPECT_EQ(errorOf(kHead + kLine + "camera: {roll: .inf}\n"),
            "x.yaml:4:16: error: camera.roll is .inf; it must be a finite number");
}

TEST(PathLoaderErrors, OtherSpellingsOfNanAndInfinity) {
  // Not YAML floats, but strtod would read them.
  EXPECT_EQ(errorOf("fps: NaN\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps is NaN; it must be a finite number");
  EXPECT_EQ(errorOf("fps: nan\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps is nan; it must be a finite number");
  EXPECT_EQ(errorOf("fps: Infinity\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps is Infinity; it must be a finite number");
}

TEST(PathLoaderErrors, NumberOutOfRange) {
  EXPECT_EQ(errorOf("fps: 1e999\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps is 1e999, out of the range of double; it must be finite");
}

// --- Curves ----------------------------------------------------------------------------------

TEST(PathLoaderErrors, OrderNeedsEnoughPoints) {
  // The issue's example: order 5 over 4 points.
  EXPECT_EQ(errorOf(kHead + R"(curve:
  type: bspline
  order: 5
  points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 1]]
)"),
            "x.yaml:5:10: error: curve.order 5 needs at least 5 control points, got 4");
}

TEST(PathLoaderErrors, DefaultOrderNeedsFourPoints) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: nurbs, points: [[0,0,0], [1,1,1], [2,0,0]], "
                            "weights: [1, 1, 1]}\n"),
            "x.yaml:3:8: error: curve.order 4 needs at least 4 control points, got 3 (4 is the "
            "default; set curve.order)");
}

TEST(PathLoaderErrors, OrderOutOfRange) {
  const std::string points = "  points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 1]]\n";
  EXPECT_EQ(errorOf(kHead + "curve:\n  type: bspline\n  order: 0\n" + points),
            "x.yaml:5:10: error: curve.order m must be between 1 and 24, got 0");
  EXPECT_EQ(errorOf(kHead + "curve:\n  type: bspline\n  order: -3\n" + points),
            "x.yaml:5:10: error: curve.order m must be between 1 and 24, got -3");
  EXPECT_EQ(errorOf(kHead + "curve:\n  type: bspline\n  order: 25\n" + points),
            "x.yaml:5:10: error: curve.order m must be between 1 and 24, got 25");
}

TEST(PathLoaderErrors, BezierOrderMustMatchItsPoints) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, order: 3, points: [[0,0,0], [1,1,1]]}\n"),
            "x.yaml:3:30: error: curve.order 3 does not match the 2 points of the Bezier curve; a "
            "Bezier curve's order is its number of points (degree = points - 1), so leave "
            "'order' out or set it to 2");
}

TEST(PathLoaderErrors, TooFewPoints) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, points: [[0,0,0]]}\n"),
            "x.yaml:3:31: error: a Bezier curve needs at least 2 control points, got 1");
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, points: []}\n"),
            "x.yaml:3:31: error: curve.points is empty; a curve needs at least 2 control points");
}

TEST(PathLoaderErrors, WrongKnotCount) {
  EXPECT_EQ(errorOf(kHead + R"(curve:
  type: bspline
  order: 3
  knots: [0, 0, 0, 1, 1, 1]
  points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 1]]
)"),
            "x.yaml:6:10: error: curve.knots: order 3 with 4 control points needs L+m+1 = 7 "
            "knots, got 6");
}

TEST(PathLoaderErrors, DecreasingKnots) {
  EXPECT_EQ(errorOf(kHead + R"(curve:
  type: bspline
  order: 3
  knots: [0, 0, 0, 2, 1, 3, 3]
  points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 1]]
)"),
            "x.yaml:6:10: error: curve.knots: knots must be non-decreasing, but knot 4 (1) is "
            "less than knot 3 (2)");
}

TEST(PathLoaderErrors, KnotRepeatedTooOften) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: bspline, order: 2, points: [[0,0,0], [1,1,1], "
                            "[2,0,0]], knots: [0, 0, 1, 1, 1]}\n"),
            "x.yaml:3:78: error: curve.knots: knot value 1 appears 3 times (from knot 2); no knot "
            "may repeat more than m = 2 times");
}

TEST(PathLoaderErrors, WeightsMustBePositive) {
  const std::string start = kHead + R"(curve:
  type: nurbs
  order: 3
  points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 1]]
)";
  EXPECT_EQ(errorOf(start + "  weights: [1, 0, 1, 1]\n"),
            "x.yaml:7:16: error: curve.weights[1] is 0; weights must be greater than 0");
  EXPECT_EQ(errorOf(start + "  weights: [1, 1, 1, -2]\n"),
            "x.yaml:7:22: error: curve.weights[3] is -2; weights must be greater than 0");
}

TEST(PathLoaderErrors, WeightsWrongCount) {
  EXPECT_EQ(errorOf(kHead + R"(curve:
  type: nurbs
  order: 3
  points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 1]]
  weights: [1, 2, 1]
)"),
            "x.yaml:7:12: error: curve.weights has 3 values for 4 control points; give one weight "
            "per point");
}

TEST(PathLoaderErrors, WeightsOnlyForNurbs) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: bspline, points: [[0,0,0], [1,1,1], [2,0,0], "
                            "[3,3,3]], weights: [1,1,1,1]}\n"),
            "x.yaml:3:79: error: curve.weights is only for type 'nurbs' (this curve is 'bspline')");
}

TEST(PathLoaderErrors, BezierWithKnots) {
  EXPECT_EQ(errorOf(kHead + R"(curve:
  type: bezier
  knots: [0, 0, 1, 1]
  points: [[0, 0, 0], [1, 0, 0]]
)"),
            "x.yaml:5:10: error: curve.knots is not for type 'bezier': a Bezier curve has no "
            "knots (use type 'bspline' for a knot vector)");
}

TEST(PathLoaderErrors, ZeroLengthCurve) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: bezier, points: [[1,2,3], [1,2,3], [1,2,3]]}\n"),
            "x.yaml:3:31: error: the curve has zero length (its control points coincide); a "
            "camera path must move");
  EXPECT_EQ(errorOf(kHead + R"(curve:
  type: bspline
  points:
    - [5, 5, 5]
    - [5, 5, 5]
    - [5, 5, 5]
    - [5, 5, 5]
)"),
            "x.yaml:6:5: error: the curve has zero length (its control points coincide); a "
            "camera path must move");
}

TEST(PathLoaderErrors, OrderOneCurveOnlyJumps) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: bspline, order: 1, points: [[0,0,0], [1,1,1], "
                            "[2,0,0]]}\n"),
            "x.yaml:3:31: error: curve.order 1 makes a piecewise constant curve that jumps "
            "from point to point; a camera path needs order 2 (linear) or more");
}

TEST(PathLoaderErrors, InteriorKnotRepeatedOrderTimesBreaksThePath) {
  EXPECT_EQ(errorOf(kHead + "curve: {type: bspline, order: 2, knots: [0, 0, 1, 1, 2, 2], "
                            "points: [[0,0,0], [1,1,1], [2,0,0], [3,0,0]]}\n"),
            "x.yaml:3:48: error: curve.knots: knot value 1 appears 2 times inside the domain, "
            "which breaks the curve; a camera path must be continuous, so an interior knot may "
            "repeat at most m-1 = 1 times");
}

// --- Timing and camera -----------------------------------------------------------------------

TEST(PathLoaderErrors, FpsMustBePositive) {
  EXPECT_EQ(errorOf("fps: 0\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps 0 is out of range; frames per second must be greater than 0 "
            "(and at most 10000)");
  EXPECT_EQ(errorOf("fps: -24\nframes: 10\n" + kLine),
            "x.yaml:1:6: error: fps -24 is out of range; frames per second must be greater than "
            "0 (and at most 10000)");
}

TEST(PathLoaderErrors, FramesAndDurationBothGiven) {
  EXPECT_EQ(errorOf(kHead + "duration: 2\n" + kLine),
            "x.yaml:2:9: error: give either 'duration' (seconds) or 'frames' (a frame count), not "
            "both");
}

TEST(PathLoaderErrors, FrameCountOutOfRange) {
  EXPECT_EQ(errorOf("fps: 24\nframes: 1\n" + kLine),
            "x.yaml:2:9: error: frames 1 is out of range; a path has 2 to 10000000 frames");
  EXPECT_EQ(errorOf("fps: 24\nframes: 10000001\n" + kLine),
            "x.yaml:2:9: error: frames 10000001 is out of range; a path has 2 to 10000000 frames");
}

TEST(PathLoaderErrors, DurationTooShortOrNotPositive) {
  EXPECT_EQ(errorOf("fps: 24\nduration: 0\n" + kLine),
            "x.yaml:2:11: error: duration 0 must be greater than 0 seconds");
  EXPECT_EQ(errorOf("fps: 24\nduration: 0.01\n" + kLine),
            "x.yaml:2:11: error: duration 0.01 is shorter than one frame at 24 fps");
}

TEST(PathLoaderErrors, CameraValues) {
  EXPECT_EQ(errorOf(kHead + kLine + "camera: {fov: 180, roll: abc, look: sideways}\n"),
            "x.yaml:4:15: error: camera.fov 180 is out of range; the vertical field of view must "
            "be between 0 and 180 degrees, exclusive\n"
            "x.yaml:4:26: error: camera.roll must be a number, got 'abc'\n"
            "x.yaml:4:37: error: camera.look 'sideways' is not known; it must be 'velocity'");
}

TEST(PathLoaderErrors, CameraUpZero) {
  EXPECT_EQ(errorOf(kHead + kLine + "camera:\n  up: [0, 0, 0]\n"),
            "x.yaml:5:7: error: camera.up is the zero vector; give the world's up direction, e.g. "
            "[0, 0, 1]");
}

TEST(PathLoaderErrors, LookAtACameraPosition) {
  // The end of the curve (frame 9), and its start (frame 0).
  EXPECT_EQ(errorOf(kHead + kLine + "camera:\n  look: {at: [1, 1, 1]}\n"),
            "x.yaml:5:14: error: camera.look.at is on the path: the camera reaches it at frame 9 "
            "(t = 1); the look-at point must stay away from the camera");
  EXPECT_EQ(errorOf(kHead + kLine + "camera: {look: {at: [0, 0, 0]}}\n"),
            "x.yaml:4:21: error: camera.look.at is on the path: the camera reaches it at frame 0 "
            "(t = 0); the look-at point must stay away from the camera");
  // Frame 5 of 11 is the midpoint.
  EXPECT_EQ(errorOf("fps: 24\nframes: 11\n" + kLine + "camera: {look: {at: [0.5, 0.5, 0.5]}}\n"),
            "x.yaml:4:21: error: camera.look.at is on the path: the camera reaches it at frame 5 "
            "(t = 0.5); the look-at point must stay away from the camera");
}

TEST(PathLoaderErrors, LookAtOnThePathBetweenFramesIsNotDetected) {
  // The camera passes through the point between frames 4 and 5 (of 10): only frames are
  // checked, and the gaze turns round in one frame.
  const path::CameraPath path = parse(kHead + kLine + "camera: {look: {at: [0.5, 0.5, 0.5]}}\n");
  const path::SampledPath sampled = path::samplePath(path);
  EXPECT_LT(glm::dot(sampled.frames[4].gaze, sampled.frames[5].gaze), -0.999);
}

TEST(PathLoaderErrors, EveryProblemOfAFileInOneRunInFileOrder) {
  EXPECT_EQ(errorOf(R"(fps: 0
frames: 1
curve:
  type: bspline
  order: 2
  points: [[0, 0, 0], [1, 1, 1], [2, 0, 0]]
  knots: [0, 0, 1, 1, 1]
camera: {fov: 0, colour: red}
timing: fast
)"),
            "x.yaml:1:6: error: fps 0 is out of range; frames per second must be greater than 0 "
            "(and at most 10000)\n"
            "x.yaml:2:9: error: frames 1 is out of range; a path has 2 to 10000000 frames\n"
            "x.yaml:7:10: error: curve.knots: knot value 1 appears 3 times (from knot 2); no knot "
            "may repeat more than m = 2 times\n"
            "x.yaml:8:15: error: camera.fov 0 is out of range; the vertical field of view must "
            "be between 0 and 180 degrees, exclusive\n"
            "x.yaml:8:18: error: unknown key 'colour' in camera; allowed keys are 'fov', 'up', "
            "'look', 'roll', 'aperture' or 'focus'\n"
            "x.yaml:9:9: error: timing 'fast' is not known; it must be 'arclength' or "
            "'parameter'");
}

TEST(PathLoaderErrors, ErrorCarriesEachDiagnostic) {
  try {
    parse("fps: 0\nframes: 1\n" + kLine);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u);
    EXPECT_EQ(e.diagnostics()[1].loc.file, "x.yaml");
    EXPECT_EQ(e.diagnostics()[1].loc.line, 2);
    EXPECT_EQ(e.diagnostics()[1].loc.column, 9);
  }
}

// --- Files -----------------------------------------------------------------------------------

TEST(PathLoader, MissingFile) {
  try {
    loadCameraPath("/nonexistent/flypath/x.yaml");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/flypath/x.yaml: error: cannot read the file: No such file or "
              "directory");
  }
}

TEST(PathLoader, EveryExamplePathLoadsAndSamples) {
  const std::filesystem::path folder = std::filesystem::path(FLYPATH_SOURCE_DIR) / "paths";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const std::string file = entry.path().string();
    try {
      const path::CameraPath path = loadCameraPath(file);
      const path::SampledPath sampled = path::samplePath(path);
      EXPECT_EQ(static_cast<int>(sampled.frames.size()), path.frameCount) << file;
      EXPECT_GT(sampled.summary.length, 0.0) << file;
      for (const path::CameraFrame& f : sampled.frames) {
        ASSERT_NEAR(glm::length(f.gaze), 1.0, 1e-12) << file << " frame " << f.frame;
        ASSERT_NEAR(glm::dot(f.gaze, f.up), 0.0, 1e-12) << file << " frame " << f.frame;
      }
    } catch (const Error& e) {
      ADD_FAILURE() << file << ": " << e.what();
    }
  }
  EXPECT_GE(count, 4);
}

TEST(PathLoader, ExampleOrbit) {
  const path::CameraPath path =
      loadCameraPath(std::string(FLYPATH_SOURCE_DIR) + "/paths/orbit.yaml");
  EXPECT_EQ(path.curve.type(), path::CurveType::Nurbs);
  EXPECT_EQ(path.frameCount, 193);  // 8 s at 24 fps
  ASSERT_TRUE(path.camera.lookAt.has_value());
  EXPECT_EQ(*path.camera.lookAt, glm::dvec3(0, 0, 1));
  const path::SampledPath sampled = path::samplePath(path);
  const double length = 2 * std::numbers::pi * 12;
  EXPECT_NEAR(sampled.summary.length, length, 1e-9 * length);
  EXPECT_NEAR(sampled.summary.minSpeed, length / 8, 1e-9 * length);
  EXPECT_NEAR(sampled.summary.maxSpeed, length / 8, 1e-9 * length);
  for (const path::CameraFrame& f : sampled.frames) {
    EXPECT_NEAR(glm::length(f.position - glm::dvec3(0, 0, 4)), 12.0, 1e-11) << f.frame;
    EXPECT_LT(glm::length(f.gaze - glm::normalize(glm::dvec3(0, 0, 1) - f.position)), 1e-14)
        << f.frame;
  }
}

TEST(PathLoader, ExampleFlythroughAndBezier) {
  const path::CameraPath flythrough =
      loadCameraPath(std::string(FLYPATH_SOURCE_DIR) + "/paths/flythrough.yaml");
  EXPECT_EQ(flythrough.frameCount, 145);
  EXPECT_EQ(flythrough.easing, path::Easing::InOut);
  EXPECT_EQ(flythrough.curve.knots(), (std::vector<double>{0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}));
  const path::CameraPath bezier =
      loadCameraPath(std::string(FLYPATH_SOURCE_DIR) + "/paths/bezier_arc.yaml");
  EXPECT_EQ(bezier.curve.type(), path::CurveType::Bezier);
  EXPECT_EQ(bezier.frameCount, 96);
  EXPECT_EQ(bezier.timing, path::Timing::Parameter);
  EXPECT_EQ(bezier.camera.fovYDegrees.valueAt(0), 45.0);
}

// --- YamlDocument helpers --------------------------------------------------------------------

TEST(YamlDocument, ClosestMatch) {
  const std::string_view keys[] = {"fps", "duration", "frames", "curve"};
  EXPECT_EQ(closestMatch("fsp", keys), "fps");
  EXPECT_EQ(closestMatch("duraton", keys), "duration");
  EXPECT_EQ(closestMatch("frame", keys), "frames");
  EXPECT_EQ(closestMatch("camera", keys), std::nullopt);
  EXPECT_EQ(closestMatch("xxxxxxxxxx", keys), std::nullopt);
}

TEST(YamlDocument, ListChoices) {
  const std::string_view one[] = {"a"};
  const std::string_view two[] = {"a", "b"};
  const std::string_view three[] = {"a", "b", "c"};
  EXPECT_EQ(listChoices(one), "'a'");
  EXPECT_EQ(listChoices(two), "'a' or 'b'");
  EXPECT_EQ(listChoices(three), "'a', 'b' or 'c'");
}

TEST(YamlDocument, LocateIsOneBased) {
  const YamlDocument doc = YamlDocument::fromString("a: 1\nb:\n  c: [1, 2]\n", "y.yaml");
  EXPECT_EQ(doc.locate(doc.root()["b"]["c"]).toString(), "y.yaml:3:6");
  EXPECT_EQ(doc.locate(doc.root()["b"]["c"][1]).toString(), "y.yaml:3:10");
  EXPECT_EQ(doc.fileName(), "y.yaml");
}

}  // namespace
}  // namespace flypath::parse
