#pragma once
/// What exists, read from the same places the harness uses: robot files
/// (models/robots/*.toml under the data root), controller types (the
/// controller registry), disturbance kinds (the disturbance key table),
/// scenarios (scenarios/*.toml), robustness maps
/// (scenarios/suite_maps/*.toml, plus the built-in Poincaré domain of
/// `fivelink map --domain`) and the registered observers (the observer
/// registry, harness/metrics/observer_registry.h). `fivelink list` prints these lists; the lists in
/// docs/ are generated from their built-in entries (generatedBlocks()).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fivelink::harness {

enum class CatalogKind { kRobots, kControllers, kDisturbances, kScenarios, kMaps, kObservers };

/// "robots", "controllers", "disturbances", "scenarios", "maps", "observers".
const std::vector<std::string>& catalogKindNames();
/// nullopt for a name not in catalogKindNames().
std::optional<CatalogKind> catalogKindOf(const std::string& name);

struct CatalogEntry {
  std::string name;
  std::string source;   ///< "built-in (FILE.cc)", "user (FILE.cc)" or the file's path
  bool builtin = true;  ///< false: a controller type, disturbance kind or observer registered from a user's own file
  std::string summary;  ///< one line
  std::optional<bool> suite;  ///< scenarios: part of `fivelink suite`
  std::string problem;        ///< non-empty: the file does not load (the one-line error)
};

/// Every entry of one list, sorted by name (scenarios and maps: by file).
/// A file that does not load is an entry with `problem` set.
std::vector<CatalogEntry> catalogEntries(CatalogKind kind);

/// One JSON object per entry: name, source, builtin, summary (and suite,
/// problem where set).
nlohmann::ordered_json catalogJson(const std::vector<CatalogEntry>& entries);

/// The Markdown table of the built-in entries of `kind` (robots,
/// controllers, disturbances or observers), as it stands in the generated blocks of docs/.
std::string catalogMarkdown(CatalogKind kind);

/// `text` with every generated block rewritten from the code. A block is
///   <!-- generated: KIND (fivelink keys --update-docs) -->
///   ...
///   <!-- end generated: KIND -->
/// with KIND one of robots, controllers, disturbances, observers. Throws
/// std::invalid_argument naming `file` and the line of a block without its
/// end or of an unknown KIND.
std::string withGeneratedBlocks(const std::string& text, const std::string& file);

/// The files under the data root that hold generated blocks, relative to it.
const std::vector<std::string>& filesWithGeneratedBlocks();

}  // namespace fivelink::harness
