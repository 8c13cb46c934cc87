#pragma once
/// A per-process cache of what a file was read into, keyed by its path and
/// kept only while the file's text is unchanged: every run of a sweep reads
/// the same robot and gait files, and parsing them was most of a run's
/// set-up. An edited file is read again; a file that fails to load (the
/// loader throws) is never kept. Thread-safe; the loader runs unlocked, so
/// two threads may both load a file the first time (the later one is kept).
#include <fstream>
#include <map>
#include <mutex>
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

template <class T>
class FileTextCache {
 public:
  /// The kept value of `path` when the file's text is the one it was loaded
  /// from (an empty or unreadable file is never taken from the cache), else
  /// `load(path)`, kept with the text read before it.
  template <class Load>
  T get(const std::string& path, Load&& load) {
    const std::string text = fileText(path);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = entries_.find(path);
      if (it != entries_.end() && !text.empty() && it->second.first == text) return it->second.second;
    }
    T value = load(path);  // throws on a bad file: nothing is kept
    std::lock_guard<std::mutex> lock(mutex_);
    entries_[path] = {text, value};
    return value;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::pair<std::string, T>> entries_;
};

}  // namespace fivelink::common
