#include "app/command_support.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <set>
#include <system_error>

#include <fmt/format.h>

#include "app/diagnostics_output.h"
#include "app/sample_table.h"
#include "core/error.h"
#include "core/output_folder.h"

namespace flypath::app {

std::pair<int, int> parseImageSize(const std::string& text, const std::string& option, int maxSide,
                                   int minWidth, int minHeight) {
  int width = 0, height = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 ||
      (x != 'x' && x != 'X') || width < minWidth || height < minHeight || width > maxSide ||
      height > maxSide) {
    const std::string allowed =
        minWidth == 1 && minHeight == 1
            ? fmt::format("each from 1 to {}", maxSide)
            : fmt::format("from {}x{} to {} each way", minWidth, minHeight, maxSide);
    throw Error(
        SourceLoc{option, 0, 0},
        fmt::format("'{}' is not a size; give WIDTHxHEIGHT, e.g. 1280x720, {}", text, allowed));
  }
  return {width, height};
}

CLI::Validator wholeNumber(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        long long value = 0;
        const char* end = text.data() + text.size();
        const auto [last, error] = std::from_chars(text.data(), end, value);
        if (error == std::errc::result_out_of_range ||
            (error == std::errc() && last == end && (value < lo || value > hi)))
          return fmt::format("{} is out of range; give a whole number from {} to {}", text, lo, hi);
        if (error != std::errc() || last != end)
          return fmt::format("'{}' is not a whole number; give one from {} to {}", text, lo, hi);
        return {};
      },
      fmt::format("[{} - {}]", lo, hi));
}

CLI::Validator positiveNumber(double hi) {
  return CLI::Validator(
      [hi](std::string& text) -> std::string {
        double value = 0;
        const char* end = text.data() + text.size();
        const auto [last, error] = std::from_chars(text.data(), end, value);
        if (error != std::errc() || last != end || !(value > 0) || value > hi)
          return fmt::format("'{}' is not a number above 0; give one up to {}", text, hi);
        return {};
      },
      fmt::format("(0 - {}]", hi));
}

void prepareOutputFolders(const std::vector<std::string>& files, bool quiet) {
  std::set<std::string> created;         // the innermost folder each call created, reported once
  std::vector<std::string> all;          // every folder created, outermost first
  std::set<std::filesystem::path> seen;  // one check per folder (a render's frames share one)
  try {
    for (const std::string& file : files) {
      if (!seen.insert(std::filesystem::path(file).parent_path()).second) continue;
      const PreparedFolder prepared = flypath::prepareOutputFolder(file);
      if (!prepared.created.empty()) created.insert(prepared.folder);
      all.insert(all.end(), prepared.created.begin(), prepared.created.end());
    }
  } catch (...) {
    // Nothing left behind: the folders of the files before the failing one go too.
    for (auto it = all.rbegin(); it != all.rend(); ++it) {
      std::error_code ignored;
      std::filesystem::remove(*it, ignored);
    }
    throw;
  }
  if (quiet || created.empty()) return;
  if (created.size() == 1)
    std::fprintf(stderr, "created the folder %s\n", created.begin()->c_str());
  else
    std::fprintf(stderr, "created %zu folders, %s ... %s\n", created.size(),
                 created.begin()->c_str(), created.rbegin()->c_str());
}

std::string formatDuration(double seconds) {
  const int total = static_cast<int>(seconds + 0.5);
  if (total >= 3600)
    return fmt::format("{}h{:02}m{:02}s", total / 3600, total / 60 % 60, total % 60);
  if (total >= 60) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{:.1f}s", seconds);
}

void warnAboutFallbacks(const path::SampledPath& sampled, const path::CameraPath& path) {
  const path::PathSummary& s = sampled.summary;
  if (!s.velocityFallbackFrames.empty())
    printWarning(path.source.curve, "the velocity vanishes at frame(s) " +
                                        frameList(s.velocityFallbackFrames) +
                                        "; the gaze there is the limit direction of the motion");
  if (!s.gazeJumpFrames.empty())
    printWarning(path.camera.lookAt ? path.source.lookAt : path.source.curve,
                 "the gaze turns more than " + std::to_string(int(path::kGazeJumpDegrees)) +
                     " degrees from the previous frame at frame(s) " + frameList(s.gazeJumpFrames) +
                     (path.camera.lookAt ? " (the camera passes close to its look-at point)"
                                         : " (a cusp or a sharp turn in the curve)"));
  if (!s.targetReachedFrames.empty())
    printWarning(path.source.lookAt, "the camera reaches its look-at target at frame(s) " +
                                         frameList(s.targetReachedFrames) +
                                         "; it looks along its motion there");
}

}  // namespace flypath::app
