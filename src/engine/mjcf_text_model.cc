#include "engine/mjcf_text_model.h"

#include <atomic>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

namespace fivelink::engine {
namespace {

struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

std::mutex g_text_mutex;
std::map<std::string, ModelPtr>& textCache() {
  static auto* cache = new std::map<std::string, ModelPtr>();  // lives until exit
  return *cache;
}

}  // namespace

ModelPtr compileModelFromText(const std::string& xml, const std::string& label) {
  ensureMujocoRuntime();
  if (xml.empty()) throw std::runtime_error(fmt::format("cannot compile MJCF '{}': empty text", label));
  // mjVFS holds fixed arrays of file names (about 2 MB in 2.2): heap, not stack.
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "fivelink_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error(fmt::format("cannot compile MJCF '{}': virtual file system full", label));
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  } catch (const MujocoError& e) {
    throw std::runtime_error(fmt::format("cannot compile MJCF '{}': {}", label, oneLineMujocoText(e.what())));
  }
  if (!m) {
    throw std::runtime_error(
        fmt::format("cannot compile MJCF '{}': {}", label, error[0] ? oneLineMujocoText(error) : "unknown MuJoCo error"));
  }
  return ModelPtr(m);
}

ModelPtr compileModelCopyFromText(const std::string& xml, const std::string& label) {
  std::lock_guard<std::mutex> lock(g_text_mutex);
  ModelPtr& entry = textCache()[xml];
  if (!entry) entry = compileModelFromText(xml, label);
  return copyModelSharingTextures(entry.get());  // the cached model lives until exit
}

}  // namespace fivelink::engine
