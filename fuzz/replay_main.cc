// Runs a fuzz target's LLVMFuzzerTestOneInput on files, without libFuzzer:
// each argument is a file or a folder (read recursively). The CTest
// fuzz_replay_<name> runs it on the regression inputs in tests/fuzz/<name>/
// and on the seed corpus, in the normal build. Exit 0 when every input
// passed; a failing input aborts (fuzz_check.h) after its name is printed.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {
namespace fs = std::filesystem;

void runOne(const fs::path& file, int& count) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::fprintf(stderr, "replay %s (%zu bytes)\n", file.c_str(), bytes.size());
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  ++count;
}
}  // namespace

int main(int argc, char** argv) {
  int count = 0;
  for (int i = 1; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) runOne(f, count);
    } else if (fs::is_regular_file(p)) {
      runOne(p, count);
    } else if (fs::exists(p)) {
      std::fprintf(stderr, "replay: %s: not a file or folder\n", argv[i]);
      return 1;
    } else {
      std::fprintf(stderr, "replay: %s: no such folder (no regression input yet)\n", argv[i]);
    }
  }
  std::printf("replayed %d inputs, all passed\n", count);
  return 0;
}
