// End-to-end tests of `flypath render -o flythrough.mp4|.mov|.webm`: ffprobe (the real
// reader) finds the frames, size and rate; nothing but the video is left on disk unless
// --keep-frames, whose PNGs are the frames a PNG render writes; without ffmpeg, or with
// --resume, the render is refused before any work.

#include <nlohmann/json.hpp>

#include "cli_test_support.h"

namespace {

using namespace flypath::testing;

const char* const kScene =
    R"(render: {width: 48, height: 28, spp: 1, max_bounces: 1, background: [0.5, 0.6, 0.8]}
materials:
  clay: {color: [0.8, 0.5, 0.3], roughness: 0.6}
lights:
  - {type: sun, direction: [-1, -0.5, -2], intensity: 3}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: clay}
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], size: 40}
)";

const char* const kPath = R"(fps: 10
frames: 7
curve:
  type: bezier
  points: [[-8, -6, 2], [-2, -8, 2], [4, -6, 2.5]]
camera: {look: {at: [0, 0, 1]}}
)";

bool onPath(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

class RenderVideo : public FlypathCli {
 protected:
  void SetUp() override {
    FlypathCli::SetUp();
    writeFile(root_ / "scene.yaml", kScene);
    writeFile(root_ / "path.yaml", kPath);
  }
  std::vector<std::string> renderArgs(const std::string& output,
                                      std::vector<std::string> extra) const {
    std::vector<std::string> args = {
        "render", (root_ / "scene.yaml").string(), (root_ / "path.yaml").string(), "-o", output,
        "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  // ffprobe's frame count, size and rate of the first video stream.
  nlohmann::json probe(const fs::path& video) const {
    const fs::path out = root_ / "io" / "probe.json";
    const std::string command =
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=nb_read_frames,width,height,r_frame_rate,codec_name,pix_fmt -of json " +
        shellQuote(video.string()) + " >" + shellQuote(out.string());
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return nlohmann::json::parse(readFile(out)).at("streams").at(0);
  }
  // Runs flypath with PATH set to `pathValue`.
  RunResult runWithPath(const std::string& pathValue, const std::vector<std::string>& args) const {
    std::string command = "env PATH=" + shellQuote(pathValue) + " " + shellQuote(FLYPATH_BINARY);
    for (const std::string& arg : args) command += " " + shellQuote(arg);
    const fs::path out = root_ / "io" / "stdout", err = root_ / "io" / "stderr";
    command += " >" + shellQuote(out.string()) + " 2>" + shellQuote(err.string());
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, readFile(out), readFile(err)};
  }
};

TEST_F(RenderVideo, FfprobeFindsEveryFrameTheSizeAndTheRate) {
  if (!onPath("ffmpeg") || !onPath("ffprobe"))
    GTEST_SKIP() << "ffmpeg/ffprobe not installed (apt-get install ffmpeg): video output untested";
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> cases = {
      {"fly.mp4", "h264", {}}, {"fly.mov", "h264", {"--crf", "30"}}, {"fly.webm", "vp9", {}}};
  for (const auto& [name, codec, extra] : cases) {
    const RunResult r = run(renderArgs((work_ / name).string(), extra));
    ASSERT_EQ(r.status, 0) << describe(r);
    const nlohmann::json stream = probe(work_ / name);
    EXPECT_EQ(stream.at("codec_name"), codec) << name;
    EXPECT_EQ(stream.at("pix_fmt"), "yuv420p") << name;
    EXPECT_EQ(stream.at("nb_read_frames"), "7") << name;
    EXPECT_EQ(stream.at("width"), 48) << name;
    EXPECT_EQ(stream.at("height"), 28) << name;
    EXPECT_EQ(stream.at("r_frame_rate"), "10/1") << name;
  }
  // The frames were piped: only the videos are on disk.
  EXPECT_EQ(workFiles(), (std::set<std::string>{"fly.mp4", "fly.mov", "fly.webm"}));
}

// Also: the missing folders of the video are created (mkdir -p).
TEST_F(RenderVideo, FramesSizeAndCrfAreTheUsers) {
  if (!onPath("ffmpeg") || !onPath("ffprobe"))
    GTEST_SKIP() << "ffmpeg/ffprobe not installed (apt-get install ffmpeg): video output untested";
  ASSERT_EQ(run(renderArgs((work_ / "new/folder/a.mp4").string(),
                           {"--frames", "1-5x2", "--size", "32x20", "--crf", "0"}))
                .status,
            0);
  ASSERT_EQ(run(renderArgs((work_ / "b.mp4").string(),
                           {"--frames", "1-5x2", "--size", "32x20", "--crf", "51"}))
                .status,
            0);
  const nlohmann::json stream = probe(work_ / "new/folder/a.mp4");
  EXPECT_EQ(stream.at("nb_read_frames"), "3");
  EXPECT_EQ(stream.at("width"), 32);
  EXPECT_EQ(stream.at("height"), 20);
  // Lossless is larger than the coarsest quality.
  EXPECT_GT(fs::file_size(work_ / "new/folder/a.mp4"), fs::file_size(work_ / "b.mp4"));
}

TEST_F(RenderVideo, KeptFramesAreThePngFramesOfARender) {
  if (!onPath("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed (apt-get install ffmpeg)";
  const RunResult r =
      run(renderArgs((work_ / "fly.mp4").string(), {"--keep-frames", (work_ / "kept").string()}));
  ASSERT_EQ(r.status, 0) << describe(r);
  fs::create_directories(root_ / "png");
  ASSERT_EQ(run(renderArgs((root_ / "png/frame_####.png").string(), {})).status, 0);
  for (int f = 0; f < 7; ++f) {
    const std::string name = "frame_000" + std::to_string(f) + ".png";
    ASSERT_TRUE(fs::exists(work_ / "kept" / name)) << name;
    EXPECT_EQ(readFile(work_ / "kept" / name), readFile(root_ / "png" / name)) << name;
  }
}

TEST_F(RenderVideo, WithoutFfmpegTheRenderIsRefusedBeforeAnyWork) {
  const RunResult r =
      runWithPath("/nonexistent-folder", renderArgs((work_ / "fly.mp4").string(), {}));
  EXPECT_EQ(r.status, 1) << describe(r);
  EXPECT_EQ(r.err,
            "ffmpeg: error: the ffmpeg program is not on PATH, and videos are written through it; "
            "install it (apt-get install ffmpeg), or render frames instead (-o "
            "out/frame_####.png)\n");
  EXPECT_TRUE(workFiles().empty());
}

TEST_F(RenderVideo, ResumeShardOddSizesAndStrayOptionsAreRefused) {
  const std::string video = (work_ / "fly.mp4").string();
  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  const std::vector<Case> cases = {
      {renderArgs(video, {"--resume"}),
       "--resume: error: --resume does not apply to videos: a video is encoded in one run; "
       "render frames (-o out/frame_####.png --resume), then encode them, to resume a long "
       "render\n"},
      {renderArgs(video, {"--shard", "1/2"}),
       "--shard: error: --shard does not apply to videos: a video is encoded in one run; "
       "render shards of frames (-o out/frame_####.png --shard K/N) instead\n"},
      {renderArgs((work_ / "f_###.png").string(), {"--crf", "20"}),
       "--crf: error: --crf applies to videos only (-o ending in .mp4, .mov or .webm)\n"},
      {renderArgs((work_ / "f_###.png").string(), {"--keep-frames", "x"}),
       "--keep-frames: error: --keep-frames applies to videos only (-o ending in .mp4, .mov or "
       ".webm); frames are kept anyway\n"},
  };
  for (const Case& c : cases) {
    const RunResult r = run(c.args);
    EXPECT_EQ(r.status, 2) << describe(r);
    EXPECT_EQ(r.err, c.error);
    EXPECT_TRUE(workFiles().empty());
  }
  if (!onPath("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed: size and crf checks untested";
  const std::vector<Case> afterFfmpeg = {
      {renderArgs(video, {"--size", "47x28"}),
       "--size: error: a video's width and height must be even (4:2:0 colour halves both); "
       "47x28 is not, use e.g. 46x28\n"},
      {renderArgs(video, {"--crf", "52"}),
       "--crf: error: the crf is 52; H.264 takes 0 (best) to 51 (smallest)\n"},
      {renderArgs((work_ / "fly.webm").string(), {"--crf", "64"}),
       "--crf: error: the crf is 64; VP9 takes 0 (best) to 63 (smallest)\n"},
  };
  for (const Case& c : afterFfmpeg) {
    const RunResult r = run(c.args);
    EXPECT_EQ(r.status, 2) << describe(r);
    EXPECT_EQ(r.err, c.error);
    EXPECT_TRUE(workFiles().empty());
  }
  // An existing video is kept unless --overwrite.
  writeFile(video, "old");
  const RunResult r = run(renderArgs(video, {}));
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, video + ": error: the video exists already; use --overwrite to replace it\n");
  EXPECT_EQ(readFile(video), "old");
}

}  // namespace
