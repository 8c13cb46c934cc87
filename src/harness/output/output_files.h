#pragma once
/// File I/O of the harness. Atomic output: every file is written to "<path>.tmp" and renamed, so a
/// crash never leaves a half-written file under its final name, and a failed write (a full disk)
/// removes the temporary file and throws std::runtime_error naming it and the reason.
#include <string>

#include <nlohmann/json.hpp>

namespace fivelink::harness {

void writeFileAtomic(const std::string& path, const std::string& content);
void writeJsonAtomic(const std::string& path, const nlohmann::json& j);
/// The whole file as bytes; throws std::runtime_error "PATH: cannot open file".
std::string readText(const std::string& path);
/// Creates the directory (and parents); throws naming it on failure.
void ensureDirectory(const std::string& dir);
/// An --out folder before any work starts: created if missing; throws
/// std::runtime_error "DIR: ..." when it is a file, cannot be created, or a
/// file cannot be created in it (read-only mount, no permission).
void prepareOutputFolder(const std::string& dir);

}  // namespace fivelink::harness
