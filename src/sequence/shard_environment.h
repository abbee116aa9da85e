#pragma once

// --shard auto: the shard of this process read from the environment a render farm gives
// each of its tasks, so one command line serves every task of a job.

#include <functional>
#include <optional>
#include <string>

#include "core/source_loc.h"
#include "sequence/shard.h"

namespace flypath::sequence {

// Looks up an environment variable (std::getenv in the program; a map in tests).
using EnvironmentLookup = std::function<std::optional<std::string>(const std::string& name)>;

// The process environment.
EnvironmentLookup processEnvironment();

// The shard of this task, from the first of these that is set:
// - a Slurm job array: SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT, and SLURM_ARRAY_TASK_MIN
//   and SLURM_ARRAY_TASK_STEP when set (default 0 and 1): K = (ID - MIN) / STEP + 1 of
//   N = COUNT (so --array=0-23, 1-24 and 0-46:2 all work);
// - a Kubernetes indexed Job: JOB_COMPLETION_INDEX (0-based): K = index + 1;
// - GNU parallel: PARALLEL_SEQ (the job's 1-based sequence number): K = PARALLEL_SEQ.
// For the last two N is `shardCount` (--shard-count), else FLYPATH_SHARD_COUNT. A given
// --shard-count must agree with SLURM_ARRAY_TASK_COUNT. Throws Error located at `loc` naming
// the variables read and their values when they are missing, not whole numbers, or give K
// outside 1 ... N.
Shard shardFromEnvironment(const EnvironmentLookup& environment, std::optional<int> shardCount,
                           const SourceLoc& loc = SourceLoc{"--shard", 0, 0});

// "SLURM_ARRAY_TASK_ID=3, SLURM_ARRAY_TASK_COUNT=8": where shardFromEnvironment found the
// shard, for the render's progress line; empty when none of the variables is set.
std::string shardEnvironmentSource(const EnvironmentLookup& environment);

}  // namespace flypath::sequence
