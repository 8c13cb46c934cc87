#include "engine/mujoco_runtime.h"

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include <fmt/format.h>
#include <mujoco/mjxmacro.h>
#include <mujoco/mujoco.h>

#include "common/data_paths.h"

namespace fivelink::engine {

void ModelDeleter::operator()(mjModel* m) const { mj_deleteModel(m); }
void DataDeleter::operator()(mjData* d) const { mj_deleteData(d); }
namespace {

thread_local std::string t_last_warning;
std::atomic<long> g_warning_count{0};

// mju_user_error must not return (MuJoCo would then call exit); throwing is
// the only way out. The C frames in between hold no resources we own.
void throwingError(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + msg); }
void recordingWarning(const char* msg) {
  t_last_warning = msg;
  g_warning_count.fetch_add(1);
}

}  // namespace

void ensureMujocoRuntime() {
  static std::once_flag once;
  static std::string version_error;
  std::call_once(once, [] {
    // Header and library must both be 2.2.2: the MJCF attributes (nconmax,
    // njmax in <size>), the mjData::warning layout and mj_contactForce's frame
    // convention used here are those of 2.2.
    if (mj_version() != 222 || mjVERSION_HEADER != 222) {
      version_error = fmt::format(
          "MuJoCo version mismatch: library {} / header {}, fivelink requires 222 (2.2.2)",
          mj_version(), mjVERSION_HEADER);
      return;
    }
    mju_user_error = throwingError;
    mju_user_warning = recordingWarning;
  });
  if (!version_error.empty()) throw std::runtime_error(version_error);
}

std::string lastMujocoWarning() { return t_last_warning; }
long mujocoWarningCount() { return g_warning_count.load(); }

std::string oneLineMujocoText(const std::string& text) {
  std::string out;
  bool broke = false;  // a line break since the last character kept
  for (const char c : text) {
    if (c == '\n' || c == '\r') {
      broke = true;
      continue;
    }
    if (broke && c == ' ') continue;  // the next line's indentation
    if (broke) {
      while (!out.empty() && out.back() == ' ') out.pop_back();
      if (!out.empty()) out += out.back() == ':' ? " " : "; ";
      broke = false;
    }
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

ModelPtr loadModel(const std::string& path) {
  ensureMujocoRuntime();
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error(fmt::format("cannot load MJCF '{}': file not found", path));
  }
  char error[1000] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  } catch (const MujocoError& e) {
    throw std::runtime_error(fmt::format("cannot load MJCF '{}': {}", path, oneLineMujocoText(e.what())));
  }
  if (!m) {
    throw std::runtime_error(fmt::format("cannot load MJCF '{}': {}", path,
                                         error[0] ? oneLineMujocoText(error) : "unknown MuJoCo error"));
  }
  return ModelPtr(m);
}

namespace {

bool texturesOutsideBuffer(const mjModel* m) {
  const auto* begin = static_cast<const mjtByte*>(m->buffer);
  return m->ntexdata > 0 && (m->tex_rgb < begin || m->tex_rgb >= begin + m->nbuffer);
}

/// The copy of copyModel(): every array of `m` copied into a buffer of the
/// copy's own, except the texture pixels, which it points to in `m`.
/// Allocated as mj_deleteModel frees it (mju_malloc: the struct and one
/// buffer). The arrays are laid out as MuJoCo's own (in mjxmacro.h order,
/// each at an 8-byte boundary).
mjModel* copySharingTextures(const mjModel* m) {
  MJMODEL_POINTERS_PREAMBLE(m)
  auto padded = [](size_t bytes) { return (bytes + 7) / 8 * 8; };
  size_t total = 0;
#define X(type, name, nr, nc)                                                                               \
  if (static_cast<const void*>(&m->name) != static_cast<const void*>(&m->tex_rgb))                          \
    total += padded(sizeof(type) * static_cast<size_t>(m->nr) * static_cast<size_t>(nc));
  MJMODEL_POINTERS
#undef X
  auto* out = static_cast<mjModel*>(mju_malloc(sizeof(mjModel)));
  if (!out) throw std::runtime_error("copyModel: out of memory");
  *out = *m;  // sizes, options, visual and statistics; the pointers are set below
  out->buffer = mju_malloc(total);
  if (!out->buffer) {
    mju_free(out);
    throw std::runtime_error("copyModel: out of memory");
  }
  out->nbuffer = static_cast<int>(total);
  auto* at = static_cast<char*>(out->buffer);
#define X(type, name, nr, nc)                                                                               \
  if (static_cast<const void*>(&m->name) != static_cast<const void*>(&m->tex_rgb)) {                        \
    const size_t bytes = sizeof(type) * static_cast<size_t>(m->nr) * static_cast<size_t>(nc);               \
    out->name = reinterpret_cast<type*>(at);                                                                \
    if (bytes) std::memcpy(at, m->name, bytes);                                                             \
    at += padded(bytes);                                                                                    \
  }
  MJMODEL_POINTERS
#undef X
  out->tex_rgb = m->tex_rgb;
  return out;
}

}  // namespace

ModelPtr copyModel(const mjModel* m) {
  ensureMujocoRuntime();
  if (texturesOutsideBuffer(m)) return ModelPtr(copySharingTextures(m));
  mjModel* out = mj_copyModel(nullptr, m);
  if (!out) throw std::runtime_error("mj_copyModel failed");
  return ModelPtr(out);
}

ModelPtr copyModelSharingTextures(const mjModel* m) {
  ensureMujocoRuntime();
  if (m->ntexdata == 0) return copyModel(m);  // no pixels to share: MuJoCo's own copy
  return ModelPtr(copySharingTextures(m));
}

namespace {

/// One compiled MJCF file, identified by its text (so an edited file is
/// compiled again even within the same second).
struct CachedModel {
  std::string text;
  ModelPtr model;
};

std::mutex g_cache_mutex;
std::map<std::string, CachedModel>& modelCache() {
  static auto* cache = new std::map<std::string, CachedModel>();  // lives until exit
  return *cache;
}
std::atomic<long> g_compiled{0};

}  // namespace

ModelPtr loadModelCopy(const std::string& path) {
  ensureMujocoRuntime();
  std::ifstream in(path, std::ios::binary);
  if (!in || !std::filesystem::is_regular_file(path)) {
    throw std::runtime_error(fmt::format("cannot load MJCF '{}': file not found", path));
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string key = std::filesystem::absolute(path).lexically_normal().string();
  std::lock_guard<std::mutex> lock(g_cache_mutex);
  CachedModel& entry = modelCache()[key];
  if (!entry.model || entry.text != text.str()) {
    entry.model.reset();
    entry.model = loadModel(path);
    entry.text = text.str();
    g_compiled.fetch_add(1);
  }
  return copyModelSharingTextures(entry.model.get());  // the cached model lives until exit
}

long compiledModelCount() { return g_compiled.load(); }

WarningReport readWarnings(const mjData* d) {
  WarningReport r;
  r.badqpos = d->warning[mjWARN_BADQPOS].number;
  r.badqvel = d->warning[mjWARN_BADQVEL].number;
  r.badqacc = d->warning[mjWARN_BADQACC].number;
  r.badctrl = d->warning[mjWARN_BADCTRL].number;
  r.inertia = d->warning[mjWARN_INERTIA].number;
  r.contactfull = d->warning[mjWARN_CONTACTFULL].number;
  r.cnstrfull = d->warning[mjWARN_CNSTRFULL].number;
  r.vgeomfull = d->warning[mjWARN_VGEOMFULL].number;
  return r;
}

std::string WarningReport::describe() const {
  std::string out;
  auto add = [&out](const char* name, int n) {
    if (n) out += fmt::format("{}{} x{}", out.empty() ? "" : ", ", name, n);
  };
  add("BADQPOS", badqpos);
  add("BADQVEL", badqvel);
  add("BADQACC", badqacc);
  add("BADCTRL", badctrl);
  add("INERTIA", inertia);
  add("CONTACTFULL", contactfull);
  add("CNSTRFULL", cnstrfull);
  add("VGEOMFULL", vgeomfull);
  return out;
}

void clearWarnings(mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) {
    d->warning[i].number = 0;
    d->warning[i].lastinfo = 0;
  }
}

}  // namespace fivelink::engine
