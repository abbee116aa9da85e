#pragma once

// The frames a render writes, from the --frames option.

#include <string_view>
#include <vector>

#include "core/source_loc.h"

namespace flypath::sequence {

// Parses a frame list: comma-separated items, each a frame number N, an inclusive range A-B,
// or a stepped range A-BxS (A, A+S, A+2S, ... up to B; step S > 0), e.g. "1-240",
// "1-240x4", "5,10,20-30". Spaces are allowed around numbers and separators. Frame numbers
// are those of `flypath sample`: 0 ... frameCount-1 (both ends of every range must lie
// inside). The result is sorted and without duplicates, so overlapping items are harmless.
//
// Throws Error, located at `loc` (the option), with one diagnostic per bad item: the item
// and the allowed syntax, or the path's valid frame range.
std::vector<int> parseFrameList(std::string_view text, int frameCount,
                                const SourceLoc& loc = SourceLoc{"--frames", 0, 0});

// Every frame of a path: 0 ... frameCount-1 (the default when --frames is not given).
std::vector<int> allFrames(int frameCount);

// `count` (>= 1) frames evenly spaced over 0 ... frameCount-1, for a contact sheet: all
// frames if count >= frameCount, else round(i (frameCount-1) / (count-1)) for i = 0 ...
// count-1 (the first and the last frame among them, ascending and distinct), or the middle
// frame (frameCount-1) / 2 for a count of 1.
std::vector<int> evenlySpacedFrames(int frameCount, int count);

}  // namespace flypath::sequence
