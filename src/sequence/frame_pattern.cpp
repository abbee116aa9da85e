#include "sequence/frame_pattern.h"

#include <algorithm>
#include <string_view>
#include <utility>

#include "core/error.h"

namespace flypath::sequence {

namespace {

// Longer padding could never be a file name (255 bytes on Linux file systems); the limit
// also keeps an absurd %0Nd from overflowing.
constexpr int kMaxWidth = 255;

}  // namespace

FramePattern::FramePattern(std::string pattern, const SourceLoc& loc, Placeholder placeholderRule)
    : pattern_(std::move(pattern)) {
  const std::string quoted = "'" + pattern_ + "'";
  int placeholders = 0;
  std::string* literal = &prefix_;  // where literal text goes: before, then after the number
  auto placeholder = [&](long long width) {
    if (width > kMaxWidth)
      throw Error(loc, "the frame number padding in the output pattern " + quoted +
                           " is longer than a file name may be (at most " +
                           std::to_string(kMaxWidth) + " characters)");
    ++placeholders;
    if (placeholders == 1) width_ = static_cast<int>(width);
    literal = &suffix_;
  };

  for (size_t i = 0; i < pattern_.size();) {
    const char c = pattern_[i];
    if (c == '#') {
      size_t end = i;
      while (end < pattern_.size() && pattern_[end] == '#') ++end;
      placeholder(static_cast<long long>(end - i));
      i = end;
    } else if (c == '%') {
      // %% is a literal; otherwise %d or %0Nd and nothing else (no space padding, no other
      // conversions, which would make the name depend on more than the frame number).
      if (i + 1 < pattern_.size() && pattern_[i + 1] == '%') {
        *literal += '%';
        i += 2;
        continue;
      }
      size_t end = i + 1;
      long long width = 0;
      bool valid = false;
      if (end < pattern_.size() && pattern_[end] == 'd') {
        valid = true;
      } else if (end < pattern_.size() && pattern_[end] == '0') {
        ++end;
        while (end < pattern_.size() && pattern_[end] >= '0' && pattern_[end] <= '9') {
          width = std::min<long long>(width * 10 + (pattern_[end] - '0'), kMaxWidth + 1);
          ++end;
        }
        valid = end < pattern_.size() && pattern_[end] == 'd';
      }
      if (!valid) {
        // Name the conversion as printf would read it: up to its conversion letter (past
        // flags, width and length modifiers such as the l of %ld).
        auto isLetter = [](char l) { return (l >= 'a' && l <= 'z') || (l >= 'A' && l <= 'Z'); };
        auto isLengthModifier = [](char l) {
          return std::string_view("hlLqjzt").find(l) != std::string_view::npos;
        };
        size_t last = i + 1;
        while (last < pattern_.size() &&
               (!isLetter(pattern_[last]) || isLengthModifier(pattern_[last])))
          ++last;
        const std::string conversion =
            pattern_.substr(i, last < pattern_.size() ? last - i + 1 : last - i);
        throw Error(loc, "the output pattern " + quoted + " has an unsupported conversion '" +
                             conversion +
                             "'; use %d or %0Nd for the frame number and %% for a literal %");
      }
      placeholder(width);
      i = end + 1;
    } else {
      *literal += c;
      ++i;
    }
  }

  hasPlaceholder_ = placeholders > 0;
  if (placeholderRule == Placeholder::Required) requirePlaceholder(loc);
  if (placeholders > 1)
    throw Error(loc, "the output pattern " + quoted + " has " + std::to_string(placeholders) +
                         " frame number placeholders; use exactly one (#### or %04d)");
}

void FramePattern::requirePlaceholder(const SourceLoc& loc) const {
  if (!hasPlaceholder_)
    throw Error(loc, "the output pattern '" + pattern_ +
                         "' has no frame number placeholder; use #### or %04d");
}

std::string FramePattern::fileName(int frame) const {
  if (!hasPlaceholder_) return prefix_;
  // printf's %0Nd: the sign, then zeros, then the digits, N characters in all at least.
  const long long value = frame;
  const std::string digits = std::to_string(value < 0 ? -value : value);
  const size_t signWidth = value < 0 ? 1 : 0;
  const size_t width = static_cast<size_t>(width_);
  const size_t zeros = digits.size() + signWidth < width ? width - digits.size() - signWidth : 0;
  return prefix_ + (value < 0 ? "-" : "") + std::string(zeros, '0') + digits + suffix_;
}

std::string frameFileName(const std::string& pattern, int frame) {
  return FramePattern(pattern).fileName(frame);
}

}  // namespace flypath::sequence
