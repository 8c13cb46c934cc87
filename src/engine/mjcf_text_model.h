#pragma once
/// Compile an MJCF document held in memory (MuJoCo 2.2.2: mj_loadXML reads it
/// from a one-file virtual file system, mjVFS): the plants generated from robot
/// files and the plant MJCF with extra terrain boxes of a rough-ground run. The
/// text must not refer to other files (meshes, includes) by relative path.
/// Thread-safe: MuJoCo 2.2 serialises mj_loadXML behind its own global lock.
#include <string>

#include "engine/mujoco_runtime.h"

namespace fivelink::engine {

/// Compiles `xml`. Throws std::runtime_error "cannot compile MJCF '<label>':
/// <MuJoCo's error text>" on any failure. `label` names the document in errors.
ModelPtr compileModelFromText(const std::string& xml, const std::string& label);

/// A private copy of the compiled model of `xml` (compiled once per process per
/// distinct text, like loadModelCopy()). Thread-safe.
ModelPtr compileModelCopyFromText(const std::string& xml, const std::string& label);

}  // namespace fivelink::engine
