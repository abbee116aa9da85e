#pragma once

// The scene and path the end-to-end render tests run on: a clay sphere on a plane under a sun,
// seen along a short Bezier path, small enough that a frame takes milliseconds. The fixture
// writes them into its root as scene.yaml and path.yaml.

#include <string>
#include <vector>

#include "cli_test_support.h"

namespace flypath::testing {

struct TinyScene {
  int width = 48;
  int height = 27;
  int spp = 2;
  int bounces = 2;
  int frames = 6;
};

inline std::string tinySceneYaml(const TinyScene& s) {
  return "render: {width: " + std::to_string(s.width) + ", height: " + std::to_string(s.height) +
         ", spp: " + std::to_string(s.spp) + ", max_bounces: " + std::to_string(s.bounces) +
         R"(, background: [0.5, 0.6, 0.8]}
materials:
  clay: {color: [0.8, 0.5, 0.3], roughness: 0.6}
lights:
  - {type: sun, direction: [-1, -0.5, -2], intensity: 3}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: clay}
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], size: 40}
)";
}

inline std::string tinyPathYaml(const TinyScene& s) {
  return "fps: 10\nframes: " + std::to_string(s.frames) + R"(
curve:
  type: bezier
  points: [[-8, -6, 2], [-2, -8, 2], [4, -6, 2.5]]
camera: {look: {at: [0, 0, 1]}}
)";
}

class TinyRenderCli : public FlypathCli {
 protected:
  explicit TinyRenderCli(TinyScene scene = {}) : tiny_(scene) {}
  void SetUp() override {
    FlypathCli::SetUp();
    writeFile(sceneFile(), tinySceneYaml(tiny_));
    writeFile(pathFile(), tinyPathYaml(tiny_));
  }
  fs::path sceneFile() const { return root_ / "scene.yaml"; }
  fs::path pathFile() const { return root_ / "path.yaml"; }
  // `flypath render scene.yaml path.yaml -o FOLDER/PATTERN -q EXTRA...`
  std::vector<std::string> renderArgs(const fs::path& folder, const std::vector<std::string>& extra,
                                      const std::string& pattern = "f_###.png") const {
    std::vector<std::string> args = {"render", sceneFile().string(),        pathFile().string(),
                                     "-o",     (folder / pattern).string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  // The same run in `folder`, created first.
  RunResult render(const fs::path& folder, const std::vector<std::string>& extra,
                   const std::string& pattern = "f_###.png") const {
    fs::create_directories(folder);
    return run(renderArgs(folder, extra, pattern));
  }

  TinyScene tiny_;
};

}  // namespace flypath::testing
