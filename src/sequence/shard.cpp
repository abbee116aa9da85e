#include "sequence/shard.h"

#include <charconv>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace flypath::sequence {

namespace {

std::string_view trimBlanks(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

// A whole-text non-negative int, or nothing (signs, other characters, overflow).
std::optional<int> parseCount(std::string_view text) {
  text = trimBlanks(text);
  if (text.empty() || text.front() < '0' || text.front() > '9') return std::nullopt;
  int value = 0;
  const auto [end, code] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (code != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

Shard parseShard(std::string_view text, const SourceLoc& loc) {
  const std::string quoted = "'" + std::string(trimBlanks(text)) + "'";
  const size_t slash = text.find('/');
  const std::optional<int> index =
      slash == std::string_view::npos ? std::nullopt : parseCount(text.substr(0, slash));
  const std::optional<int> count =
      slash == std::string_view::npos ? std::nullopt : parseCount(text.substr(slash + 1));
  if (!index || !count)
    throw Error(loc, quoted +
                         " is not a shard; use K/N (the K-th of N parts, 1 <= K <= N), "
                         "e.g. 2/4");
  if (*count < 1)
    throw Error(loc, "the shard " + quoted + " has N = 0 parts; N must be at least 1");
  if (*index < 1 || *index > *count)
    throw Error(loc, "the shard " + quoted + " does not exist; K must be from 1 to " +
                         std::to_string(*count));
  return Shard{*index, *count};
}

std::vector<int> selectShard(const std::vector<int>& frames, const Shard& shard) {
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    throw std::invalid_argument("selectShard: shard " + std::to_string(shard.index) + "/" +
                                std::to_string(shard.count) + " does not exist");
  std::vector<int> selected;
  // Position i goes to shard (i mod N) + 1, so shard K takes positions K-1, K-1+N, ...
  for (size_t i = static_cast<size_t>(shard.index - 1); i < frames.size();
       i += static_cast<size_t>(shard.count))
    selected.push_back(frames[i]);
  return selected;
}

}  // namespace flypath::sequence
