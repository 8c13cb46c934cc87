#pragma once
/// Streaming RFC 4180 readers, one record at a time, so a results.csv of a
/// million rows is read in constant memory.
///   CsvRecordReader  records (lists of fields) of any CSV byte stream
///   ResultRowReader  the rows of a sweep's results.csv (header checked)
/// Quoted fields may hold , " CR LF ("" is one quote); a CR outside quotes is
/// dropped; a last line without a newline is still a record.
#include <cstdint>
#include <fstream>
#include <streambuf>
#include <string>
#include <vector>

#include "harness/sweep/sweep_results.h"

namespace fivelink::harness {

class CsvRecordReader {
 public:
  /// Reads from `in` (not owned); `source` names it in errors.
  CsvRecordReader(std::streambuf* in, std::string source);
  /// The next record into `fields`; false at the end. Throws
  /// std::runtime_error "SOURCE:LINE: quote inside an unquoted CSV field" or
  /// "SOURCE: unterminated quoted CSV field".
  bool next(std::vector<std::string>& fields);

 private:
  std::streambuf* in_;
  std::string source_;
  int line_ = 1;
};

/// The rows of a results.csv, in file order.
class ResultRowReader {
 public:
  /// Opens `path` and reads its header, which must start with `fixed`;
  /// throws std::runtime_error naming the file ("cannot open file", "empty
  /// results file", "header does not start with the manifest columns ...").
  ResultRowReader(const std::string& path, const std::vector<std::string>& fixed);
  /// The next row (empty cells of non-fixed columns left out); false at the
  /// end. Throws naming the file and the record number on a record with the
  /// wrong number of fields or a bad index.
  bool next(ResultRow& row);
  const std::vector<std::string>& header() const { return header_; }

 private:
  std::string path_;
  std::ifstream file_;
  CsvRecordReader csv_;
  size_t fixed_count_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string> fields_;
  int64_t record_ = 1;  // records read, the header included
};

}  // namespace fivelink::harness
