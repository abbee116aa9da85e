#pragma once

// Pieces several commands share: option parsing, durations, and the path warnings.

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "path/camera_path.h"
#include "path/frame_sampler.h"

namespace flypath::app {

// "1280x720" -> (1280, 720), at least minWidth x minHeight and at most maxSide each way.
// Throws Error located at `option`, naming the allowed sizes.
std::pair<int, int> parseImageSize(const std::string& text, const std::string& option, int maxSide,
                                   int minWidth = 1, int minHeight = 1);

// A CLI11 check for a whole-number option from lo to hi whose message says what is wrong and
// what is allowed ("--count: 'x' is not a whole number; give one from 1 to 1024"), where
// CLI::Range would call a word "not in range".
CLI::Validator wholeNumber(long long lo, long long hi);

// The same for a number above 0 and at most hi ("--fps: '0' is not a number above 0; give one
// up to 1000").
CLI::Validator positiveNumber(double hi);

// Every command's output folder, before any work (core/output_folder.h): the folders of
// `files` are created when missing (mkdir -p) and checked, once per folder, to take a file; a
// created folder is reported on stderr once ("created the folder out/frames"), unless
// `quiet`. Throws IoError (exit 1) when one cannot be a folder (a file in the way, no
// permission), leaving nothing behind. Call it after the inputs are checked (bad input
// creates no folder) and before the first expensive step.
void prepareOutputFolders(const std::vector<std::string>& files, bool quiet);

// "12.3s", "4m05s", "1h02m03s".
std::string formatDuration(double seconds);

// Warnings on stderr about frames where a fallback fired (vanishing velocity) or the gaze
// jumps, located at the curve (or the look-at point) in the path file.
void warnAboutFallbacks(const path::SampledPath& sampled, const path::CameraPath& path);

}  // namespace flypath::app
