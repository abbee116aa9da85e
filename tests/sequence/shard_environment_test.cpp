#include "sequence/shard_environment.h"

#include <map>
#include <string>

#include <gtest/gtest.h>

#include "sequence_test_support.h"

namespace flypath::sequence {
namespace {

using testing::errorText;

EnvironmentLookup environment(std::map<std::string, std::string> values) {
  return [values](const std::string& name) -> std::optional<std::string> {
    const auto found = values.find(name);
    if (found == values.end()) return std::nullopt;
    return found->second;
  };
}

void expectShard(const Shard& shard, int index, int count) {
  EXPECT_EQ(shard.index, index);
  EXPECT_EQ(shard.count, count);
}

TEST(ShardFromEnvironment, SlurmArrayFromZeroOneOrStepped) {
  // sbatch --array=0-7: tasks 0 ... 7, MIN 0.
  expectShard(shardFromEnvironment(environment({{"SLURM_ARRAY_TASK_ID", "0"},
                                                {"SLURM_ARRAY_TASK_COUNT", "8"},
                                                {"SLURM_ARRAY_TASK_MIN", "0"}}),
                                   std::nullopt),
              1, 8);
  // --array=1-8: task 8 is the last shard.
  expectShard(shardFromEnvironment(environment({{"SLURM_ARRAY_TASK_ID", "8"},
                                                {"SLURM_ARRAY_TASK_COUNT", "8"},
                                                {"SLURM_ARRAY_TASK_MIN", "1"}}),
                                   std::nullopt),
              8, 8);
  // --array=0-46:2 (24 tasks): task 10 is the sixth.
  expectShard(shardFromEnvironment(environment({{"SLURM_ARRAY_TASK_ID", "10"},
                                                {"SLURM_ARRAY_TASK_COUNT", "24"},
                                                {"SLURM_ARRAY_TASK_MIN", "0"},
                                                {"SLURM_ARRAY_TASK_STEP", "2"}}),
                                   std::nullopt),
              6, 24);
  // Without MIN, arrays count from 0; a matching --shard-count is fine.
  expectShard(shardFromEnvironment(
                  environment({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}), 4),
              4, 4);
}

TEST(ShardFromEnvironment, KubernetesIndexIsZeroBasedWithACount) {
  expectShard(shardFromEnvironment(environment({{"JOB_COMPLETION_INDEX", "0"}}), 3), 1, 3);
  expectShard(
      shardFromEnvironment(
          environment({{"JOB_COMPLETION_INDEX", "2"}, {"FLYPATH_SHARD_COUNT", "3"}}), std::nullopt),
      3, 3);
}

TEST(ShardFromEnvironment, GnuParallelSequenceIsOneBased) {
  expectShard(shardFromEnvironment(environment({{"PARALLEL_SEQ", "5"}}), 6), 5, 6);
  expectShard(shardFromEnvironment(
                  environment({{"PARALLEL_SEQ", "1"}, {"FLYPATH_SHARD_COUNT", "2"}}), std::nullopt),
              1, 2);
}

TEST(ShardFromEnvironment, SlurmComesFirst) {
  expectShard(shardFromEnvironment(environment({{"SLURM_ARRAY_TASK_ID", "1"},
                                                {"SLURM_ARRAY_TASK_COUNT", "2"},
                                                {"PARALLEL_SEQ", "1"}}),
                                   std::nullopt),
              2, 2);
}

TEST(ShardFromEnvironment, ErrorsNameTheVariables) {
  EXPECT_EQ(errorText([] { shardFromEnvironment(environment({}), std::nullopt); }),
            "--shard: error: --shard auto found none of SLURM_ARRAY_TASK_ID (a Slurm job "
            "array), JOB_COMPLETION_INDEX (a Kubernetes indexed Job) or PARALLEL_SEQ (GNU "
            "parallel) in the environment; run it as a task of one of those, or give --shard "
            "K/N");
  EXPECT_EQ(errorText([] {
              shardFromEnvironment(environment({{"JOB_COMPLETION_INDEX", "2"}}), std::nullopt);
            }),
            "--shard: error: --shard auto: JOB_COMPLETION_INDEX=2 is set but "
            "FLYPATH_SHARD_COUNT is not; give --shard-count N or set FLYPATH_SHARD_COUNT to the "
            "number of tasks");
  EXPECT_EQ(errorText([] {
              shardFromEnvironment(environment({{"PARALLEL_SEQ", "7"}}), 6);
            }),
            "--shard: error: --shard auto: PARALLEL_SEQ=7, --shard-count 6 gives shard 7 of 6; "
            "it must be 1 ... 6");
  EXPECT_EQ(errorText([] {
              shardFromEnvironment(
                  environment({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}),
                  std::nullopt);
            }),
            "--shard: error: --shard auto: SLURM_ARRAY_TASK_ID='x' is not a whole number");
  EXPECT_EQ(errorText([] {
              shardFromEnvironment(environment({{"SLURM_ARRAY_TASK_ID", "3"}}), std::nullopt);
            }),
            "--shard: error: --shard auto: SLURM_ARRAY_TASK_ID=3 is set but "
            "SLURM_ARRAY_TASK_COUNT is not; submit with sbatch --array (Slurm sets both for "
            "every task of a job array)");
  EXPECT_EQ(errorText([] {
              shardFromEnvironment(
                  environment({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}), 5);
            }),
            "--shard: error: --shard auto: --shard-count 5 disagrees with "
            "SLURM_ARRAY_TASK_ID=3, SLURM_ARRAY_TASK_COUNT=4");
}

}  // namespace
}  // namespace flypath::sequence
