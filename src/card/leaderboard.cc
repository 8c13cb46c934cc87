#include "card/leaderboard.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "card/card.h"
#include "common/data_paths.h"
#include "harness/output/output_files.h"

namespace fivelink::card {
namespace fs = std::filesystem;

std::vector<LeaderboardEntry> defaultLeaderboardEntries() {
  const std::vector<std::string> dsp_families = {"push_dsp_forward", "sensor_delay", "sensor_noise",     "torque_limit", "motor_lag",
                                                 "mass_error_plus", "mass_error_minus", "low_friction", "soft_ground"};
  return {
      {"law40", "dehghani", "scenarios/dehghani_nominal.toml", "", {}, {}, {}},
      {"law40", "rabbit", "scenarios/rabbit_nominal.toml", "", {}, {}, {}},
      {"pd_walk", "dehghani", "scenarios/dehghani_pd_walk.toml", "", {}, {}, {}},
      {"pd_walk", "rabbit", "scenarios/rabbit_nominal.toml", "pd_walk", {}, {}, {}},
      // One 0.1 s double support: no touchdowns, so the run survives when it completes.
      {"dsp_smc", "muwu2004", "scenarios/muwu_dsp_nominal.toml", "", dsp_families,
       {{"stop.duration", "0.1"}, {"stop.max_steps", "0"}}, {}, "double_support"},
  };
}

nlohmann::json leaderboardOf(const std::vector<nlohmann::json>& cards, const std::vector<std::string>& links,
                             const std::vector<std::string>& groups) {
  // Columns: every family of any card, in the card order.
  std::vector<std::string> columns;
  std::map<std::string, nlohmann::json> column_info;
  for (const Family& f : cardFamilies())
    for (const nlohmann::json& c : cards)
      for (const nlohmann::json& fam : c["families"])
        if (fam["name"] == f.name && !column_info.count(f.name)) {
          columns.push_back(f.name);
          column_info[f.name] = {{"family", f.name}, {"unit", fam["unit"]}, {"harder", fam["harder"]},
                                 {"threshold_is", fam["threshold_is"]}};
        }
  nlohmann::json rows = nlohmann::json::array();
  for (size_t i = 0; i < cards.size(); ++i) {
    nlohmann::json cells = nlohmann::json::object();
    for (const nlohmann::json& fam : cards[i]["families"])
      cells[fam["name"].get<std::string>()] = {{"threshold", fam["threshold"]},
                                               {"monotone", fam["monotone"]},
                                               {"whole_range_survived", fam["whole_range_survived"]},
                                               {"note", fam["note"]},
                                               {"best", false},
                                               {"card", links[i]}};
    rows.push_back({{"controller", cards[i]["controller"]},
                    {"robot", cards[i]["robot"]},
                    {"scenario", cards[i]["scenario"]},
                    {"card", links[i]},
                    {"group", groups[i]},
                    {"wall_s", cards[i]["wall_s"]},
                    {"cells", cells}});
  }
  nlohmann::json best = nlohmann::json::object();
  std::vector<std::string> group_names;
  for (const std::string& g : groups)
    if (std::find(group_names.begin(), group_names.end(), g) == group_names.end()) group_names.push_back(g);
  for (const std::string& col : columns) {
    const bool larger = column_info[col]["harder"] == "larger";
    nlohmann::json who = nlohmann::json::array();
    for (const std::string& g : group_names) {
      std::optional<double> top;
      for (size_t i = 0; i < rows.size(); ++i)
        if (groups[i] == g && rows[i]["cells"].contains(col) && rows[i]["cells"][col]["threshold"].is_number()) {
          const double v = rows[i]["cells"][col]["threshold"];
          if (!top || (larger ? v > *top : v < *top)) top = v;
        }
      for (size_t i = 0; i < rows.size(); ++i) {
        nlohmann::json& cell = rows[i]["cells"];
        if (groups[i] == g && top && cell.contains(col) && cell[col]["threshold"].is_number() &&
            cell[col]["threshold"].get<double>() == *top) {
          cell[col]["best"] = true;
          who.push_back(i);
        }
      }
    }
    best[col] = who;
  }
  nlohmann::json cols = nlohmann::json::array();
  for (const std::string& c : columns) cols.push_back(column_info[c]);
  return {{"schema", "fivelink-leaderboard/1"},
          {"reference", rows.empty() ? nlohmann::json() : nlohmann::json{{"controller", rows[0]["controller"]},
                                                                        {"robot", rows[0]["robot"]}}},
          {"columns", cols},
          {"rows", rows},
          {"best", best}};
}

std::string leaderboardMarkdown(const nlohmann::json& lb) {
  std::string head = "| controller | robot |", rule = "| --- | --- |";
  for (const nlohmann::json& c : lb["columns"]) {
    const std::string unit = c["unit"] == "1" ? "" : " (" + c["unit"].get<std::string>() + ")";
    head += fmt::format(" {}{}{} |", c["family"].get<std::string>(), unit, c["harder"] == "smaller" ? " ↓" : "");
    rule += " ---: |";
  }
  std::string s = head + " group |\n" + rule + " --- |\n";
  for (const nlohmann::json& r : lb["rows"]) {
    s += fmt::format("| [{}]({}) | {} |", r["controller"].get<std::string>(), r["card"].get<std::string>(),
                     r["robot"].get<std::string>());
    for (const nlohmann::json& c : lb["columns"]) {
      const std::string col = c["family"];
      if (!r["cells"].contains(col)) {
        s += " |";
        continue;
      }
      const nlohmann::json& cell = r["cells"][col];
      std::string v = cell["threshold"].is_number() ? fmt::format("{:.3g}", cell["threshold"].get<double>()) : "–";
      if (cell["whole_range_survived"].get<bool>()) v = "≥ " + v;
      if (!cell["monotone"].get<bool>()) v += " !";
      if (cell["best"].get<bool>()) v = "**" + v + "**";
      s += " " + v + " |";
    }
    s += " " + r["group"].get<std::string>() + " |\n";
  }
  return s;
}

nlohmann::json runLeaderboard(const LeaderboardOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  harness::prepareOutputFolder(o.out_dir);
  std::vector<nlohmann::json> cards;
  std::vector<std::string> links, groups;
  for (size_t i = 0; i < o.entries.size(); ++i) {
    const LeaderboardEntry& e = o.entries[i];
    const std::string name = e.controller + "_" + e.robot;
    CardOptions c;
    c.scenario = fs::path(e.scenario).is_absolute() ? e.scenario : common::dataPath(e.scenario).string();
    c.controller_type = e.controller_type;
    c.families = e.families;
    c.sets = e.sets;
    c.jobs = o.jobs;
    c.out_dir = (fs::path(o.out_dir) / name).string();
    c.controller = e.source;
    c.controller_label = e.controller;
    c.plot = o.plot;
    if (i > 0) c.reference = cards[0];
    cards.push_back(scoreCard(c));
    links.push_back(name + "/card.json");
    groups.push_back(e.group);
  }
  nlohmann::json lb = leaderboardOf(cards, links, groups);
  lb["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  lb["jobs"] = o.jobs;
  harness::writeJsonAtomic((fs::path(o.out_dir) / "leaderboard.json").string(), lb);
  harness::writeFileAtomic((fs::path(o.out_dir) / "leaderboard.md").string(), leaderboardMarkdown(lb));
  return lb;
}

}  // namespace fivelink::card
