// End-to-end faults of `flypath render` (issue 14): SIGINT / SIGTERM stop cleanly with a
// summary and 130 / 143; a full disk and a folder made unwritable mid-run end with exit 1;
// SIGKILL at many random moments; and after each, no frame name ever holds a partial frame
// and --resume gives files byte-identical to an uninterrupted run. Plus the settings-safe
// resume (.flypath-manifest.json), --shard auto, --plan and --isa.

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "tiny_render_scene.h"

namespace {

using namespace flypath::testing;

const std::string kScene = tinySceneYaml({});

class RenderFaults : public TinyRenderCli {
 protected:
  RenderFaults() : TinyRenderCli({.frames = 8}) {}
  std::vector<std::string> args(const fs::path& folder, std::vector<std::string> extra) const {
    return renderArgs(folder, extra);
  }
  // Starts flypath without waiting (tests/app/cli_test_support.h); returns its pid.
  pid_t start(const std::vector<std::string>& arguments, const std::string& tag = "bg") const {
    return startFlypath(root_ / "io", arguments, tag);
  }
  static int waitStatus(pid_t pid) { return waitExitStatus(pid); }
  // Frame files only: names not starting with '.' (temporary files and the manifest do).
  std::map<std::string, std::string> frames(const fs::path& folder) const {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (name[0] != '.') files[name] = readFile(entry.path());
    }
    return files;
  }
  // Every frame file under a frame name is the complete frame of the reference run.
  void expectOnlyCompleteFrames(const fs::path& folder,
                                const std::map<std::string, std::string>& reference,
                                const std::string& context) const {
    for (const auto& [name, bytes] : frames(folder)) {
      ASSERT_TRUE(reference.count(name)) << context << ": " << name;
      EXPECT_TRUE(bytes == reference.at(name)) << context << ": " << name << " is partial";
    }
  }
  // Waits until `folder` holds at least `count` frame files (or 60 s pass).
  void waitForFrames(const fs::path& folder, size_t count) const {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      if (fs::exists(folder) && frames(folder).size() >= count) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::map<std::string, std::string> reference(const std::vector<std::string>& extra) const {
    const RunResult r = render(work_ / "reference", extra);
    EXPECT_EQ(r.status, 0) << describe(r);
    return frames(work_ / "reference");
  }
};

const std::vector<std::string> kSlow = {"--size", "192x108", "--spp", "16", "--threads", "1"};

TEST_F(RenderFaults, SigintAbandonsTheFrameKeepsFinishedOnesAndExits130) {
  const auto expected = reference(kSlow);
  ASSERT_EQ(expected.size(), 8u);
  const fs::path folder = work_ / "interrupted";
  fs::create_directories(folder);
  const pid_t pid = start(args(folder, kSlow));
  waitForFrames(folder, 1);
  ::kill(pid, SIGINT);
  EXPECT_EQ(waitStatus(pid), 130);
  const std::string err = readFile(root_ / "io" / "bg.err");
  EXPECT_NE(err.find("flypath: interrupted by SIGINT: "), std::string::npos) << err;
  EXPECT_NE(err.find("run the same command with --resume to finish them"), std::string::npos)
      << err;
  expectOnlyCompleteFrames(folder, expected, "after SIGINT");
  EXPECT_LT(frames(folder).size(), 8u) << "finished before the signal; make it slower";
  std::vector<std::string> resume = kSlow;
  resume.push_back("--resume");
  const RunResult r = render(folder, resume);
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_TRUE(frames(folder) == expected);
}

TEST_F(RenderFaults, SigtermExits143WithTheSummary) {
  const fs::path folder = work_ / "terminated";
  fs::create_directories(folder);
  const pid_t pid = start(args(folder, kSlow));
  waitForFrames(folder, 1);
  ::kill(pid, SIGTERM);
  EXPECT_EQ(waitStatus(pid), 143);
  const std::string err = readFile(root_ / "io" / "bg.err");
  EXPECT_NE(err.find("flypath: interrupted by SIGTERM: "), std::string::npos) << err;
  // Nothing but complete frames and the manifest; no temporary file of the abandoned frame.
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name[0] != '.' || name == ".flypath-manifest.json") << name;
  }
}

// SIGKILL at 50 random moments, each run resuming the last: whatever the moment (starting,
// writing the manifest, rendering, encoding, renaming), no frame name holds a partial frame,
// and the final --resume equals the uninterrupted run byte for byte.
TEST_F(RenderFaults, SigkillAtFiftyRandomMomentsNeverLeavesAPartialFrame) {
  const std::vector<std::string> settings = {"--size", "96x54", "--spp", "4", "--threads", "1"};
  const auto expected = reference(settings);
  ASSERT_EQ(expected.size(), 8u);
  const fs::path folder = work_ / "killed";
  fs::create_directories(folder);
  std::vector<std::string> resume = settings;
  resume.push_back("--resume");
  std::mt19937 random(14);
  std::uniform_int_distribution<int> delayMs(0, 600);
  int kills = 0;
  for (int k = 0; k < 50; ++k) {
    const pid_t pid = start(args(folder, resume));
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs(random)));
    if (::kill(pid, SIGKILL) == 0) ++kills;
    waitStatus(pid);
    expectOnlyCompleteFrames(folder, expected, "after kill " + std::to_string(k));
    if (frames(folder).size() == expected.size()) {
      // Finished: start over, so that every kill lands in a sequence being rendered.
      for (const auto& [name, bytes] : frames(folder)) fs::remove(folder / name);
    }
  }
  std::printf("SIGKILL campaign: %d kills, 0 partial frames\n", kills);
  const RunResult r = render(folder, resume);
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_TRUE(frames(folder) == expected);
}

// ulimit -f: a frame larger than the limit fails to write (SIGXFSZ is ignored, so the write
// returns EFBIG): exit 1 with the reason, nothing partial under a frame name.
TEST_F(RenderFaults, FileSizeLimitIsAWriteErrorNotAPartialFrame) {
  const fs::path folder = work_ / "limited";
  fs::create_directories(folder);
  std::string command = "ulimit -f 8; exec " + shellQuote(FLYPATH_BINARY);
  for (const std::string& a : args(folder, {"--size", "192x108"})) command += " " + shellQuote(a);
  const std::string err = (root_ / "io" / "limited.err").string();
  const int raw = std::system(("sh -c " + shellQuote(command) + " 2>" + shellQuote(err)).c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 1) << readFile(err);
  EXPECT_NE(readFile(err).find("File too large"), std::string::npos) << readFile(err);
  EXPECT_TRUE(frames(folder).empty());
}

// A small tmpfs fills up mid-sequence: exit 1 naming the full disk, the frames written before
// are complete, and once there is room --resume completes the sequence exactly.
TEST_F(RenderFaults, DiskFullMidSequenceThenResumeIsByteIdentical) {
  const std::vector<std::string> settings = {"--size", "192x108"};
  const auto expected = reference(settings);
  ASSERT_EQ(expected.size(), 8u);
  size_t total = 0;
  for (const auto& [name, bytes] : expected) total += bytes.size();
  const fs::path folder = work_ / "tmpfs";
  fs::create_directories(folder);
  const std::string size = std::to_string((total / 2 / 4096 + 1) * 4096);
  if (::mount("tmpfs", folder.c_str(), "tmpfs", 0, ("size=" + size).c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root): " << std::strerror(errno);
  struct Unmount {
    fs::path folder;
    ~Unmount() { ::umount2(folder.c_str(), MNT_DETACH); }
  } unmount{folder};
  const RunResult full = render(folder, settings);
  EXPECT_EQ(full.status, 1) << describe(full);
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  expectOnlyCompleteFrames(folder, expected, "disk full");
  EXPECT_GT(frames(folder).size(), 0u);
  EXPECT_LT(frames(folder).size(), 8u);
  ASSERT_EQ(::mount("tmpfs", folder.c_str(), "tmpfs", MS_REMOUNT, "size=4m"), 0);
  std::vector<std::string> resume = settings;
  resume.push_back("--resume");
  const RunResult r = render(folder, resume);
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_TRUE(frames(folder) == expected);
}

// The folder becomes read-only after the first frame: exit 1 naming the refused write; the
// frames written are complete. Root ignores permissions, so as root the render runs as
// 'nobody' (setpriv), from a copy of flypath and its module that 'nobody' can reach.
TEST_F(RenderFaults, FolderMadeUnwritableMidRun) {
  const auto expected = reference(kSlow);
  const fs::path folder = work_ / "readonly";
  fs::create_directories(folder);
  std::vector<std::string> arguments = args(folder, kSlow);
  if (::geteuid() == 0) {
    if (std::system("command -v setpriv >/dev/null") != 0) GTEST_SKIP() << "setpriv is missing";
    ASSERT_EQ(::chown(folder.c_str(), 65534, 65534), 0);
    ::chmod(work_.c_str(), 0755);
    arguments.insert(arguments.begin(), {"--reuid=65534", "--regid=65534", "--clear-groups",
                                         flypathForOtherUsers().string()});
  }
  pid_t pid;
  if (::geteuid() == 0) {
    // setpriv execs flypath: start() runs FLYPATH_BINARY, so go through the shell instead.
    std::string command = "exec setpriv";
    for (const std::string& a : arguments) command += " " + shellQuote(a);
    pid = ::fork();
    if (pid == 0) {
      const int e = ::open((root_ / "io" / "bg.err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(e, 2);
      ::execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
      ::_exit(127);
    }
  } else {
    pid = start(arguments);
  }
  waitForFrames(folder, 1);
  ASSERT_EQ(::chmod(folder.c_str(), 0555), 0);
  const int status = waitStatus(pid);
  ::chmod(folder.c_str(), 0755);
  const std::string err = readFile(root_ / "io" / "bg.err");
  EXPECT_EQ(status, 1) << err;
  EXPECT_NE(err.find("Permission denied"), std::string::npos) << err;
  expectOnlyCompleteFrames(folder, expected, "unwritable folder");
  EXPECT_LT(frames(folder).size(), 8u);
}

TEST_F(RenderFaults, ResumeRefusesOtherSettingsAndTouchesNothing) {
  const fs::path folder = work_ / "frames";
  ASSERT_EQ(render(folder, {"--frames", "0-3"}).status, 0);
  const std::string manifest = readFile(folder / ".flypath-manifest.json");
  EXPECT_NE(manifest.find("\"spp\": \"2\""), std::string::npos) << manifest;
  const auto before = frames(folder);
  // A stale temporary file: a refused run must not even clean it up.
  writeFile(folder / ".f_005.png.tmp-1-0", "partial");

  const RunResult refused = render(folder, {"--resume", "--spp", "4", "--bounces", "3"});
  EXPECT_EQ(refused.status, 2) << describe(refused);
  EXPECT_EQ(refused.err, (folder / ".flypath-manifest.json").string() +
                             ": error: the frames in this folder were rendered with other "
                             "settings: spp 2 → 4, bounces 2 → 3; render them into another "
                             "folder, or pass --overwrite to render every frame again, or "
                             "--resume-anyway to keep them and mix the settings\n");
  EXPECT_TRUE(frames(folder) == before);
  EXPECT_EQ(readFile(folder / ".flypath-manifest.json"), manifest);
  EXPECT_TRUE(fs::exists(folder / ".f_005.png.tmp-1-0"));

  // The exposure of PNG frames changes their pixels: a fixed exposure, or auto.
  const RunResult exposed = render(folder, {"--resume", "--exposure", "auto"});
  EXPECT_EQ(exposed.status, 2) << describe(exposed);
  EXPECT_NE(exposed.err.find("settings: exposure 0 → auto;"), std::string::npos) << exposed.err;
  const RunResult stops = render(folder, {"--resume", "--exposure", "-1.5"});
  EXPECT_NE(stops.err.find("settings: exposure 0 → -1.5;"), std::string::npos) << stops.err;
  EXPECT_EQ(readFile(folder / ".flypath-manifest.json"), manifest);

  // An edited scene is a change too, named as such.
  writeFile(root_ / "scene.yaml", std::string(kScene) + "# edited\n");
  const RunResult edited = render(folder, {"--resume"});
  EXPECT_EQ(edited.status, 2) << describe(edited);
  EXPECT_NE(edited.err.find("the scene's contents (fingerprint "), std::string::npos) << edited.err;
  writeFile(root_ / "scene.yaml", kScene);

  // The same settings resume; --resume-anyway mixes, says so, and records it.
  EXPECT_EQ(render(folder, {"--resume"}).status, 0);
  const RunResult mixed = render(folder, {"--resume-anyway", "--spp", "4"});
  EXPECT_EQ(mixed.status, 0) << describe(mixed);
  EXPECT_NE(mixed.err.find("warning: --resume-anyway: the folder's frames differ: spp 2 → 4"),
            std::string::npos)
      << mixed.err;
  EXPECT_NE(readFile(folder / ".flypath-manifest.json")
                .find("\"mixed_settings\": \"frames of earlier settings kept: spp 2 → 4\""),
            std::string::npos);
  // --overwrite renders again and records the new settings.
  EXPECT_EQ(render(folder, {"--overwrite", "--spp", "3"}).status, 0);
  EXPECT_NE(readFile(folder / ".flypath-manifest.json").find("\"spp\": \"3\""), std::string::npos);
}

// Where the folder has no manifest, or --overwrite replaces it, the fingerprints are computed
// while the scene is built (on a thread of their own, unless --threads 1): the manifest is
// the same either way, and a later --resume compares the mesh's fingerprint it recorded.
TEST_F(RenderFaults, ManifestIsTheSameWhetherItsFingerprintsWaitForTheSceneOrNot) {
  writeFile(root_ / "quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
  const fs::path scene = root_ / "mesh.yaml";
  writeFile(scene, std::string(kScene) + "  - {type: mesh, file: quad.obj, material: clay}\n");
  const auto renderInto = [&](const fs::path& folder, std::vector<std::string> extra) {
    std::vector<std::string> args = {"render",
                                     scene.string(),
                                     pathFile().string(),
                                     "-o",
                                     (folder / "f_###.png").string(),
                                     "-q",
                                     "--frames",
                                     "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  };
  const fs::path serial = work_ / "serial", parallel = work_ / "parallel";
  ASSERT_EQ(renderInto(serial, {"--threads", "1"}).status, 0);
  ASSERT_EQ(renderInto(parallel, {"--threads", "2"}).status, 0);
  const std::string manifest = readFile(serial / ".flypath-manifest.json");
  EXPECT_NE(manifest.find("\"mesh quad.obj\": \""), std::string::npos) << manifest;
  EXPECT_EQ(readFile(parallel / ".flypath-manifest.json"), manifest);
  ASSERT_EQ(renderInto(serial, {"--threads", "2", "--overwrite"}).status, 0);
  EXPECT_EQ(readFile(serial / ".flypath-manifest.json"), manifest);
  // A folder with a manifest compares before any work.
  const RunResult resumed = renderInto(parallel, {"--threads", "2", "--resume"});
  EXPECT_EQ(resumed.status, 0) << describe(resumed);
  writeFile(root_ / "quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0.5\nv -1 1 0\nf 1 2 3 4\n");
  const RunResult edited = renderInto(parallel, {"--threads", "2", "--resume"});
  EXPECT_EQ(edited.status, 2) << describe(edited);
  EXPECT_NE(edited.err.find("the mesh quad.obj's contents (fingerprint "), std::string::npos)
      << edited.err;
}

// Shards started at once into one folder share one manifest and together equal one run.
TEST_F(RenderFaults, ConcurrentShardsShareOneManifest) {
  const auto expected = reference({});
  const fs::path folder = work_ / "shards";
  fs::create_directories(folder);
  std::vector<pid_t> pids;
  for (int k = 1; k <= 4; ++k)
    pids.push_back(
        start(args(folder, {"--shard", std::to_string(k) + "/4"}), "shard" + std::to_string(k)));
  for (pid_t pid : pids) EXPECT_EQ(waitStatus(pid), 0);
  EXPECT_TRUE(frames(folder) == expected);
  EXPECT_EQ(readFile(folder / ".flypath-manifest.json"),
            readFile(work_ / "reference" / ".flypath-manifest.json"));
}

TEST_F(RenderFaults, ShardAutoReadsTheFarmsEnvironment) {
  const auto expected = reference({});
  const fs::path folder = work_ / "auto";
  fs::create_directories(folder);
  // A Slurm array 0-2, a Kubernetes indexed Job of 3, GNU parallel: one shard each.
  const std::vector<std::string> environments = {
      "SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=0",
      "JOB_COMPLETION_INDEX=1 FLYPATH_SHARD_COUNT=3", "PARALLEL_SEQ=3 FLYPATH_SHARD_COUNT=3"};
  for (const std::string& environment : environments) {
    std::string command = "env " + environment + " " + shellQuote(FLYPATH_BINARY);
    for (const std::string& a : args(folder, {"--shard", "auto"})) command += " " + shellQuote(a);
    EXPECT_EQ(std::system(command.c_str()), 0) << environment;
  }
  EXPECT_TRUE(frames(folder) == expected);
  const RunResult none = render(work_ / "none", {"--shard", "auto"});
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("--shard auto found none of SLURM_ARRAY_TASK_ID"), std::string::npos)
      << none.err;
}

TEST_F(RenderFaults, PlanPrintsTheSplitAndWritesNothing) {
  const RunResult plan = render(work_ / "plan", {"--plan", "3"});
  ASSERT_EQ(plan.status, 0) << describe(plan);
  const std::vector<std::string> out = lines(plan.out);
  ASSERT_EQ(out.size(), 5u) << plan.out;
  EXPECT_EQ(out[0],
            "plan: 8 frames at 48x27, 2 spp, 2 bounces, in 3 shards (interleaved: frame i of the "
            "list goes to shard i mod 3 + 1)");
  EXPECT_EQ(out[1].rfind("probe: 3 frames at 12x6 on ", 0), 0u) << out[1];
  EXPECT_EQ(out[2].rfind("shard 1/3: 3 frames (0, 3, 6), about ", 0), 0u) << out[2];
  EXPECT_EQ(out[3].rfind("shard 2/3: 3 frames (1, 4, 7), about ", 0), 0u) << out[3];
  EXPECT_EQ(out[4].rfind("shard 3/3: 2 frames (2, 5), about ", 0), 0u) << out[4];
  EXPECT_TRUE(fs::is_empty(work_ / "plan"));
}

// Embree's kernels forced to SSE4.2 and AVX2 (where the CPU has it) give the same bytes as
// the default; AVX-512 where the CPU has it, else a clear error.
TEST_F(RenderFaults, IsaChoiceDoesNotChangeAByte) {
  const auto expected = reference({});
  for (const std::string isa : {"sse4.2", "avx2", "avx512"}) {
    const fs::path folder = work_ / ("isa-" + isa);
    const RunResult r = render(folder, {"--isa", isa});
    if (r.status != 0) {
      EXPECT_NE(r.err.find("Embree cannot use the " + isa + " kernels on this CPU"),
                std::string::npos)
          << describe(r);
      std::printf("--isa %s: not available on this CPU\n", isa.c_str());
      continue;
    }
    EXPECT_TRUE(frames(folder) == expected) << "--isa " << isa;
  }
  const RunResult bad = render(work_ / "bad", {"--isa", "neon"});
  EXPECT_EQ(bad.status, 2);
}

}  // namespace
