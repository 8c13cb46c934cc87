#pragma once
/// DIR/sweep.journal: the record of a sweep in progress. Line 1 names the
/// sweep (its sweep.json manifest), every further line holds one finished
/// run's results.csv row. Each line is framed as
///   <payload length> <FNV-1a 64 of the payload, 16 hex digits> <payload>\n
/// and written with one write(2) as soon as the run ends, so a killed process
/// leaves whole lines plus at most one torn last line, which the length, the
/// checksum or the missing newline gives away. Row payloads are the row's
/// cells as name TAB value TAB ... with \\ \t \n \r escaped, so a row read
/// back has the same cells, byte for byte, as the row that was written.
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "harness/sweep_results.h"

namespace fivelink::harness {

struct JournalContents {
  SweepManifest manifest;
  std::vector<ResultRow> rows;  ///< in the order they were appended
  uint64_t valid_bytes = 0;     ///< length of the whole lines
  bool torn_tail = false;       ///< a damaged last line follows the valid bytes
};

/// Frames one payload as a journal line.
std::string journalLine(const std::string& payload);
std::string encodeJournalRow(const ResultRow& row);
/// Throws std::runtime_error naming `where` when the payload is no row.
ResultRow decodeJournalRow(const std::string& payload, const std::string& where);

/// Reads a journal. A damaged last line is reported as torn_tail (a killed
/// writer); a damaged header or a damaged line before the last throws
/// std::runtime_error naming the file and line, as does a row outside the
/// manifest's shard or a run journalled twice.
JournalContents readJournal(const std::string& path);

/// Appends rows to a journal; append() may be called from several threads.
class SweepJournal {
 public:
  /// A new journal holding only the header (written to a temporary name and
  /// renamed, replacing any journal at `path`).
  static void create(const std::string& path, const SweepManifest& manifest);
  /// Opens `path` for appending after cutting it to `valid_bytes` (drops a
  /// torn last line).
  SweepJournal(const std::string& path, uint64_t valid_bytes);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  /// One write(2) of the row's line. On a failed or short write (a full
  /// disk) the partial line is cut off again, later appends are refused, and
  /// it throws std::runtime_error naming the file, the run and the reason.
  void append(const ResultRow& row);

 private:
  std::string path_;
  int fd_ = -1;
  uint64_t size_ = 0;
  bool failed_ = false;
  std::string first_error_;  // strerror of the write that failed
  std::mutex mutex_;
};

}  // namespace fivelink::harness
