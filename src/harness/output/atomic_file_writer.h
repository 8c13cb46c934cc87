#pragma once
/// A file written piece by piece under "<path>.tmp" and renamed to `path` by
/// commit(): the one implementation of the harness's atomic output, for
/// outputs too large to build in memory first (a sweep's results.csv) and,
/// through writeFileAtomic (output_files.h), for whole files. A failed write
/// (a full disk) removes the temporary and throws std::runtime_error naming
/// it and the reason; a writer destroyed without commit() removes its
/// temporary, so no half-written file is ever left behind.
#include <string>
#include <string_view>

namespace fivelink::harness {

class AtomicFileWriter {
 public:
  /// Creates "<path>.tmp" (truncating an old one); throws naming it.
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Buffered; the buffer goes to the file whenever it fills, a piece larger
  /// than the buffer's room straight after it.
  void write(std::string_view bytes);
  /// Flushes, closes and renames the temporary to `path`.
  void commit();

 private:
  void flush();
  void writeAll(std::string_view bytes);
  [[noreturn]] void fail(const char* what, int err);

  std::string path_, tmp_;
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace fivelink::harness
