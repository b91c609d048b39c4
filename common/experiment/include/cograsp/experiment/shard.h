#pragma once
/// @file Independent shards of one experiment (e.g. Slurm array jobs): which
/// trials shard K of N runs, where it writes, and merging the shards' results
/// into the experiment's own folder for the report.

#include <string>
#include <vector>

#include "cograsp/experiment/experiment.h"
#include "cograsp/planning/result.h"

namespace cograsp {

/// Shard @c index of @c count, 1-based (Slurm's `--array=1-N` ids).
struct Shard {
  int index = 1;
  int count = 1;
};

/// Parses "K/N" with 1 <= K <= N. @throws ExperimentError naming @p source
/// (e.g. "--shard") and the text.
Shard ParseShard(const std::string& text, const std::string& source);

/// The shard's folder inside the experiment's output folder: OUT/shards/K-of-N.
std::string ShardDirectory(const std::string& out_dir, const Shard& shard);

/// The trials shard @p shard runs, in expansion order. Trials that differ only
/// in their method form one unit (they share the pre-planning, the observation
/// draws and GO, so a shard computes those once); units are dealt to the shards
/// in turn, in the order of their first trial. Every trial is in exactly one
/// shard of a given count.
std::vector<PlannedTrial> SelectShard(const std::vector<PlannedTrial>& trials, const Shard& shard);

/// What MergeShards did.
struct MergeSummary {
  int shards = 0;         ///< shard folders with a results.jsonl.
  int records_added = 0;  ///< records appended to OUT/results.jsonl.
  int folders_moved = 0;  ///< trial folders moved up into OUT/.
};

/// Appends every record of OUT/shards/*/results.jsonl that OUT/results.jsonl
/// does not hold yet (so merging twice adds nothing), and moves each shard's
/// trial folders (OUT/shards/K-of-N/<trial>/, written by DDS runs) to
/// OUT/<trial>/ unless that exists already (then it stays, with a log line).
/// A shard's torn line is skipped with a log line. No OUT/shards: nothing.
MergeSummary MergeShards(const std::string& out_dir, const JournalLog& log);

}  // namespace cograsp
