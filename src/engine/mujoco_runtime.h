#pragma once
/// MuJoCo process set-up and model loading (MuJoCo 2.2.2).
///
/// ensureMujocoRuntime() runs once per process (idempotent, thread-safe):
///  - checks mj_version() == 222 (the header and library this code was
///    written and tested against; a mismatch throws std::runtime_error);
///  - installs mju_user_error, which throws MujocoError instead of exiting the
///    process, and mju_user_warning, which records the text (thread-local,
///    see lastMujocoWarning()) instead of printing it.
/// Note: a throw out of mju_user_error unwinds through MuJoCo's C frames; the
/// mjData it came from may be half-updated, so reset or discard it.
#include <memory>
#include <stdexcept>
#include <string>

// MuJoCo types are forward-declared here (mjModel = struct mjModel_, mjData =
// struct mjData_ in <mujoco/mujoco.h>) so that code outside src/engine and
// src/render never sees the MuJoCo header.
struct mjModel_;
struct mjData_;

namespace fivelink::engine {

/// An error raised by MuJoCo itself (mju_error), with MuJoCo's text.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void ensureMujocoRuntime();

/// Text of the last mju_warning on this thread ("" if none), and a counter of
/// all mju_warning calls in the process.
std::string lastMujocoWarning();
long mujocoWarningCount();

struct ModelDeleter {
  void operator()(mjModel_* m) const;  ///< mj_deleteModel
};
struct DataDeleter {
  void operator()(mjData_* d) const;  ///< mj_deleteData
};
using ModelPtr = std::unique_ptr<mjModel_, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData_, DataDeleter>;

/// MuJoCo's error text (mj_loadXML's buffer spans several lines: "XML parse
/// error 15:\nError=... Line number=1") as one line: a line break becomes
/// "; " (" " after a colon), trailing ones are dropped.
std::string oneLineMujocoText(const std::string& text);

/// Load and compile an MJCF file. Throws std::runtime_error
/// "cannot load MJCF '<path>': <MuJoCo's error text>" (one line) on any
/// failure (missing file, XML syntax, compile error).
ModelPtr loadModel(const std::string& path);

/// Copy of a compiled model, bit for bit in every array. A model whose
/// texture pixels (tex_rgb) are shared with a model kept until exit (a copy
/// made by loadModelCopy() or compileModelCopyFromText(), or a copy of one)
/// is copied sharing them too; any other model is copied whole
/// (mj_copyModel). Never pass a model that shares its pixels to
/// mj_copyModel, which copies one buffer of the whole model's size.
ModelPtr copyModel(const mjModel_* m);
/// A copy of `m` that points to m's texture pixels instead of copying them
/// (a 512 x 512 checker is 0.79 MB of a 0.8 MB plant model; the simulation
/// never reads them and nothing edits them, the renderer uploads them). `m`
/// must outlive the copy and every copy made of it. A model without textures
/// is copied whole.
ModelPtr copyModelSharingTextures(const mjModel_* m);

/// A private copy of the compiled model of `path`. Each distinct file (path,
/// size, modification time and contents) is compiled once per process
/// (mj_loadXML, which MuJoCo 2.2 serialises behind a global lock) and kept
/// read-only until exit; every call returns its own copy of it
/// (copyModelSharingTextures: all but the texture pixels), so callers may
/// edit the copy freely. A copy simulates bit for bit like a fresh load.
/// Thread-safe. Errors as loadModel().
ModelPtr loadModelCopy(const std::string& path);
/// Number of MJCF compilations loadModelCopy() has done in this process.
long compiledModelCount();

/// Divergence / numerical warnings counted in mjData::warning (MuJoCo sets
/// them in mj_checkPos/Vel/Acc, which also reset the data on bad values).
struct WarningReport {
  int badqpos = 0, badqvel = 0, badqacc = 0, badctrl = 0, inertia = 0, contactfull = 0,
      cnstrfull = 0, vgeomfull = 0;
  bool any() const {
    return badqpos || badqvel || badqacc || badctrl || inertia || contactfull || cnstrfull ||
           vgeomfull;
  }
  /// MuJoCo found a NaN/Inf/huge value (> 1e10) and reset the data.
  bool diverged() const { return badqpos || badqvel || badqacc || badctrl; }
  std::string describe() const;  ///< e.g. "BADQACC x3", "" if none
};
WarningReport readWarnings(const mjData_* d);
/// Zero the counters in d->warning.
void clearWarnings(mjData_* d);

}  // namespace fivelink::engine
