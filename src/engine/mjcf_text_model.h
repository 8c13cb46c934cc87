#pragma once
/// Compiling an MJCF document held in memory (MuJoCo 2.2.2's mjVFS): for
/// models the harness writes itself, e.g. the plant MJCF with extra terrain
/// boxes of a rough-ground run. The text must not refer to other files
/// (meshes, includes) by relative path.
#include <string>

#include "engine/mujoco_runtime.h"

namespace fivelink::engine {

/// Compiles `xml`. `label` names the text in errors: std::runtime_error
/// "cannot compile MJCF '<label>': <MuJoCo's error text>". Thread-safe
/// (compilations are serialised, as MuJoCo 2.2's XML parser needs).
ModelPtr compileModelFromText(const std::string& xml, const std::string& label);

}  // namespace fivelink::engine
