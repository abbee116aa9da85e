// End-to-end tests of `flypath render -o flythrough.mp4|.mov|.webm`: ffprobe (the real
// reader) finds the frames, size and rate; nothing but the video is left on disk unless
// --keep-frames, whose PNGs are the frames a PNG render writes; without ffmpeg, or with
// --resume, --shard or --plan N, the render is refused before any work; SIGINT / SIGTERM (to
// flypath alone, to its process group as Ctrl-C does, or to ffmpeg too as a scheduler does)
// abandon the video, leaving nothing under its name and no ffmpeg running; after SIGKILL the
// next run removes what the killed one left; --aovs needs --keep-frames and writes the AOV
// files beside the kept frames.

#include <chrono>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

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
  // Starts flypath without waiting (tests/app/cli_test_support.h); returns its pid.
  pid_t start(const std::vector<std::string>& arguments) const {
    return startFlypath(root_ / "io", arguments);
  }
  static int waitStatus(pid_t pid) { return waitExitStatus(pid); }
  // The pids of the ffmpeg processes writing into this test's folder (from /proc).
  std::vector<pid_t> ffmpegsOfThisTest() const {
    std::vector<pid_t> pids;
    for (const auto& entry : fs::directory_iterator("/proc")) {
      const std::string name = entry.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      std::string cmdline = readFile(entry.path() / "cmdline");
      std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
      if (cmdline.find("ffmpeg") != std::string::npos &&
          cmdline.find(work_.string()) != std::string::npos)
        pids.push_back(pid_t(std::stoi(name)));
    }
    return pids;
  }
  // Waits (up to 60 s) until ffmpeg is encoding into the folder: its temporary file exists.
  void waitForEncoding() const {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      if (!ffmpegsOfThisTest().empty()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
  }
  // Every file in the folder, hidden ones included.
  std::set<std::string> allWorkFiles() const {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(work_))
      names.insert(fs::relative(entry.path(), work_).string());
    return names;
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
  // --fps: every second frame in real time, and a fractional rate.
  ASSERT_EQ(
      run(renderArgs((work_ / "c.webm").string(), {"--frames", "0-6x2", "--fps", "5"})).status, 0);
  EXPECT_EQ(probe(work_ / "c.webm").at("r_frame_rate"), "5/1");
  EXPECT_EQ(probe(work_ / "c.webm").at("nb_read_frames"), "4");
  ASSERT_EQ(run(renderArgs((work_ / "d.mov").string(), {"--frames", "0-2", "--fps", "2.5"})).status,
            0);
  EXPECT_EQ(probe(work_ / "d.mov").at("r_frame_rate"), "5/2");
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

TEST_F(RenderVideo, AovsGoBesideTheKeptFramesAsThePngRenderWritesThem) {
  if (!onPath("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed (apt-get install ffmpeg)";
  // A video has no channels for AOVs: without --keep-frames the request is refused up front.
  RunResult r = run(renderArgs((work_ / "fly.mp4").string(), {"--aovs", "depth,normal"}));
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err,
            "--aovs: error: a video has no room for AOVs; add --keep-frames DIR, which writes "
            "them beside the kept frames, or render EXR frames\n");
  EXPECT_TRUE(workFiles().empty());
  // With --keep-frames the AOV files are those a PNG render with --aovs writes.
  r = run(renderArgs((work_ / "fly.mp4").string(),
                     {"--aovs", "depth,normal", "--keep-frames", (work_ / "kept").string(),
                      "--frames", "0-2"}));
  ASSERT_EQ(r.status, 0) << describe(r);
  ASSERT_EQ(run(renderArgs((root_ / "png/frame_####.png").string(),
                           {"--aovs", "depth,normal", "--frames", "0-2"}))
                .status,
            0);
  for (int f = 0; f < 3; ++f)
    for (const std::string suffix : {".png", ".depth.exr", ".normal.exr"}) {
      const std::string name = "frame_000" + std::to_string(f) + suffix;
      ASSERT_TRUE(fs::exists(work_ / "kept" / name)) << name;
      EXPECT_EQ(readFile(work_ / "kept" / name), readFile(root_ / "png" / name)) << name;
    }
  EXPECT_TRUE(fs::exists(work_ / "fly.mp4"));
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
       "--resume: error: --resume does not apply to videos: a video is encoded in one run and "
       "has no frames on disk to resume; render frames (-o out/frame_####.png --resume), then "
       "encode them, to resume a long render\n"},
      {renderArgs(video, {"--resume-anyway"}),
       "--resume-anyway: error: --resume-anyway does not apply to videos: a video is encoded in "
       "one run and has no frames on disk to resume; render frames (-o out/frame_####.png "
       "--resume-anyway), then encode them, to resume a long render\n"},
      {renderArgs(video, {"--shard", "1/2"}),
       "--shard: error: --shard does not apply to videos: a video is encoded in one run; "
       "render shards of frames (-o out/frame_####.png --shard K/N) instead, then encode them\n"},
      {renderArgs(video, {"--shard", "auto", "--shard-count", "4"}),
       "--shard: error: --shard does not apply to videos: a video is encoded in one run; "
       "render shards of frames (-o out/frame_####.png --shard K/N) instead, then encode them\n"},
      {renderArgs(video, {"--plan", "4"}),
       "--plan: error: --plan 4 does not apply to videos: a video is encoded in one run, not in "
       "shards; --plan 1 estimates its time\n"},
      {renderArgs((work_ / "f_###.png").string(), {"--crf", "20"}),
       "--crf: error: --crf applies to videos only (-o ending in .mp4, .mov or .webm)\n"},
      {renderArgs((work_ / "f_###.png").string(), {"--keep-frames", "x"}),
       "--keep-frames: error: --keep-frames applies to videos only (-o ending in .mp4, .mov or "
       ".webm); frames are kept anyway\n"},
      {renderArgs((work_ / "f_###.png").string(), {"--fps", "12"}),
       "--fps: error: --fps applies to videos only (-o ending in .mp4, .mov or .webm); frames "
       "take their times from the path\n"},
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
       "--crf: 64 is out of range; give a whole number from 0 to 63\nRun with --help for more "
       "information.\n"},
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

// Slow enough for a signal to land mid-video: 7 frames of about a quarter second each.
const std::vector<std::string> kSlow = {"--size", "192x108", "--spp", "16", "--threads", "1"};

TEST_F(RenderVideo, CtrlCToTheProcessGroupAbandonsTheVideoAndLeavesNothing) {
  if (!onPath("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed (apt-get install ffmpeg)";
  fs::create_directories(work_);
  const pid_t pid = start(renderArgs((work_ / "fly.mp4").string(), kSlow));
  waitForEncoding();
  // As Ctrl-C in a terminal: the whole foreground process group. ffmpeg runs in its own group,
  // so it is flypath that stops, and then stops ffmpeg.
  ::kill(-pid, SIGINT);
  EXPECT_EQ(waitStatus(pid), 130);
  const std::string err = readFile(root_ / "io" / "bg.err");
  EXPECT_NE(err.find("flypath: interrupted by SIGINT: the video " + (work_ / "fly.mp4").string() +
                     " was abandoned after "),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("nothing was written under its name; a video is encoded in one run: run "
                     "the same command again to write it\n"),
            std::string::npos)
      << err;
  EXPECT_EQ(allWorkFiles(), std::set<std::string>{}) << err;
  EXPECT_TRUE(ffmpegsOfThisTest().empty());
}

TEST_F(RenderVideo, SigtermToFlypathAndFfmpegAsASchedulerSendsIt) {
  if (!onPath("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed (apt-get install ffmpeg)";
  fs::create_directories(work_);
  std::vector<std::string> extra = kSlow;
  extra.insert(extra.end(), {"--keep-frames", (work_ / "kept").string()});
  const pid_t pid = start(renderArgs((work_ / "fly.mov").string(), extra));
  waitForEncoding();
  const std::vector<pid_t> ffmpegs = ffmpegsOfThisTest();
  ASSERT_EQ(ffmpegs.size(), 1u);
  ::kill(ffmpegs[0], SIGTERM);
  ::kill(pid, SIGTERM);
  EXPECT_EQ(waitStatus(pid), 143);
  const std::string err = readFile(root_ / "io" / "bg.err");
  EXPECT_NE(err.find("flypath: interrupted by SIGTERM: the video " + (work_ / "fly.mov").string() +
                     " was abandoned after "),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("frames kept in " + (work_ / "kept").string() +
                     " (whole; render the rest "
                     "there with -o " +
                     (work_ / "kept/frame_####.png").string() +
                     " --resume, "
                     "then encode them)"),
            std::string::npos)
      << err;
  // Only whole kept frames (and their folder's manifest); no video, no temporary file.
  for (const std::string& name : allWorkFiles()) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(name == "kept" || name == "kept/.flypath-manifest.json" ||
                (name.rfind("kept/frame_", 0) == 0 && name.size() == 19));
  }
  EXPECT_TRUE(ffmpegsOfThisTest().empty());
  // The kept frames resume as an ordinary PNG render: their folder's manifest has the settings.
  std::vector<std::string> resume = kSlow;
  resume.push_back("--resume");
  const RunResult r = run(renderArgs((work_ / "kept/frame_####.png").string(), resume));
  EXPECT_EQ(r.status, 0) << describe(r);
  for (int f = 0; f < 7; ++f)
    EXPECT_TRUE(fs::exists(work_ / ("kept/frame_000" + std::to_string(f) + ".png"))) << f;
}

TEST_F(RenderVideo, AfterSigkillTheNextRunRemovesTheLeftoversAndWritesTheVideo) {
  if (!onPath("ffmpeg") || !onPath("ffprobe"))
    GTEST_SKIP() << "ffmpeg/ffprobe not installed (apt-get install ffmpeg)";
  fs::create_directories(work_);
  const std::string video = (work_ / "fly.mp4").string();
  const pid_t pid = start(renderArgs(video, kSlow));
  waitForEncoding();
  ::kill(pid, SIGKILL);
  EXPECT_EQ(waitStatus(pid), 1000 + SIGKILL);
  // ffmpeg sees the end of its input and finishes its temporary file: never the video's name.
  for (int i = 0; i < 500 && !ffmpegsOfThisTest().empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(allWorkFiles().empty()) << "the killed run left nothing to clean up";
  const RunResult r = run(renderArgs(video, {}));
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(allWorkFiles(), std::set<std::string>{"fly.mp4"});
  EXPECT_EQ(probe(video).at("nb_read_frames"), "7");
}

}  // namespace
