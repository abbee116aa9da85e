// Numbers at the edge of double precision in path and scene files (issue 14): coordinates,
// weights and knots that would overflow or lose every digit are located errors with the real
// reason, never a misleading "zero length" or an inf/NaN that travels downstream. Each case
// asserts the whole message; lines and columns were counted in the texts.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "parse/path_loader.h"
#include "parse/scene_loader.h"
#include "parse/yaml_document.h"
#include "path/frame_sampler.h"

namespace flypath::parse {
namespace {

// The whole error text of parsing and sampling the path `text` (x.yaml), or "no error"
// after checking that every frame is finite.
std::string pathError(const std::string& text) {
  try {
    YamlDocument doc = YamlDocument::fromString(text, "x.yaml");
    const path::SampledPath sampled = path::samplePath(parseCameraPath(doc));
    for (const path::CameraFrame& frame : sampled.frames)
      if (!std::isfinite(frame.position.x + frame.position.y + frame.position.z + frame.gaze.x +
                         frame.gaze.y + frame.gaze.z + frame.up.x + frame.up.y + frame.up.z +
                         frame.speed))
        return "a non-finite frame " + std::to_string(frame.frame);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string sceneError(const std::string& text) {
  try {
    YamlDocument doc = YamlDocument::fromString(text, "s.yaml");
    parseSceneDescription(doc);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHead = "fps: 24\nframes: 10\n";

TEST(NumericLimits, HugeCoordinatesAreAnOverflowNotAZeroLength) {
  // The issue's case: three equal points at 1e308 were "zero length (its control points
  // coincide)".
  EXPECT_EQ(pathError(kHead + "curve: {type: bezier, points: [[1e308, 1e308, 1e308], [1e308, "
                              "1e308, 1e308], [1e308, 1e308, 1e308]]}\n"),
            "x.yaml:3:31: error: curve.points: control point 0 is [1e+308, 1e+308, 1e+308]: "
            "coordinates beyond ±1e+50 overflow double precision in lengths and "
            "derivatives; scale the scene down");
  EXPECT_EQ(pathError(kHead + "curve: {type: bspline, order: 2, points: [[0,0,0], [1e60,0,0]]}\n"),
            "x.yaml:3:42: error: curve.points: control point 1 is [1e+60, 0, 0]: coordinates "
            "beyond ±1e+50 overflow double precision in lengths and derivatives; "
            "scale the scene down");
  // 1e50 itself is still a valid, finite path.
  EXPECT_EQ(pathError(kHead + "curve: {type: bezier, points: [[0,0,0], [1e50,1e50,0]]}\n"),
            "no error");
}

TEST(NumericLimits, FarFromTheOriginWithTinyStepsIsAPrecisionError) {
  EXPECT_EQ(
      pathError(kHead + "curve: {type: bezier, points: [[1e16,0,0], [1e16,4,0], [1e16,8,2]]}\n"),
      "x.yaml:3:31: error: curve.points: the control points lie 1e+16 from the origin but "
      "only 8 apart: double precision (about 16 digits) cannot resolve the curve so far "
      "out; move it near the origin (translate the scene and path together)");
}

TEST(NumericLimits, TinyAndOffsetKnotSpansAreLocatedAtTheKnots) {
  EXPECT_EQ(pathError(kHead + "curve:\n  type: bspline\n  order: 2\n  knots: [0, 0, 1e-308, "
                              "1, 1]\n  points: [[0,0,0], [1,0,0], [2,1,0]]\n"),
            "x.yaml:6:10: error: curve.knots: knot span 1 (knots 1 to 2, 0 to 1e-308) is 1e-308 "
            "long: derivatives grow as 1/span^k and overflow below 1e-30; rescale the knots (the "
            "curve's shape does not depend on their scale) or make the knots equal");
  EXPECT_EQ(pathError(kHead + "curve:\n  type: bspline\n  order: 2\n  knots: [1e16, 1e16, "
                              "10000000000000002, 10000000000000004, 10000000000000004]\n"
                              "  points: [[0,0,0], [1,0,0], [2,1,0]]\n"),
            "x.yaml:6:10: error: curve.knots: knot span 1 (knots 1 to 2, 1e+16 to "
            "10000000000000002) is 2 long at 10000000000000002 from 0: double precision (about "
            "16 digits) cannot resolve parameters within it; shift the knots toward 0 (subtract "
            "the first knot)");
  EXPECT_EQ(pathError(kHead + "curve:\n  type: bspline\n  order: 2\n  knots: [0, 0, 1e200, "
                              "2e200, 2e200]\n  points: [[0,0,0], [1,0,0], [2,1,0]]\n"),
            "x.yaml:6:10: error: curve.knots: knot 2 is 1e+200: knots beyond ±1e+50 overflow "
            "double precision in the spans; rescale the knots (the curve's shape does not "
            "depend on their scale)");
  // The same curve with sane knots samples finitely.
  EXPECT_EQ(pathError(kHead + "curve:\n  type: bspline\n  order: 2\n  knots: [0, 0, 1e-20, "
                              "2e-20, 2e-20]\n  points: [[0,0,0], [1,0,0], [2,1,0]]\n"),
            "no error");
}

TEST(NumericLimits, WeightsOutOfRange) {
  EXPECT_EQ(pathError(kHead + "curve: {type: nurbs, order: 3, points: [[0,0,0], [1,1,0], "
                              "[2,0,0]], weights: [1, 1e200, 1]}\n"),
            "x.yaml:3:40: error: curve.weights: weight 1 is 1e+200: weights must lie within "
            "1e-30 ... 1e+30 (the weighted points would overflow or vanish); only their ratios "
            "matter, so scale them all");
  EXPECT_EQ(pathError(kHead + "curve: {type: nurbs, order: 3, points: [[0,0,0], [1,1,0], "
                              "[2,0,0]], weights: [1e-10, 1, 1e10]}\n"),
            "x.yaml:3:40: error: curve.weights: the weights range from 1e-10 to 1e+10: "
            "more than 1e+15 apart, the smaller ones lose all their digits in the weighted sums");
}

TEST(NumericLimits, NumbersBeyondDoubleAreNotFinite) {
  const std::string message = pathError(kHead +
                                        "curve: {type: bezier, points: [[1e309, 0, 0], "
                                        "[1, 1, 1]]}\n");
  EXPECT_NE(message.find("x.yaml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("finite"), std::string::npos) << message;
}

TEST(NumericLimits, SceneSurfacesAreCheckedToo) {
  EXPECT_EQ(sceneError("objects:\n  - type: nurbs_patch\n    order: 2\n    points: [[[0,0,0], "
                       "[1,0,0]], [[0,1,0], [1e300,1,0]]]\n"),
            "s.yaml:2:5: error: objects[0]: control point 3 is [1e+300, 1, 0]: coordinates "
            "beyond ±1e+50 overflow double precision in lengths and derivatives; scale the "
            "scene down");
}

}  // namespace
}  // namespace flypath::parse
