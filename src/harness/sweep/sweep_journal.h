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
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "harness/sweep/sweep_results.h"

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

/// Reads a journal one line at a time, holding one row at a time. A damaged
/// last line is reported as tornTail() (a killed writer); a damaged header or
/// a damaged line before the last throws std::runtime_error naming the file
/// and line, as does a row outside the manifest's shard. (That no run is
/// journalled twice is readJournal's check: it needs the set of indices.)
class JournalReader {
 public:
  explicit JournalReader(const std::string& path);  ///< reads the header line
  const SweepManifest& manifest() const { return manifest_; }
  /// The next row and the byte offset of its line; false after the last
  /// whole line.
  bool next(ResultRow& row, uint64_t& offset);
  bool tornTail() const { return torn_tail_; }
  uint64_t validBytes() const { return valid_bytes_; }  ///< length of the whole lines so far
  /// The row whose line starts at `offset` (one that next() returned):
  /// random access for reading the rows back in index order. Not to be mixed
  /// with next().
  ResultRow rowAt(uint64_t offset);

 private:
  std::string path_;
  std::ifstream file_;
  SweepManifest manifest_;
  std::string line_, payload_;
  int line_number_ = 1;
  uint64_t valid_bytes_ = 0;
  bool torn_tail_ = false;
};

/// The whole journal in memory (JournalReader's checks, and a run journalled
/// twice throws naming the file and line).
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
