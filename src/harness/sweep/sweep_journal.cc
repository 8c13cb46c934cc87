// Journal lines: framing, row encoding, reading with torn-tail detection, and
// the appender.
#include "harness/sweep/sweep_journal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>

#include "harness/output/output_files.h"

namespace fivelink::harness {
namespace {

constexpr const char* kHeaderTag = "fivelink-journal-1 ";

std::string escapeField(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      default: out += c;
    }
  }
  return out;
}

bool unescapeField(const std::string& s, std::string& out) {
  out.clear();
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\') {
      out += s[i];
      continue;
    }
    if (++i == s.size()) return false;
    switch (s[i]) {
      case '\\': out += '\\'; break;
      case 't': out += '\t'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      default: return false;
    }
  }
  return true;
}

/// The payload of one line read without its newline, or false when the line
/// is not intact (its length or checksum disagree).
bool parseLine(const std::string& line, std::string& payload) {
  unsigned long long len = 0;
  uint64_t sum = 0;
  int used = 0;
  if (std::sscanf(line.c_str(), "%llu %16" SCNx64 " %n", &len, &sum, &used) != 2 || used <= 0)
    return false;
  if (line.size() - static_cast<size_t>(used) != len) return false;
  payload.assign(line, static_cast<size_t>(used));
  return fnv1a64(payload) == sum;
}

/// One line of `in` without its newline; `whole` says whether the newline
/// was there. False at the end of the file.
bool readLine(std::istream& in, std::string& line, bool& whole) {
  line.clear();
  if (!std::getline(in, line)) return false;
  whole = !in.eof();
  return true;
}

}  // namespace

std::string journalLine(const std::string& payload) {
  char head[48];
  std::snprintf(head, sizeof head, "%zu %016" PRIx64 " ", payload.size(), fnv1a64(payload));
  return head + payload + "\n";
}

std::string encodeJournalRow(const ResultRow& row) {
  std::string out;
  for (const auto& [name, cell] : row.cells) {
    if (!out.empty()) out += '\t';
    out += escapeField(name);
    out += '\t';
    out += escapeField(cell);
  }
  return out;
}

ResultRow decodeJournalRow(const std::string& payload, const std::string& where) {
  ResultRow row;
  std::vector<std::string> fields;
  size_t start = 0;
  for (;;) {
    const size_t tab = payload.find('\t', start);
    fields.push_back(payload.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) break;
    start = tab + 1;
  }
  if (fields.size() % 2 != 0) throw std::runtime_error(where + ": odd number of row fields");
  for (size_t i = 0; i < fields.size(); i += 2) {
    std::string name, cell;
    if (!unescapeField(fields[i], name) || !unescapeField(fields[i + 1], cell))
      throw std::runtime_error(where + ": bad escape in a row field");
    row.cells[name] = cell;
  }
  const auto it = row.cells.find("index");
  try {
    size_t used = 0;
    if (it == row.cells.end()) throw std::invalid_argument("no index");
    row.index = std::stoll(it->second, &used);
    if (used != it->second.size() || row.index < 0) throw std::invalid_argument("bad index");
  } catch (const std::exception&) {
    throw std::runtime_error(where + ": the row has no valid index");
  }
  return row;
}

JournalReader::JournalReader(const std::string& path)
    : path_(path), file_(path, std::ios::binary) {
  if (!file_) throw std::runtime_error(path + ": cannot open file");
  bool whole = false;
  if (!readLine(file_, line_, whole) || !whole || !parseLine(line_, payload_) ||
      payload_.rfind(kHeaderTag, 0) != 0)
    throw std::runtime_error(path + ":1: not a sweep journal (damaged header line)");
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(payload_.substr(std::strlen(kHeaderTag)));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ":1: not a sweep journal: " + e.what());
  }
  manifest_ = SweepManifest::fromJson(header, path + ":1");
  valid_bytes_ = line_.size() + 1;
}

bool JournalReader::next(ResultRow& row, uint64_t& offset) {
  if (torn_tail_) return false;
  bool whole = false;
  if (!readLine(file_, line_, whole)) return false;
  ++line_number_;
  if (!whole || !parseLine(line_, payload_)) {
    // Only the last line can be torn by a killed writer (one write per line).
    if (!whole || file_.peek() == std::char_traits<char>::eof()) {
      torn_tail_ = true;
      return false;
    }
    throw std::runtime_error(path_ + ":" + std::to_string(line_number_) +
                             ": damaged journal line before the last; remove the folder and "
                             "run the sweep again");
  }
  const std::string where = path_ + ":" + std::to_string(line_number_);
  row = decodeJournalRow(payload_, where);
  if (row.index >= manifest_.total || !manifest_.shard.contains(row.index))
    throw std::runtime_error(where + ": run " + std::to_string(row.index) +
                             " does not belong to shard " + manifest_.shard.str());
  offset = valid_bytes_;
  valid_bytes_ += line_.size() + 1;
  return true;
}

ResultRow JournalReader::rowAt(uint64_t offset) {
  file_.clear();
  file_.seekg(static_cast<std::streamoff>(offset));
  bool whole = false;
  const std::string where = path_ + ": byte " + std::to_string(offset);
  if (!readLine(file_, line_, whole) || !whole || !parseLine(line_, payload_))
    throw std::runtime_error(where + ": the journal changed while it was read back");
  return decodeJournalRow(payload_, where);
}

JournalContents readJournal(const std::string& path) {
  JournalReader reader(path);
  JournalContents out;
  out.manifest = reader.manifest();
  std::set<int64_t> seen;
  ResultRow row;
  uint64_t offset = 0;
  for (int line = 2; reader.next(row, offset); ++line) {
    if (!seen.insert(row.index).second)
      throw std::runtime_error(path + ":" + std::to_string(line) + ": run " +
                               std::to_string(row.index) + " is journalled twice");
    out.rows.push_back(std::move(row));
  }
  out.torn_tail = reader.tornTail();
  out.valid_bytes = reader.validBytes();
  return out;
}

void SweepJournal::create(const std::string& path, const SweepManifest& manifest) {
  writeFileAtomic(path, journalLine(kHeaderTag + manifest.toJson().dump()));
}

SweepJournal::SweepJournal(const std::string& path, uint64_t valid_bytes)
    : path_(path), size_(valid_bytes) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open the journal: " + std::strerror(errno));
  struct stat st{};
  const bool longer = ::fstat(fd_, &st) == 0 && static_cast<uint64_t>(st.st_size) > valid_bytes;
  if (longer && ::ftruncate(fd_, static_cast<off_t>(valid_bytes)) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(path + ": cannot cut the torn last line: " + std::strerror(err));
  }
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void SweepJournal::append(const ResultRow& row) {
  const std::string line = journalLine(encodeJournalRow(row));
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string what = path_ + ": cannot journal run " + std::to_string(row.index) + ": ";
  if (failed_) throw std::runtime_error(what + "an earlier write failed: " + first_error_);
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::pwrite(fd_, line.data() + done, line.size() - done,
                               static_cast<off_t>(size_ + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      failed_ = true;
      first_error_ = std::strerror(err);  // later appends name the first cause
      [[maybe_unused]] const int cut = ::ftruncate(fd_, static_cast<off_t>(size_));
      throw std::runtime_error(what + first_error_);
    }
    done += static_cast<size_t>(n);
  }
  size_ += line.size();
}

}  // namespace fivelink::harness
