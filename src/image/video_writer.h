#pragma once

// Videos (.mp4, .mov, .webm) written by piping frames to Debian's `ffmpeg` program: 8-bit RGB
// frames, tone-mapped as PNG frames are (tone_map.h), go to ffmpeg's standard input as raw
// video at the path's frame rate, and ffmpeg encodes them: H.264 (libx264) in yuv420p for .mp4
// and .mov, VP9 (libvpx-vp9) in yuv420p for .webm, at constant quality --crf, BT.709 colour,
// bit-exact flags and no metadata. The video is written to a temporary file beside the target
// and renamed when ffmpeg has finished without error: whole or not at all.

#include <optional>
#include <signal.h>
#include <string>
#include <sys/types.h>
#include <utility>

#include "core/source_loc.h"
#include "image/float_image.h"
#include "image/tone_map.h"

namespace flypath::image {

enum class VideoContainer { Mp4, Mov, Webm };

// The container of a video file name (.mp4, .mov, .webm, case-insensitively), or nothing.
std::optional<VideoContainer> videoContainerFromPath(const std::string& path);

struct VideoOptions {
  int width = 0;  // even: 4:2:0 chroma halves both sides
  int height = 0;
  double fps = 24.0;
  std::optional<int> crf;  // default: 18 for H.264 (0-51), 31 for VP9 (0-63)
  ToneMapSettings toneMap;
};

// The CRF range of the container's codec: {0, 51} for H.264, {0, 63} for VP9.
std::pair<int, int> crfRange(VideoContainer container);

// Throws Error unless the size is even both ways (located at `sizeLoc`) and the crf within
// the codec's range (located at "--crf").
void validateVideoOptions(VideoContainer container, const VideoOptions& options,
                          const SourceLoc& sizeLoc);

// The ffmpeg program on PATH (the environment's, searched as a shell does). Throws IoError
// (exit 1) when there is none, saying how to install it.
std::string findFfmpeg();

// Removes the temporary files (".<name>.tmp-<pid>-<n>" and its ".log", core/atomic_file.h) that
// a run killed outright (SIGKILL, a second Ctrl-C, power loss) left beside the video `path`,
// except those of a process still running.
void removeStaleVideoFiles(const std::string& path);

class VideoWriter {
 public:
  // Starts `ffmpeg` (findFfmpeg()) writing `path`. Throws IoError if it cannot be started.
  VideoWriter(std::string path, const VideoOptions& options);
  // Without finish(): stops ffmpeg and removes the temporary file (the target is untouched).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame (its size must be the video's); composited over black as PNG frames
  // without alpha are. Throws IoError (with the end of ffmpeg's messages) if ffmpeg failed.
  void addFrame(const FloatImage& film);

  // Closes ffmpeg's input, waits for it and renames the video into place. Throws IoError with
  // the end of ffmpeg's messages if it failed.
  void finish();

  int framesWritten() const { return frames_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  void stop();

  std::string path_;
  std::string temporaryPath_;
  std::string logPath_;
  VideoOptions options_;
  DisplayEncoder encoder_;
  pid_t pid_ = -1;
  int input_ = -1;  // the write end of ffmpeg's standard input
  int frames_ = 0;
  bool finished_ = false;
  struct sigaction previousSigpipe_ {};
  bool sigpipeIgnored_ = false;
};

}  // namespace flypath::image
