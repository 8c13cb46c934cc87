#pragma once
/// File I/O of the harness. Atomic output: every file is written to "<path>.tmp" and renamed, so a
/// crash never leaves a half-written file under its final name.
#include <string>

#include <nlohmann/json.hpp>

namespace fivelink::harness {

void writeFileAtomic(const std::string& path, const std::string& content);
void writeJsonAtomic(const std::string& path, const nlohmann::json& j);
/// The whole file as bytes; throws std::runtime_error "PATH: cannot open file".
std::string readText(const std::string& path);
/// Creates the directory (and parents); throws naming it on failure.
void ensureDirectory(const std::string& dir);

}  // namespace fivelink::harness
