// RFC 4180 records from a stream buffer, and the rows of a results.csv.
#include "harness/sweep/csv_reader.h"

#include <algorithm>
#include <stdexcept>

namespace fivelink::harness {

CsvRecordReader::CsvRecordReader(std::streambuf* in, std::string source)
    : in_(in), source_(std::move(source)) {}

bool CsvRecordReader::next(std::vector<std::string>& fields) {
  constexpr auto kEof = std::streambuf::traits_type::eof();
  fields.clear();
  std::string field;
  bool quoted = false, field_started = false;
  for (int ci = in_->sbumpc(); ci != kEof; ci = in_->sbumpc()) {
    const char c = static_cast<char>(ci);
    if (quoted) {
      if (c == '"') {
        if (in_->sgetc() == '"') {
          field += '"';
          in_->sbumpc();
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line_;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      if (!field.empty())
        throw std::runtime_error(source_ + ":" + std::to_string(line_) +
                                 ": quote inside an unquoted CSV field");
      quoted = true;
      field_started = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
      field_started = true;
    } else if (c == '\n') {
      fields.push_back(std::move(field));
      ++line_;
      return true;
    } else if (c != '\r') {
      field += c;
      field_started = true;
    }
  }
  if (quoted) throw std::runtime_error(source_ + ": unterminated quoted CSV field");
  if (field_started || !field.empty()) {  // last line without a newline
    fields.push_back(std::move(field));
    return true;
  }
  return false;  // nothing (or only CRs) after the last newline
}

ResultRowReader::ResultRowReader(const std::string& path, const std::vector<std::string>& fixed)
    : path_(path), file_(path, std::ios::binary), csv_(file_.rdbuf(), path), fixed_count_(fixed.size()) {
  if (!file_) throw std::runtime_error(path + ": cannot open file");
  if (!csv_.next(header_)) throw std::runtime_error(path + ": empty results file");
  if (header_.size() < fixed.size() || !std::equal(fixed.begin(), fixed.end(), header_.begin())) {
    std::string want;
    for (const auto& f : fixed) {
      if (!want.empty()) want += ',';
      want += f;
    }
    throw std::runtime_error(path + ":1: header does not start with the manifest columns " + want);
  }
}

bool ResultRowReader::next(ResultRow& row) {
  if (!csv_.next(fields_)) return false;
  ++record_;
  if (fields_.size() != header_.size())
    throw std::runtime_error(path_ + ": record " + std::to_string(record_) + " has " +
                             std::to_string(fields_.size()) + " fields, the header " +
                             std::to_string(header_.size()));
  row.cells.clear();
  for (size_t c = 0; c < fields_.size(); ++c)
    if (c < fixed_count_ || !fields_[c].empty()) row.cells.insert_or_assign(header_[c], std::move(fields_[c]));
  const std::string& index = row.cells.at("index");  // a fixed column: always a cell
  try {
    size_t used = 0;
    row.index = std::stoll(index, &used);
    if (used != index.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw std::runtime_error(path_ + ": record " + std::to_string(record_) + ": bad index '" +
                             index + "'");
  }
  return true;
}

}  // namespace fivelink::harness
