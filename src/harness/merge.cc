// Merge shard folders of one sweep into the single-machine outputs.
#include "harness/merge.h"

#include "harness/sweep_folder.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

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

}  // namespace

SweepOutcome mergeShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::invalid_argument("merge: no shard folders given");
  std::vector<SweepManifest> manifests;
  for (const auto& d : dirs) manifests.push_back(SweepManifest::read(d));
  const SweepManifest& first = manifests.front();
  std::set<int> shard_ks;
  for (size_t i = 0; i < manifests.size(); ++i) {
    const auto& m = manifests[i];
    expectSame("name", first.name, m.name, dirs[0], dirs[i]);
    expectSame("hash", hashHex(first.hash), hashHex(m.hash), dirs[0], dirs[i]);
    expectSame("seed", std::to_string(first.seed), std::to_string(m.seed), dirs[0], dirs[i]);
    expectSame("total", std::to_string(first.total), std::to_string(m.total), dirs[0], dirs[i]);
    expectSame("params", join(first.params), join(m.params), dirs[0], dirs[i]);
    expectSame("shard count N", std::to_string(first.shard.n), std::to_string(m.shard.n),
               dirs[0], dirs[i]);
    if (!shard_ks.insert(m.shard.k).second)
      throw std::runtime_error("merge: shard " + m.shard.str() + " is given twice (" + dirs[i] +
                               ")");
  }

  SweepOutcome out;
  out.manifest = first;
  out.manifest.sweep_file = first.sweep_file;
  out.manifest.shard = ShardSpec{};
  out.manifest.runs = first.total;
  out.table.fixed = fixedColumns(first.params);

  std::map<int64_t, size_t> owner;  // index → folder
  for (size_t i = 0; i < dirs.size(); ++i) {
    ResultTable t = readCsv((fs::path(dirs[i]) / "results.csv").string(), out.table.fixed);
    const ShardSpec& shard = manifests[i].shard;
    if (static_cast<int64_t>(t.rows.size()) != manifests[i].runs)
      throw std::runtime_error("merge: " + dirs[i] + " holds " + std::to_string(t.rows.size()) +
                               " rows, its sweep.json says " +
                               std::to_string(manifests[i].runs));
    for (auto& row : t.rows) {
      if (row.index < 0 || row.index >= first.total)
        throw std::runtime_error("merge: " + dirs[i] + ": index " + std::to_string(row.index) +
                                 " is outside [0, " + std::to_string(first.total) + ")");
      if (!shard.contains(row.index))
        throw std::runtime_error("merge: " + dirs[i] + ": index " + std::to_string(row.index) +
                                 " does not belong to shard " + shard.str());
      auto [it, fresh] = owner.emplace(row.index, i);
      if (!fresh)
        throw std::runtime_error("merge: index " + std::to_string(row.index) +
                                 " appears twice (" + dirs[it->second] + " and " + dirs[i] + ")");
      out.table.rows.push_back(std::move(row));
    }
  }
  for (int64_t idx = 0; idx < first.total; ++idx)
    if (!owner.count(idx))
      throw std::runtime_error("merge: index " + std::to_string(idx) + " is missing (shard " +
                               std::to_string(idx % first.shard.n + 1) + "/" +
                               std::to_string(first.shard.n) + " was not given or is incomplete)");
  std::sort(out.table.rows.begin(), out.table.rows.end(),
            [](const ResultRow& a, const ResultRow& b) { return a.index < b.index; });
  out.summary = sweepSummary(out.manifest, out.table);
  return out;
}

SweepOutcome mergeShardsTo(const std::vector<std::string>& dirs, const std::string& out_dir) {
  SweepOutcome out = mergeShards(dirs);
  // Same folder rules as a sweep: locked, and never over another sweep.
  SweepFolder folder(out_dir, out.manifest, SweepFolderMode{});
  folder.complete(out.manifest, out.table, out.summary);
  return out;
}

}  // namespace fivelink::harness
