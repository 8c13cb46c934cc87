#include "engine/mjcf_text_model.h"

#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

namespace fivelink::engine {
namespace {
std::mutex g_text_compile_mutex;
}  // namespace

ModelPtr compileModelFromText(const std::string& xml, const std::string& label) {
  ensureMujocoRuntime();
  if (xml.empty()) throw std::runtime_error(fmt::format("cannot compile MJCF '{}': empty text", label));
  const char* kName = "model_from_text.xml";
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB of file-name slots: not on the stack
  std::lock_guard<std::mutex> lock(g_text_compile_mutex);
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw std::runtime_error(fmt::format("cannot compile MJCF '{}': mjVFS refused the text", label));
  }
  const int file = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  } catch (const MujocoError& e) {
    mj_deleteVFS(vfs.get());
    throw std::runtime_error(fmt::format("cannot compile MJCF '{}': {}", label, e.what()));
  }
  mj_deleteVFS(vfs.get());
  if (!m)
    throw std::runtime_error(
        fmt::format("cannot compile MJCF '{}': {}", label, error[0] ? error : "unknown MuJoCo error"));
  return ModelPtr(m);
}

}  // namespace fivelink::engine
