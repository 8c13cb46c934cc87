#pragma once
/// A per-process cache of what a file was read into, keyed by its path and
/// kept only while the file's text is unchanged: every run of a sweep reads
/// the same robot and gait files, and parsing them was most of a run's
/// set-up. An edited file is read again; a file that fails to load (the
/// loader throws) is never kept. Thread-safe; the loader runs unlocked, so
/// two threads may both load a file the first time (the later one is kept).
///
/// Whether the text is unchanged: a file whose last change (its status
/// change time, which no user can set) was more than kSettledNs before it
/// was read is checked by one stat(): any later write or rename sets a
/// later change time, a new inode or size. A file changed within that
/// margin of its read (the file system's timestamps are a clock tick
/// coarse) is checked by reading its text again, as is every file the
/// stat cannot see.
#include <sys/stat.h>

#include <cstdint>
#include <ctime>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

namespace fivelink::common {

/// The bytes of a file, "" when it cannot be opened.
inline std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream all;
  all << in.rdbuf();
  return all.str();
}

/// What stat() says about a file's identity and last change.
struct FileStamp {
  uint64_t device = 0, inode = 0;
  int64_t size = 0, modified_ns = 0, changed_ns = 0;
  bool operator==(const FileStamp& o) const {
    return device == o.device && inode == o.inode && size == o.size && modified_ns == o.modified_ns &&
           changed_ns == o.changed_ns;
  }
};

inline std::optional<FileStamp> fileStamp(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  auto ns = [](const timespec& t) { return static_cast<int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec; };
  return FileStamp{.device = static_cast<uint64_t>(st.st_dev), .inode = static_cast<uint64_t>(st.st_ino),
                   .size = static_cast<int64_t>(st.st_size), .modified_ns = ns(st.st_mtim),
                   .changed_ns = ns(st.st_ctim)};
}

template <class T>
class FileTextCache {
 public:
  /// A change this long before the read (ns) cannot share its timestamp with a later one.
  static constexpr int64_t kSettledNs = 1000000000;

  /// The kept value of `path` when the file is unchanged since it was loaded
  /// (an empty or unreadable file is never taken from the cache), else
  /// `load(path)`, kept with the text read before it.
  template <class Load>
  T get(const std::string& path, Load&& load) {
    const std::optional<FileStamp> stamp = fileStamp(path);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = entries_.find(path);
      if (it != entries_.end() && stamp && it->second.settled && it->second.stamp == *stamp) return it->second.value;
    }
    timespec now{};
    clock_gettime(CLOCK_REALTIME, &now);
    const int64_t read_ns = static_cast<int64_t>(now.tv_sec) * 1000000000 + now.tv_nsec;
    const std::string text = fileText(path);
    // The stamp was taken before the read: a change after it gives a later stamp.
    const bool settled = stamp && !text.empty() && read_ns - stamp->changed_ns > kSettledNs;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = entries_.find(path);
      if (it != entries_.end() && !text.empty() && it->second.text == text) {
        it->second.stamp = stamp.value_or(FileStamp{});
        it->second.settled = settled;
        return it->second.value;
      }
    }
    T value = load(path);  // throws on a bad file: nothing is kept
    std::lock_guard<std::mutex> lock(mutex_);
    entries_[path] = Entry{text, value, stamp.value_or(FileStamp{}), settled};
    return value;
  }

 private:
  struct Entry {
    std::string text;
    T value;
    FileStamp stamp;
    bool settled = false;  ///< the stamp alone tells an edit
  };
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace fivelink::common
