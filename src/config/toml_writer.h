#pragma once
/// TOML text of a table with every number printed the shortest way that
/// reads back to the same double (0.6, not 0.59999999999999998): what
/// scenario.resolved.toml is written with. Plain values of a table come
/// before its sub-tables ([a.b]) and arrays of tables ([[a.c]]); keys that
/// are not bare ([A-Za-z0-9_-]+) are quoted.
#include <string>

#include "config/toml_reader.h"

namespace fivelink::config {

/// A double as TOML: shortest round-trip digits (fmt's default), always
/// with a '.' or an exponent so that it reads back as a float; inf, -inf, nan.
std::string tomlNumber(double value);

/// The whole table as a TOML document.
std::string tomlText(const Table& table);

}  // namespace fivelink::config
