#include "common/data_paths.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <system_error>

namespace fivelink::common {
namespace fs = std::filesystem;

namespace {
// The build tree's pointer to its sources: one line, the absolute source folder.
fs::path readSourcePointer(const fs::path& pointer) {
  std::ifstream in(pointer);
  std::string line;
  std::getline(in, line);
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line.empty() ? fs::path() : fs::path(line);
}
}  // namespace

fs::path executablePath() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe;
}

std::optional<fs::path> findDataRoot(std::vector<std::string>* tried) {
  auto note = [&](const fs::path& p, const std::string& why) {
    if (tried) tried->push_back(p.string() + " (" + why + ")");
  };
  std::error_code ec;
  if (const char* env = std::getenv("FIVELINK_DATA_DIR"); env && *env) {
    const fs::path dir = fs::absolute(env, ec).lexically_normal();
    if (fs::is_directory(dir, ec)) return dir;
    note(dir, "FIVELINK_DATA_DIR, not a folder");
    return std::nullopt;  // an explicit setting that is wrong is not silently replaced
  }
  if (tried) tried->push_back("$FIVELINK_DATA_DIR (not set)");
  const fs::path exe = executablePath();
  if (exe.empty()) {
    note("/proc/self/exe", "unreadable");
    return std::nullopt;
  }
  const fs::path up = (exe.parent_path() / "..").lexically_normal();
  const fs::path share = up / "share" / "fivelink";
  if (fs::is_directory(share, ec)) return share;
  note(share, "no such folder");
  const fs::path pointer = exe.parent_path() / kSourcePointerFile;
  if (fs::is_regular_file(pointer, ec)) {
    const fs::path source = readSourcePointer(pointer);
    if (!source.empty() && fs::is_directory(source / "models", ec)) return source;
    note(pointer, "names " + (source.empty() ? std::string("nothing") : source.string()) +
                      ", which has no models/ folder");
  }
  if (fs::is_directory(up / "models", ec)) return up;
  note(up, "no models/ folder");
  return std::nullopt;
}

fs::path dataRoot() {
  // Found once per process per FIVELINK_DATA_DIR value: the search stats
  // several folders and reads the build tree's pointer file, and every robot
  // name a run resolves asks for the root.
  static std::mutex mutex;
  static std::map<std::string, fs::path> found;
  const char* env = std::getenv("FIVELINK_DATA_DIR");
  const std::string key = env ? env : "";
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = found.find(key); it != found.end()) return it->second;
  }
  std::vector<std::string> tried;
  if (auto root = findDataRoot(&tried)) {
    std::lock_guard<std::mutex> lock(mutex);
    found[key] = *root;
    return *root;
  }
  std::string list;
  for (const auto& t : tried) list += (list.empty() ? "" : ", ") + t;
  throw DataRootError("cannot find the fivelink data folder (models/, scenarios/); tried " + list +
                      "; set FIVELINK_DATA_DIR");
}

fs::path dataPath(const fs::path& relative) { return dataRoot() / relative; }

}  // namespace fivelink::common
