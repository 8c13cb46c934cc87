#pragma once
/// The leaderboard (docs/card.md "Leaderboard"): one card per
/// controller-robot entry, the first entry the reference every card.png is
/// normalised to, and renders/cards/leaderboard.json: controllers ×
/// families, the best of each column marked, each cell linking to its card.
///
/// A row is one LeaderboardEntry; a new controller (e.g. one of type
/// "hzd") is one more entry in the list given to runLeaderboard().
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/run/session.h"

namespace fivelink::card {

struct LeaderboardEntry {
  std::string controller;        ///< the row's controller name (e.g. "law40")
  std::string robot;             ///< the row's robot name (e.g. "dehghani")
  std::string scenario;          ///< base scenario, relative to the data root or absolute
  std::string controller_type;   ///< --controller ("" = the scenario's)
  std::vector<std::string> families;  ///< empty = every family
  std::vector<std::pair<std::string, std::string>> sets;  ///< --set KEY=VALUE
  harness::ControllerSource source;   ///< a controller built elsewhere (Python); empty = the factory
  /// Rows are ranked within their group: a walk ("walking") and one double
  /// support without touchdowns ("double_support") do not face the same task.
  std::string group = "walking";
};

/// law (40) and pd_walk on dehghani and rabbit, the sliding-mode DSP
/// controller on muwu2004 with its double-support families (no push, stair
/// or slope: the run is one 0.1 s double support without touchdowns).
std::vector<LeaderboardEntry> defaultLeaderboardEntries();

struct LeaderboardOptions {
  std::vector<LeaderboardEntry> entries;  ///< entries[0] is the reference
  std::string out_dir;                    ///< e.g. renders/cards: NAME/card.{json,png}, leaderboard.json
  int jobs = 2;                           ///< families in parallel within each card
  bool plot = true;
};

/// Runs every card (one after another, each over `jobs`), writes
/// OUT/<controller>_<robot>/ and OUT/leaderboard.json; returns that document.
nlohmann::json runLeaderboard(const LeaderboardOptions& options);

/// The leaderboard from finished cards (entries[i] ↔ cards[i]; `links[i]`
/// the path of card i relative to the leaderboard, `groups[i]` its group):
/// rows, columns, the best of each column within each group (largest
/// threshold, or smallest for a "smallest survived" family; ties all marked).
nlohmann::json leaderboardOf(const std::vector<nlohmann::json>& cards, const std::vector<std::string>& links,
                             const std::vector<std::string>& groups);

/// The leaderboard as a Markdown table (best cells in bold, each value a
/// link to its card), for a report section.
std::string leaderboardMarkdown(const nlohmann::json& leaderboard);

}  // namespace fivelink::card
