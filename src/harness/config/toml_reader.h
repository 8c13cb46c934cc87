#pragma once
/// The harness reads its files with the one strict reader of src/config
/// (config/toml_reader.h); these names keep its harness spelling.
#include "config/toml_reader.h"
#include "harness/config/scenario_error.h"

namespace fivelink::harness {

using config::parseTomlText;
using config::readTomlFile;
using config::TomlReader;

}  // namespace fivelink::harness
