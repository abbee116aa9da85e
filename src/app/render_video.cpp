#include "app/render_video.h"

#include <filesystem>

#include "core/error.h"

namespace flypath::app {

std::string keptFramesPattern(const std::string& keepFramesFolder) {
  return (std::filesystem::path(keepFramesFolder.empty() ? "." : keepFramesFolder) /
          "frame_####.png")
      .string();
}

void checkVideoRender(image::VideoContainer /*container*/, const VideoRenderRequest& request) {
  if (request.resume || request.resumeAnyway) {
    const std::string flag = request.resumeAnyway ? "--resume-anyway" : "--resume";
    throw Error(SourceLoc{flag, 0, 0},
                flag +
                    " does not apply to videos: a video is encoded in one run and has no "
                    "frames on disk to resume; render frames (-o out/frame_####.png " +
                    flag + "), then encode them, to resume a long render");
  }
  if (request.shard)
    throw Error(SourceLoc{"--shard", 0, 0},
                "--shard does not apply to videos: a video is encoded in one run; render "
                "shards of frames (-o out/frame_####.png --shard K/N) instead, then encode them");
  if (request.plan && *request.plan > 1)
    throw Error(SourceLoc{"--plan", 0, 0},
                "--plan " + std::to_string(*request.plan) +
                    " does not apply to videos: a video is encoded in one run, not in shards; "
                    "--plan 1 estimates its time");
  if (std::filesystem::exists(request.output) && !request.overwrite)
    throw Error(SourceLoc{request.output, 0, 0},
                "the video exists already; use --overwrite to replace it");
  image::findFfmpeg();
}

std::vector<std::string> videoAndFrameFiles(const std::string& video,
                                            std::vector<std::string> frameFiles) {
  if (!video.empty()) frameFiles.insert(frameFiles.begin(), video);
  return frameFiles;
}

void checkNotVideoOptions(const VideoRenderRequest& request) {
  if (request.crf)
    throw Error(SourceLoc{"--crf", 0, 0},
                "--crf applies to videos only (-o ending in .mp4, .mov or .webm)");
  if (!request.keepFrames.empty())
    throw Error(SourceLoc{"--keep-frames", 0, 0},
                "--keep-frames applies to videos only (-o ending in .mp4, .mov or .webm); "
                "frames are kept anyway");
  if (request.fps)
    throw Error(SourceLoc{"--fps", 0, 0},
                "--fps applies to videos only (-o ending in .mp4, .mov or .webm); frames take "
                "their times from the path");
}

}  // namespace flypath::app
