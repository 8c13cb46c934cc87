#pragma once
/// `fivelink merge DIR1 … DIRN --out DIR`: join the folders of
/// `fivelink sweep --shard K/N` into the results.csv the single-machine run
/// writes, byte for byte, plus its summary.json and a sweep.json (shard 1/1).
#include <string>
#include <vector>

#include "harness/sweep.h"

namespace fivelink::harness {

/// Reads DIR/sweep.json and DIR/results.csv of each folder. Throws
/// std::runtime_error when the manifests disagree (name, hash, seed, total,
/// params, shard count), a row sits in the wrong shard, or an index in
/// [0, total) is missing or appears more than once (naming the index and the
/// folders).
SweepOutcome mergeShards(const std::vector<std::string>& dirs);

/// mergeShards() then the outputs into out_dir, which follows the folder
/// rules of sweep_folder.h (locked; another sweep's folder is refused).
SweepOutcome mergeShardsTo(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace fivelink::harness
