#include "image/video_writer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"

extern char** environ;

namespace flypath::image {

std::optional<VideoContainer> videoContainerFromPath(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".mp4") return VideoContainer::Mp4;
  if (extension == ".mov") return VideoContainer::Mov;
  if (extension == ".webm") return VideoContainer::Webm;
  return std::nullopt;
}

std::pair<int, int> crfRange(VideoContainer container) {
  return container == VideoContainer::Webm ? std::pair{0, 63} : std::pair{0, 51};
}

namespace {

int defaultCrf(VideoContainer container) {
  return container == VideoContainer::Webm ? 31 : 18;
}

// The tail of ffmpeg's messages, for an error.
std::string lastLines(const std::string& file, int count) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  std::string text;
  for (size_t i = lines.size() > size_t(count) ? lines.size() - count : 0; i < lines.size(); ++i)
    text += "\n  ffmpeg: " + lines[i];
  return text;
}

// The frame rate as ffmpeg reads it: whole numbers exactly, others as a decimal.
std::string rateText(double fps) {
  return fps == std::floor(fps) ? fmt::format("{}", static_cast<long long>(fps))
                                : fmt::format("{}", fps);
}

}  // namespace

void validateVideoOptions(VideoContainer container, const VideoOptions& options,
                          const SourceLoc& sizeLoc) {
  if (options.width % 2 || options.height % 2)
    throw Error(sizeLoc, fmt::format("a video's width and height must be even (4:2:0 colour "
                                     "halves both); {}x{} is not, use e.g. {}x{}",
                                     options.width, options.height, options.width & ~1,
                                     options.height & ~1));
  const auto [lo, hi] = crfRange(container);
  if (options.crf && (*options.crf < lo || *options.crf > hi))
    throw Error(SourceLoc{"--crf", 0, 0},
                fmt::format("the crf is {}; {} takes {} (best) to {} (smallest)", *options.crf,
                            container == VideoContainer::Webm ? "VP9" : "H.264", lo, hi));
}

std::string findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::string candidate = (folder.empty() ? std::string(".") : folder) + "/ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate))
      return candidate;
  }
  throw IoError(SourceLoc{"ffmpeg", 0, 0},
                "the ffmpeg program is not on PATH, and videos are written through it; install "
                "it (apt-get install ffmpeg), or render frames instead (-o out/frame_####.png)");
}

VideoWriter::VideoWriter(std::string path, const VideoOptions& options)
    : path_(std::move(path)), options_(options), encoder_(options.toneMap) {
  const VideoContainer container = videoContainerFromPath(path_).value_or(VideoContainer::Mp4);
  const std::string ffmpeg = findFfmpeg();
  temporaryPath_ = temporaryPathFor(path_);
  logPath_ = temporaryPath_ + ".log";
  {
    // The folder must take files: fail here, before any frame is rendered.
    std::ofstream probe(temporaryPath_, std::ios::binary);
    if (!probe)
      throw IoError(SourceLoc{path_, 0, 0},
                    "cannot write the video here: " + std::string(std::strerror(errno)));
  }

  // ffmpeg's arguments: raw RGB frames in, the codec and colour tags out.
  const int crf = options.crf.value_or(defaultCrf(container));
  std::vector<std::string> args = {ffmpeg,
                                   "-nostdin",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   fmt::format("{}x{}", options.width, options.height),
                                   "-framerate",
                                   rateText(options.fps),
                                   "-i",
                                   "pipe:0",
                                   "-vf",
                                   "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p",
                                   "-colorspace",
                                   "bt709",
                                   "-color_primaries",
                                   "bt709",
                                   "-color_trc",
                                   "iec61966-2-1",
                                   "-color_range",
                                   "tv"};
  if (container == VideoContainer::Webm) {
    for (const char* a : {"-c:v", "libvpx-vp9", "-b:v", "0", "-row-mt", "1"}) args.push_back(a);
  } else {
    for (const char* a : {"-c:v", "libx264", "-preset", "medium"}) args.push_back(a);
  }
  for (const std::string& a : {std::string("-crf"), std::to_string(crf)}) args.push_back(a);
  for (const char* a : {"-map_metadata", "-1", "-fflags", "+bitexact", "-flags:v", "+bitexact"})
    args.push_back(a);
  if (container == VideoContainer::Mp4)
    for (const char* a : {"-movflags", "+faststart", "-f", "mp4"}) args.push_back(a);
  if (container == VideoContainer::Mov)
    for (const char* a : {"-f", "mov"}) args.push_back(a);
  if (container == VideoContainer::Webm)
    for (const char* a : {"-f", "webm"}) args.push_back(a);
  args.push_back(temporaryPath_);

  // Start it with its standard input on a pipe and its messages in the log file. The pipe is
  // close-on-exec (dup2 onto ffmpeg's standard input clears that for the read end), so no
  // other program started later holds it open. ffmpeg gets its own process group: Ctrl-C in
  // the terminal reaches flypath alone, which stops cleanly and then stops ffmpeg, rather
  // than ffmpeg finishing a short video on its own.
  int pipeFds[2];
  if (::pipe2(pipeFds, O_CLOEXEC) != 0)
    throw IoError(SourceLoc{path_, 0, 0},
                  "cannot start ffmpeg: " + std::string(std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipeFds[1]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, logPath_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attributes, 0);
  // SIGINT, SIGTERM and SIGPIPE at their defaults in ffmpeg, whatever flypath ignores.
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int signal : {SIGINT, SIGTERM, SIGPIPE}) sigaddset(&defaults, signal);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int spawned =
      posix_spawn(&pid_, ffmpeg.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(pipeFds[0]);
  if (spawned != 0) {
    ::close(pipeFds[1]);
    pid_ = -1;
    std::filesystem::remove(temporaryPath_);
    throw IoError(SourceLoc{path_, 0, 0},
                  "cannot start " + ffmpeg + ": " + std::string(std::strerror(spawned)));
  }
  input_ = pipeFds[1];
  // A write to a pipe whose reader died raises SIGPIPE; ignore it while the video is written
  // so the failure comes back as EPIPE and a message.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigpipeIgnored_ = ::sigaction(SIGPIPE, &ignore, &previousSigpipe_) == 0;
}

VideoWriter::~VideoWriter() {
  if (!finished_) stop();
  std::error_code ec;
  std::filesystem::remove(logPath_, ec);
  if (sigpipeIgnored_) ::sigaction(SIGPIPE, &previousSigpipe_, nullptr);
}

void VideoWriter::stop() {
  if (input_ >= 0) ::close(input_);
  input_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  std::error_code ec;
  std::filesystem::remove(temporaryPath_, ec);
}

void VideoWriter::fail(const std::string& what) {
  // Let ffmpeg finish its messages, then report them.
  if (input_ >= 0) ::close(input_);
  input_ = -1;
  if (pid_ > 0) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  const std::string messages = lastLines(logPath_, 6);
  finished_ = true;
  std::error_code ec;
  std::filesystem::remove(temporaryPath_, ec);
  throw IoError(SourceLoc{path_, 0, 0}, what + messages);
}

void removeStaleVideoFiles(const std::string& path) {
  const std::filesystem::path file(path);
  const std::filesystem::path folder =
      file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  const std::string prefix = "." + file.filename().string() + ".tmp-";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // ".<name>.tmp-<pid>-<n>[.log]": keep the files of a run that is still going.
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno == EPERM)) continue;
    std::filesystem::remove(entry.path(), ec);
  }
}

void VideoWriter::addFrame(const FloatImage& film) {
  if (film.width != options_.width || film.height != options_.height)
    throw std::logic_error("VideoWriter: a frame of another size");
  // Composited over black (associated colour as it is), tone-mapped, 8-bit sRGB.
  std::vector<std::uint8_t> rgb(static_cast<size_t>(film.width) * film.height * 3);
  for (size_t i = 0, n = rgb.size() / 3; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = encoder_.encode(film.pixels[4 * i + c]);
  const std::uint8_t* data = rgb.data();
  size_t left = rgb.size();
  while (left > 0) {
    const ssize_t written = ::write(input_, data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) fail(fmt::format("ffmpeg stopped taking frames after {} frames", frames_));
    data += written;
    left -= size_t(written);
  }
  ++frames_;
}

void VideoWriter::finish() {
  ::close(input_);
  input_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    fail(WIFEXITED(status) ? fmt::format("ffmpeg failed (exit status {})", WEXITSTATUS(status))
                           : std::string("ffmpeg was killed"));
  renameReplacing(temporaryPath_, path_);
  finished_ = true;
}

}  // namespace flypath::image
