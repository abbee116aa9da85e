#pragma once

// `flypath render ... -o flythrough.mp4|.mov|.webm`: the checks and settings of a video
// output (the writer itself is image/video_writer.h), kept out of render_command.cpp.

#include <optional>
#include <string>
#include <vector>

#include "image/video_writer.h"

namespace flypath::app {

struct VideoRenderRequest {
  std::string output;      // the video file
  std::string keepFrames;  // --keep-frames DIR, or empty
  std::optional<int> crf;  // --crf
  bool resume = false;
  bool resumeAnyway = false;
  bool overwrite = false;
  bool shard = false;         // --shard was given
  std::optional<int> plan;    // --plan N
  std::optional<double> fps;  // --fps
};

// The frame file pattern of --keep-frames DIR: DIR/frame_####.png (a placeholder pattern
// when no frames are kept).
std::string keptFramesPattern(const std::string& keepFramesFolder);

// Everything about a video output that can be checked before any work: --resume,
// --resume-anyway, --shard and --plan N > 1 refused (a video is written whole, in one run, so
// it has no manifest and nothing to resume or split), an existing video only with
// --overwrite, and ffmpeg on PATH. Throws Error (exit 2) / IoError (no ffmpeg, exit 1).
void checkVideoRender(image::VideoContainer container, const VideoRenderRequest& request);

// The files a render writes, for prepareOutputFolders: the video (if any) and the frames.
std::vector<std::string> videoAndFrameFiles(const std::string& video,
                                            std::vector<std::string> frameFiles);

// --crf, --keep-frames and --fps without a video output are an error (they would be ignored).
void checkNotVideoOptions(const VideoRenderRequest& request);

}  // namespace flypath::app
