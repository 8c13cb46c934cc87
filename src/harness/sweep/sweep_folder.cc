// Output-folder protocol of a sweep: lock, identity check, resume, completion.
#include "harness/sweep/sweep_folder.h"

#include <filesystem>
#include <stdexcept>

#include "harness/output/output_files.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

constexpr const char* kOutputs[] = {"sweep.json", "results.csv", "summary.json"};  // marker first

bool sameSweep(const SweepManifest& a, const SweepManifest& b) {
  return a.hash == b.hash && a.shard.k == b.shard.k && a.shard.n == b.shard.n && a.total == b.total;
}

std::string describe(const SweepManifest& m) {
  return "'" + m.name + "' (hash " + hashHex(m.hash) + ", shard " + m.shard.str() + ")";
}

void removeOutputs(const fs::path& dir) {
  for (const char* name : kOutputs) {
    std::error_code ec;
    fs::remove(dir / name, ec);
    fs::remove(dir / (std::string(name) + ".tmp"), ec);
    if (ec) throw std::runtime_error((dir / name).string() + ": cannot remove: " + ec.message());
  }
}

}  // namespace

SweepFolder::SweepFolder(const std::string& dir, const SweepManifest& manifest,
                         SweepFolderMode mode)
    : dir_(dir) {
  prepareOutputFolder(dir);
  const fs::path d(dir);
  lock_.emplace((d / "sweep.lock").string());
  const std::string journal_path = (d / "sweep.journal").string();
  const std::string refuse_tail = "; choose another --out or remove the folder";

  std::optional<JournalContents> journal;
  if (mode.replace) {
    // The main job's own folder: whatever it holds goes, damaged or not.
  } else if (fs::exists(journal_path)) {
    JournalContents j = readJournal(journal_path);
    if (!sameSweep(j.manifest, manifest))
      throw std::runtime_error(dir + ": holds the journal of another sweep, " +
                               describe(j.manifest) + ", not of " + describe(manifest) +
                               refuse_tail);
    if (!mode.resume)
      throw std::runtime_error(dir + ": holds an unfinished run of this sweep (" +
                               std::to_string(j.rows.size()) + " of " +
                               std::to_string(manifest.runs) +
                               " runs journalled); add --resume to continue it" + refuse_tail);
    journal = std::move(j);
  } else if (fs::exists(d / "sweep.json")) {
    const SweepManifest done = SweepManifest::read(dir);
    if (!sameSweep(done, manifest))
      throw std::runtime_error(dir + ": holds the results of another sweep, " + describe(done) +
                               ", not of " + describe(manifest) + refuse_tail);
    // Finished already: with --resume its rows are the results and nothing
    // runs again; without, the sweep runs afresh.
    if (mode.resume)
      finished_ = readCsv((d / "results.csv").string(), fixedColumns(manifest.params)).rows;
  }

  removeOutputs(d);
  if (journal) {
    finished_ = std::move(journal->rows);
    journal_ = std::make_unique<SweepJournal>(journal_path, journal->valid_bytes);
    return;
  }
  SweepJournal::create(journal_path, manifest);
  const uint64_t header_bytes = readJournal(journal_path).valid_bytes;
  journal_ = std::make_unique<SweepJournal>(journal_path, header_bytes);
  for (const ResultRow& row : finished_) journal_->append(row);
}

void SweepFolder::complete(const SweepManifest& manifest, const ResultTable& table,
                           const nlohmann::json& summary) {
  writeSweepOutputs(dir_, manifest, table, summary);
  removeJournalAndUnlock();
}

std::string SweepFolder::journalPath() const { return (fs::path(dir_) / "sweep.journal").string(); }

void SweepFolder::removeJournalAndUnlock() {
  journal_.reset();
  std::error_code ec;
  fs::remove(fs::path(dir_) / "sweep.journal", ec);
  lock_->removeAndUnlock();
}

}  // namespace fivelink::harness
