#pragma once

// Output file names of a sequence: "out/frame_####.exr" or "out/frame_%04d.exr".

#include <string>

#include "core/source_loc.h"

namespace flypath::sequence {

// A parsed output pattern. The frame number placeholder is either a run of '#' (any length:
// the number zero-padded to that many characters) or one printf-style integer conversion,
// %d or %0Nd (%% is a literal %; no other conversion is allowed). Exactly one placeholder.
// Padding follows printf for both spellings: "####" and "%04d" give 0007, 12345 (a number
// wider than the padding just grows) and -007 (the sign counts toward the width).
class FramePattern {
 public:
  enum class Placeholder { Required, Optional };

  // Throws Error located at `loc` when the pattern has several placeholders, an unsupported %
  // conversion, or (unless `placeholder` is Optional) none.
  explicit FramePattern(std::string pattern, const SourceLoc& loc = SourceLoc{"--output", 0, 0},
                        Placeholder placeholder = Placeholder::Required);

  // The file name of frame `frame` (its number in `flypath sample`); without a placeholder,
  // the one file name the pattern is (a single frame: `--frames 40 -o still.png`).
  std::string fileName(int frame) const;

  const std::string& pattern() const { return pattern_; }
  bool hasPlaceholder() const { return hasPlaceholder_; }

  // Throws the error a pattern without a placeholder gets when it must have one (it names
  // several frames), located at `loc`; does nothing when it has one.
  void requirePlaceholder(const SourceLoc& loc = SourceLoc{"--output", 0, 0}) const;

 private:
  std::string pattern_;
  std::string prefix_;  // text before the placeholder, %% already turned into %
  std::string suffix_;  // text after it
  int width_ = 0;       // minimum number of characters of the number, sign included
  bool hasPlaceholder_ = false;
};

// FramePattern(pattern).fileName(frame).
std::string frameFileName(const std::string& pattern, int frame);

}  // namespace flypath::sequence
