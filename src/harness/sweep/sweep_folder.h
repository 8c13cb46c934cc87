#pragma once
/// The output folder of a sweep (or shard) while it runs:
///   sweep.lock     flock(2) held for the whole sweep (folder_lock.h)
///   sweep.journal  the header and every finished run's row (sweep_journal.h)
/// and, once every run is in, results.csv, summary.json and sweep.json (the
/// last one written last: a folder with sweep.json is complete), after which
/// the journal and the lock file are removed.
///
/// Opening the folder decides what happens to what it already holds; "this
/// sweep" means the same SweepSpec::hash and the same shard:
///   - nothing, or another sweep's finished outputs with replace set (the
///     main job rewriting its own folder): start afresh;
///   - this sweep's finished outputs: start afresh, or with resume, rerun
///     nothing;
///   - this sweep's journal: with resume, rerun only the missing indices;
///     without, refuse (the finished runs would be lost);
///   - another sweep's journal or outputs: refuse unless replace is set.
/// Starting afresh removes the old outputs first, so a folder never shows
/// results that the runs in progress did not make.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/sweep/folder_lock.h"
#include "harness/sweep/sweep_journal.h"
#include "harness/sweep/sweep_results.h"

namespace fivelink::harness {

struct SweepFolderMode {
  bool resume = false;   ///< continue this sweep's journal
  bool replace = false;  ///< whatever the folder holds may be replaced
};

class SweepFolder {
 public:
  /// Creates `dir` (std::runtime_error naming it when it is a file, or
  /// cannot be created or written), locks it, and applies the rules above.
  SweepFolder(const std::string& dir, const SweepManifest& manifest, SweepFolderMode mode);

  /// Rows already finished (resume), in journal order.
  const std::vector<ResultRow>& finished() const { return finished_; }
  /// Journals one finished run (thread-safe).
  void append(const ResultRow& row) { journal_->append(row); }
  /// Writes results.csv, summary.json, sweep.json, then removes the journal
  /// and the lock file.
  void complete(const SweepManifest& manifest, const ResultTable& table,
                const nlohmann::json& summary);
  /// For outputs streamed into dir() (sweep_output_stream.h) instead of
  /// complete(): once they are written, removes the journal and the lock file.
  void removeJournalAndUnlock();
  const std::string& dir() const { return dir_; }
  std::string journalPath() const;

 private:
  std::string dir_;
  std::optional<FolderLock> lock_;
  std::unique_ptr<SweepJournal> journal_;
  std::vector<ResultRow> finished_;
};

}  // namespace fivelink::harness
