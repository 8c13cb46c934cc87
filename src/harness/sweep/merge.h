#pragma once
/// `fivelink merge DIR1 … DIRN --out DIR`: join the folders of
/// `fivelink sweep --shard K/N` into the results.csv the single-machine run
/// writes, byte for byte, plus its summary.json and a sweep.json (shard 1/1).
///
/// Streamed: every shard's results.csv is in index order, and run i is in
/// shard i % N + 1, so the merge reads the shards side by side (one open file
/// and one row each) and writes each row as it comes. A first pass checks
/// every shard and collects the column union, so a bad shard is refused
/// before the output folder is touched. Memory: the percentile arrays of the
/// summary (8 bytes per metric per completed run), not the rows.
#include <string>
#include <vector>

#include "harness/sweep/sweep.h"

namespace fivelink::harness {

/// Reads DIR/sweep.json and DIR/results.csv of each folder. Throws
/// std::runtime_error when the manifests disagree (name, hash, seed, total,
/// params, shard count), a row sits in the wrong shard, or an index in
/// [0, total) is missing or appears more than once (naming the index and the
/// folders).
/// The rows are kept in the outcome's table (mergeShardsTo keeps none).
SweepOutcome mergeShards(const std::vector<std::string>& dirs);

/// The same checks, then the outputs streamed into out_dir, which follows
/// the folder rules of sweep_folder.h (locked; another sweep's folder is
/// refused). The outcome's table holds no rows; its runs field counts them.
SweepOutcome mergeShardsTo(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace fivelink::harness
