#include "sequence/frame_list.h"

#include <charconv>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>

#include <climits>

#include "core/error.h"

namespace flypath::sequence {

namespace {

constexpr const char* kSyntax =
    "use N, A-B or A-BxS (step S > 0) separated by commas, e.g. 5,10,20-30 or 1-240x4";

bool isSpace(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

// One number as written: its digits (for messages) and its value, saturated at LLONG_MAX so
// an absurdly long number is reported as outside the path rather than wrapping around.
struct Number {
  std::string digits;
  long long value = 0;
};

// A cursor over one item of the list.
class ItemScanner {
 public:
  explicit ItemScanner(std::string_view text) : text_(text) {}

  void skipSpaces() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
  }
  bool atEnd() {
    skipSpaces();
    return pos_ == text_.size();
  }
  bool accept(char a, char b = '\0') {
    skipSpaces();
    if (pos_ < text_.size() && (text_[pos_] == a || (b != '\0' && text_[pos_] == b))) {
      ++pos_;
      return true;
    }
    return false;
  }
  std::optional<Number> number() {
    skipSpaces();
    const size_t begin = pos_;
    while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
    if (pos_ == begin) return std::nullopt;
    Number n;
    n.digits = std::string(text_.substr(begin, pos_ - begin));
    const auto [end, code] =
        std::from_chars(n.digits.data(), n.digits.data() + n.digits.size(), n.value);
    (void)end;
    if (code == std::errc::result_out_of_range) n.value = LLONG_MAX;
    return n;
  }

 private:
  std::string_view text_;
  size_t pos_ = 0;
};

// An item parsed: first-last with step (a single frame is first == last, step 1).
struct Item {
  Number first, last;
  long long step = 1;
};

std::optional<Item> parseItem(std::string_view text) {
  ItemScanner scan(text);
  Item item;
  std::optional<Number> first = scan.number();
  if (!first) return std::nullopt;
  item.first = *first;
  item.last = *first;
  if (scan.accept('-')) {
    std::optional<Number> last = scan.number();
    if (!last) return std::nullopt;
    item.last = *last;
    if (scan.accept('x', 'X')) {
      std::optional<Number> step = scan.number();
      if (!step) return std::nullopt;
      item.step = step->value;
    }
  }
  if (!scan.atEnd()) return std::nullopt;
  return item;
}

}  // namespace

std::vector<int> parseFrameList(std::string_view text, int frameCount, const SourceLoc& loc) {
  std::vector<Diagnostic> problems;
  auto problem = [&](std::string message) { problems.push_back({loc, std::move(message)}); };
  const std::string validRange =
      frameCount > 0 ? "the path's frames 0-" + std::to_string(frameCount - 1) : "";

  if (trim(text).empty()) throw Error(loc, std::string("the frame list is empty; ") + kSyntax);
  if (frameCount <= 0) throw Error(loc, "the path has no frames");

  // Marks rather than a list of numbers: sorted and unique by construction, and bounded by
  // the path's length however many items overlap.
  std::vector<char> selected(static_cast<size_t>(frameCount), 0);
  bool reportedEmptyItem = false;
  size_t begin = 0;
  while (begin <= text.size()) {
    size_t end = text.find(',', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view itemText = trim(text.substr(begin, end - begin));
    begin = end + 1;

    if (itemText.empty()) {
      // "1,,2" or a trailing comma: one report for the whole list is enough.
      if (!reportedEmptyItem)
        problem("the frame list '" + std::string(text) + "' has an empty item; " + kSyntax);
      reportedEmptyItem = true;
      continue;
    }
    const std::string quoted = "'" + std::string(itemText) + "'";
    const std::optional<Item> item = parseItem(itemText);
    if (!item) {
      problem(quoted + " is not a frame number or range; " + kSyntax);
      continue;
    }
    if (item->first.value > item->last.value) {
      problem("the range " + quoted + " runs backwards; write the first frame first, as in " +
              item->last.digits + "-" + item->first.digits);
      continue;
    }
    if (item->step <= 0) {
      problem("the step of " + quoted + " is 0; the step must be at least 1");
      continue;
    }
    const bool isRange = itemText.find('-') != std::string_view::npos;
    const Number* outside = item->first.value >= frameCount  ? &item->first
                            : item->last.value >= frameCount ? &item->last
                                                             : nullptr;
    if (outside) {
      problem("frame " + outside->digits + (isRange ? " in " + quoted : std::string()) +
              " is outside " + validRange);
      continue;
    }
    // Both ends are inside [0, frameCount); the step may be huge, so never step past the end.
    for (long long f = item->first.value;; f += item->step) {
      selected[static_cast<size_t>(f)] = 1;
      if (item->last.value - f < item->step) break;
    }
  }
  if (!problems.empty()) throw Error(std::move(problems));

  std::vector<int> frames;
  for (int f = 0; f < frameCount; ++f)
    if (selected[static_cast<size_t>(f)]) frames.push_back(f);
  return frames;
}

std::vector<int> allFrames(int frameCount) {
  std::vector<int> frames(static_cast<size_t>(frameCount > 0 ? frameCount : 0));
  std::iota(frames.begin(), frames.end(), 0);
  return frames;
}

std::vector<int> evenlySpacedFrames(int frameCount, int count) {
  if (count >= frameCount) return allFrames(frameCount);
  if (count <= 1) return {(frameCount - 1) / 2};
  std::vector<int> frames;
  // Consecutive picks differ by (frameCount-1)/(count-1) > 1 before rounding, so rounding
  // keeps them distinct.
  for (int i = 0; i < count; ++i)
    frames.push_back(
        static_cast<int>(std::lround(static_cast<double>(i) * (frameCount - 1) / (count - 1))));
  return frames;
}

}  // namespace flypath::sequence
