// Merge shard folders of one sweep into the single-machine outputs, streaming.
#include "harness/sweep/merge.h"

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "harness/sweep/csv_reader.h"
#include "harness/sweep/sweep_folder.h"
#include "harness/sweep/sweep_output_stream.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

void expectSame(const std::string& what, const std::string& a, const std::string& b,
                const std::string& dir_a, const std::string& dir_b) {
  if (a != b)
    throw std::runtime_error("merge: " + dir_b + " is not a shard of the same sweep as " +
                             dir_a + ": " + what + " " + b + " != " + a);
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) {
    if (!out.empty()) out += ',';
    out += s;
  }
  return out;
}

std::string resultsOf(const std::string& dir) { return (fs::path(dir) / "results.csv").string(); }

/// The shard folders after the first pass: agreeing manifests, every row in
/// its shard and in index order, every index present.
struct CheckedShards {
  SweepManifest merged;                ///< shard 1/1, runs = total
  std::vector<std::string> columns;    ///< the merged results.csv header
  std::map<int, std::string> dir_of;   ///< shard k → folder (every k that holds an index)
  int shard_count = 1;                 ///< N
};

CheckedShards checkShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::invalid_argument("merge: no shard folders given");
  std::vector<SweepManifest> manifests;
  for (const auto& d : dirs) manifests.push_back(SweepManifest::read(d));
  const SweepManifest& first = manifests.front();
  CheckedShards out;
  for (size_t i = 0; i < manifests.size(); ++i) {
    const auto& m = manifests[i];
    expectSame("name", first.name, m.name, dirs[0], dirs[i]);
    expectSame("hash", hashHex(first.hash), hashHex(m.hash), dirs[0], dirs[i]);
    expectSame("seed", std::to_string(first.seed), std::to_string(m.seed), dirs[0], dirs[i]);
    expectSame("total", std::to_string(first.total), std::to_string(m.total), dirs[0], dirs[i]);
    expectSame("params", join(first.params), join(m.params), dirs[0], dirs[i]);
    expectSame("shard count N", std::to_string(first.shard.n), std::to_string(m.shard.n),
               dirs[0], dirs[i]);
    if (!out.dir_of.emplace(m.shard.k, dirs[i]).second)
      throw std::runtime_error("merge: shard " + m.shard.str() + " is given twice (" + dirs[i] +
                               ")");
  }
  out.merged = first;
  out.merged.shard = ShardSpec{};
  out.merged.runs = first.total;
  out.shard_count = first.shard.n;
  const std::vector<std::string> fixed = fixedColumns(first.params);
  const int64_t n = first.shard.n;

  ColumnUnion columns;
  int64_t missing = first.total;  // the lowest index no shard holds
  for (int k = 1; k <= n && k - 1 < missing; ++k)
    if (!out.dir_of.count(k)) missing = k - 1;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const ShardSpec& shard = manifests[i].shard;
    ResultRowReader reader(resultsOf(dirs[i]), fixed);
    ResultRow row;
    int64_t rows = 0, expected = shard.k - 1;  // the shard's next index
    bool gap = false;
    while (reader.next(row)) {
      if (row.index < 0 || row.index >= first.total)
        throw std::runtime_error("merge: " + dirs[i] + ": index " + std::to_string(row.index) +
                                 " is outside [0, " + std::to_string(first.total) + ")");
      if (!shard.contains(row.index))
        throw std::runtime_error("merge: " + dirs[i] + ": index " + std::to_string(row.index) +
                                 " does not belong to shard " + shard.str());
      if (row.index < expected) {
        if (row.index == expected - n)
          throw std::runtime_error("merge: index " + std::to_string(row.index) +
                                   " appears twice (" + dirs[i] + " and " + dirs[i] + ")");
        throw std::runtime_error("merge: " + dirs[i] + ": index " + std::to_string(row.index) +
                                 " comes after index " + std::to_string(expected - n) +
                                 " (results.csv rows must be in index order)");
      }
      if (row.index > expected && !gap) {
        missing = std::min(missing, expected);
        gap = true;
      }
      expected = row.index + n;
      ++rows;
      columns.add(row);
    }
    if (!gap && expected < first.total) missing = std::min(missing, expected);
    if (rows != manifests[i].runs)
      throw std::runtime_error("merge: " + dirs[i] + " holds " + std::to_string(rows) +
                               " rows, its sweep.json says " + std::to_string(manifests[i].runs));
  }
  if (missing < first.total)
    throw std::runtime_error("merge: index " + std::to_string(missing) + " is missing (shard " +
                             std::to_string(missing % n + 1) + "/" + std::to_string(n) +
                             " was not given or is incomplete)");
  out.columns = columns.columns(fixed);
  return out;
}

/// Second pass: run i comes from shard i % N + 1, one row at a time.
StreamedOutputs mergeRows(const CheckedShards& shards, const std::string& dir, bool keep_rows) {
  const SweepManifest& m = shards.merged;
  const std::vector<std::string> fixed = fixedColumns(m.params);
  // [k − 1]; a shard whose indices all lie beyond the total may be absent.
  std::vector<std::unique_ptr<ResultRowReader>> readers(static_cast<size_t>(shards.shard_count));
  for (const auto& [k, d] : shards.dir_of)
    readers[static_cast<size_t>(k - 1)] = std::make_unique<ResultRowReader>(resultsOf(d), fixed);
  SweepOutputStream out(dir, m, shards.columns, keep_rows);
  ResultRow row;
  for (int64_t index = 0; index < m.total; ++index) {
    const auto k = static_cast<size_t>(index % shards.shard_count);
    if (!readers[k]->next(row) || row.index != index)
      throw std::runtime_error("merge: " + shards.dir_of.at(static_cast<int>(k) + 1) +
                               ": results.csv changed while it was merged");
    out.add(std::move(row));
  }
  StreamedOutputs done;
  done.summary = out.finish();
  done.rows = out.rows();
  done.table = std::move(out.table());
  return done;
}

SweepOutcome outcomeOf(const SweepManifest& manifest, StreamedOutputs done) {
  SweepOutcome out;
  out.manifest = manifest;
  out.table = std::move(done.table);
  out.summary = std::move(done.summary);
  out.runs = done.rows;
  return out;
}

}  // namespace

SweepOutcome mergeShards(const std::vector<std::string>& dirs) {
  const CheckedShards shards = checkShards(dirs);
  return outcomeOf(shards.merged, mergeRows(shards, "", true));
}

SweepOutcome mergeShardsTo(const std::vector<std::string>& dirs, const std::string& out_dir) {
  const CheckedShards shards = checkShards(dirs);
  // Same folder rules as a sweep: locked, and never over another sweep.
  SweepFolder folder(out_dir, shards.merged, SweepFolderMode{});
  StreamedOutputs done = mergeRows(shards, folder.dir(), false);
  folder.removeJournalAndUnlock();
  return outcomeOf(shards.merged, std::move(done));
}

}  // namespace fivelink::harness
