#pragma once
/// An exclusive lock on an output folder: flock(2) on DIR/<name>. The kernel
/// drops the lock when the process ends, however it ends (SIGKILL included),
/// so a killed sweep never leaves a folder locked.
#include <string>

namespace fivelink::harness {

class FolderLock {
 public:
  /// Locks `path` (created if missing) without waiting. Throws
  /// std::runtime_error when the folder is not writable or when another
  /// process holds the lock (naming its pid when it wrote one).
  explicit FolderLock(const std::string& path);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  /// Removes the lock file, then unlocks. A process that opened the file
  /// before the removal notices it locked a removed file and tries again.
  void removeAndUnlock();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace fivelink::harness
