#pragma once
/// The outputs of a sweep or a merge written from rows that arrive one at a
/// time in index order, so that neither holds its rows in memory:
/// results.csv is streamed to a temporary file, the summary statistics are
/// accumulated (SweepStatistics), and at finish() results.csv is renamed into
/// place, then summary.json and sweep.json are written (sweep.json last: a
/// folder with it is complete). Same bytes as writeSweepOutputs() of the
/// whole table (sweep_results.h).
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/output/atomic_file_writer.h"
#include "harness/sweep/sweep_results.h"
#include "harness/sweep/sweep_statistics.h"

namespace fivelink::harness {

/// The columns of results.csv: the fixed ones, then the sorted union of the
/// other cells of every row added (ResultTable::columns() without the table).
class ColumnUnion {
 public:
  void add(const ResultRow& row);
  std::vector<std::string> columns(const std::vector<std::string>& fixed) const;

 private:
  std::set<std::string> names_;
};

class SweepOutputStream {
 public:
  /// `dir` empty: no file is written (the summary is still built).
  /// `columns`: the results.csv header (ColumnUnion::columns over every row
  /// that will be added); `fixed`: fixedColumns(manifest.params).
  /// `keep_rows`: also collect the rows, for table().
  SweepOutputStream(const std::string& dir, const SweepManifest& manifest,
                    std::vector<std::string> columns, bool keep_rows);
  /// The next row; its index must be above the last one's (std::logic_error).
  void add(ResultRow row);
  /// The summary (sweepSummary of the rows added); with a folder, the three
  /// files written as above. Throws std::runtime_error naming a file that
  /// cannot be written (nothing half-written is left).
  nlohmann::json finish();
  int64_t rows() const { return stats_.rows(); }
  /// The rows added (with keep_rows), in index order.
  ResultTable& table() { return table_; }

 private:
  std::string dir_;
  SweepManifest manifest_;
  std::vector<std::string> columns_;
  bool keep_rows_;
  std::unique_ptr<AtomicFileWriter> csv_;
  SweepStatistics stats_;
  ResultTable table_;
  std::optional<int64_t> last_index_;
};

/// What a finished sweep or merge hands back.
struct StreamedOutputs {
  nlohmann::json summary;
  int64_t rows = 0;
  ResultTable table;  ///< the rows, only with keep_rows
};

/// A shard's outputs from its journal (sweep_journal.h), which holds every
/// run of `manifest`'s shard in any order: one pass notes each row's line
/// offset (8 bytes per run) and the column union, a second reads the rows
/// back in index order into a SweepOutputStream on `dir`. Throws
/// std::runtime_error when a run of the shard is missing from the journal.
StreamedOutputs outputsFromJournal(const std::string& journal_path, const std::string& dir,
                                   const SweepManifest& manifest, bool keep_rows);

}  // namespace fivelink::harness
