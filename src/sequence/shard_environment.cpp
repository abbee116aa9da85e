#include "sequence/shard_environment.h"

#include <charconv>
#include <cstdlib>
#include <vector>

#include "core/error.h"

namespace flypath::sequence {

namespace {

// A whole-text integer (an optional leading '-'), or nothing.
std::optional<long long> parseWhole(const std::string& text) {
  long long value = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [stop, code] = std::from_chars(begin, end, value);
  if (text.empty() || code != std::errc() || stop != end) return std::nullopt;
  return value;
}

class Reader {
 public:
  Reader(const EnvironmentLookup& environment, const SourceLoc& loc)
      : environment_(environment), loc_(loc) {}

  bool has(const std::string& name) const { return environment_(name).has_value(); }

  // The whole-number value of `name`; absent, `fallback` if given, else an error.
  long long number(const std::string& name, std::optional<long long> fallback = std::nullopt) {
    const std::optional<std::string> text = environment_(name);
    if (!text) {
      if (fallback) return *fallback;
      throw Error(loc_, "--shard auto: " + seen() + (seen().empty() ? "" : " is set but ") + name +
                            " is not; " + hint_);
    }
    const std::optional<long long> value = parseWhole(*text);
    if (!value)
      throw Error(loc_, "--shard auto: " + name + "='" + *text + "' is not a whole number");
    read_.push_back(name + "=" + *text);
    return *value;
  }

  std::string seen() const {
    std::string text;
    for (const std::string& item : read_) text += (text.empty() ? "" : ", ") + item;
    return text;
  }
  void setHint(std::string hint) { hint_ = std::move(hint); }

 private:
  const EnvironmentLookup& environment_;
  SourceLoc loc_;
  std::vector<std::string> read_;
  std::string hint_;
};

Shard checked(long long index, long long count, const std::string& seen, const SourceLoc& loc) {
  if (count < 1 || count > 1'000'000)
    throw Error(loc, "--shard auto: " + seen + " gives " + std::to_string(count) +
                         " shards; there must be 1 to 1000000");
  if (index < 1 || index > count)
    throw Error(loc, "--shard auto: " + seen + " gives shard " + std::to_string(index) + " of " +
                         std::to_string(count) + "; it must be 1 ... " + std::to_string(count));
  return Shard{static_cast<int>(index), static_cast<int>(count)};
}

}  // namespace

EnvironmentLookup processEnvironment() {
  return [](const std::string& name) -> std::optional<std::string> {
    const char* value = std::getenv(name.c_str());
    if (!value) return std::nullopt;
    return std::string(value);
  };
}

Shard shardFromEnvironment(const EnvironmentLookup& environment, std::optional<int> shardCount,
                           const SourceLoc& loc) {
  Reader env(environment, loc);
  if (env.has("SLURM_ARRAY_TASK_ID")) {
    env.setHint("submit with sbatch --array (Slurm sets both for every task of a job array)");
    const long long id = env.number("SLURM_ARRAY_TASK_ID");
    const long long count = env.number("SLURM_ARRAY_TASK_COUNT");
    const long long min = env.number("SLURM_ARRAY_TASK_MIN", 0);
    const long long step = env.number("SLURM_ARRAY_TASK_STEP", 1);
    if (step < 1 || (id - min) % step != 0)
      throw Error(loc, "--shard auto: " + env.seen() +
                           " is not a task of an evenly stepped array; use --array=A-B or A-B:S");
    if (shardCount && *shardCount != count)
      throw Error(loc, "--shard auto: --shard-count " + std::to_string(*shardCount) +
                           " disagrees with " + env.seen());
    return checked((id - min) / step + 1, count, env.seen(), loc);
  }
  const char* indexName = env.has("JOB_COMPLETION_INDEX") ? "JOB_COMPLETION_INDEX"
                          : env.has("PARALLEL_SEQ")       ? "PARALLEL_SEQ"
                                                          : nullptr;
  if (!indexName)
    throw Error(loc,
                "--shard auto found none of SLURM_ARRAY_TASK_ID (a Slurm job array), "
                "JOB_COMPLETION_INDEX (a Kubernetes indexed Job) or PARALLEL_SEQ (GNU parallel) "
                "in the environment; run it as a task of one of those, or give --shard K/N");
  env.setHint("give --shard-count N or set FLYPATH_SHARD_COUNT to the number of tasks");
  const bool zeroBased = std::string(indexName) == "JOB_COMPLETION_INDEX";
  const long long index = env.number(indexName) + (zeroBased ? 1 : 0);
  const long long count =
      shardCount ? static_cast<long long>(*shardCount) : env.number("FLYPATH_SHARD_COUNT");
  std::string seen = env.seen();
  if (shardCount) seen += ", --shard-count " + std::to_string(*shardCount);
  return checked(index, count, seen, loc);
}

std::string shardEnvironmentSource(const EnvironmentLookup& environment) {
  std::string text;
  for (const char* name :
       {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN",
        "SLURM_ARRAY_TASK_STEP", "JOB_COMPLETION_INDEX", "PARALLEL_SEQ", "FLYPATH_SHARD_COUNT"})
    if (auto value = environment(name))
      text += (text.empty() ? "" : ", ") + std::string(name) + "=" + *value;
  return text;
}

}  // namespace flypath::sequence
