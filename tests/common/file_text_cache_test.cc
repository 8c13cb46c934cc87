// The per-file-text cache behind the robot-file and gait-file readers: a
// file is loaded once while its text is unchanged, again once edited, and a
// file that fails to load or cannot be read is never served from the cache.
#include "common/file_text_cache.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace fivelink::common {
namespace {

namespace fs = std::filesystem;

fs::path scratchFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "fivelink_file_text_cache_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

TEST(FileTextCache, LoadsOnceWhileTheTextIsUnchangedAndAgainWhenEdited) {
  FileTextCache<std::string> cache;
  int loads = 0;
  auto load = [&](const std::string& path) {
    ++loads;
    return fileText(path) + "!";
  };
  const std::string path = scratchFile("a.txt", "one").string();
  EXPECT_EQ(cache.get(path, load), "one!");
  EXPECT_EQ(cache.get(path, load), "one!");
  EXPECT_EQ(loads, 1);
  scratchFile("a.txt", "two");  // edited: the same path, another text
  EXPECT_EQ(cache.get(path, load), "two!");
  EXPECT_EQ(loads, 2);
  EXPECT_EQ(cache.get(path, load), "two!");
  EXPECT_EQ(loads, 2);
}

// A file last changed more than kSettledNs before its read is checked by its
// stamp alone: an edit in place of the same size, a rename over it and a
// removal are each seen. (The edits right after a write, within the
// timestamp's tick, are the test above: those files are compared by text.)
TEST(FileTextCache, ASettledFileIsCheckedByItsStampAndEditsAreSeen) {
  FileTextCache<std::string> cache;
  int loads = 0;
  auto load = [&](const std::string& path) {
    ++loads;
    return fileText(path) + "!";
  };
  const std::string path = scratchFile("settled.txt", "one").string();
  std::this_thread::sleep_for(std::chrono::nanoseconds(FileTextCache<std::string>::kSettledNs + 100000000));
  EXPECT_EQ(cache.get(path, load), "one!");
  EXPECT_EQ(cache.get(path, load), "one!");
  EXPECT_EQ(loads, 1);
  scratchFile("settled.txt", "two");  // in place, same size
  EXPECT_EQ(cache.get(path, load), "two!");
  EXPECT_EQ(loads, 2);
  const fs::path other = scratchFile("settled_new.txt", "six");
  fs::rename(other, path);  // a new inode under the same path
  EXPECT_EQ(cache.get(path, load), "six!");
  EXPECT_EQ(loads, 3);
  fs::remove(path);
  EXPECT_EQ(cache.get(path, load), "!");  // missing: loaded (and reported by the loader) again
  EXPECT_EQ(loads, 4);
}

TEST(FileTextCache, AFailedLoadIsNotKept) {
  FileTextCache<int> cache;
  const std::string path = scratchFile("bad.txt", "bad").string();
  EXPECT_THROW(cache.get(path, [](const std::string&) -> int { throw std::invalid_argument("bad file"); }),
               std::invalid_argument);
  int loads = 0;
  EXPECT_EQ(cache.get(path, [&](const std::string&) { return ++loads; }), 1);
  EXPECT_EQ(loads, 1);  // the throw left nothing behind to serve
}

TEST(FileTextCache, AMissingOrEmptyFileIsLoadedEveryTime) {
  FileTextCache<int> cache;
  int loads = 0;
  auto load = [&](const std::string&) { return ++loads; };
  const std::string missing = (fs::temp_directory_path() / "fivelink_file_text_cache_test" / "none.txt").string();
  fs::remove(missing);
  cache.get(missing, load);
  cache.get(missing, load);
  const std::string empty = scratchFile("empty.txt", "").string();
  cache.get(empty, load);
  cache.get(empty, load);
  EXPECT_EQ(loads, 4);  // the loader reports what is wrong with such a file each time
  EXPECT_EQ(fileText(missing), "");
}

}  // namespace
}  // namespace fivelink::common
