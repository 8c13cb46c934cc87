#include "harness/config/file_paths.h"

#include <filesystem>

#include "common/data_paths.h"

namespace fivelink::harness {
namespace fs = std::filesystem;

std::string FileLookup::triedList() const {
  std::string list;
  for (const auto& t : tried) list += (list.empty() ? "" : ", ") + t;
  return printable(list);
}

FileLookup findFile(const std::string& written, const std::string& source) {
  FileLookup r;
  std::error_code ec;
  auto probe = [&](const fs::path& candidate) {
    const std::string p = fs::absolute(candidate, ec).lexically_normal().string();
    r.tried.push_back(p);
    if (fs::is_regular_file(p, ec)) r.path = p;
    return r.found();
  };
  const fs::path path(written);
  if (path.is_absolute()) {
    probe(path);
    return r;
  }
  if (probe(fs::path(source).parent_path() / path)) return r;
  std::vector<std::string> root_tried;
  if (const auto root = common::findDataRoot(&root_tried)) {
    probe(*root / path);
  } else {
    for (const auto& t : root_tried) r.tried.push_back("data root " + t);
  }
  return r;
}

}  // namespace fivelink::harness
