// `fivelink score SCENARIO [--controller TYPE] [--families a,b,...]
// [--set KEY=VALUE ...] [--reference CARD.json] [--jobs N] --out DIR`: the
// robustness card (card/card.h, docs/card.md): per family the threshold at
// which the walk stops surviving; writes DIR/card.json, DIR/card.png and
// DIR/families/NAME.toml, prints the table and its wall time.
// `fivelink score --leaderboard --out DIR`: the leaderboard (card/leaderboard.h).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "card/card.h"
#include "card/leaderboard.h"
#include "command_registry.h"
#include "harness/output/output_files.h"
#include "harness/sweep/sweep.h"

namespace {

struct ScoreArgs {
  std::string scenario, out_dir, controller, reference;
  std::vector<std::string> families, sets;
  int jobs = 2;
  bool no_plot = false, leaderboard = false;
};

std::function<int()> setupScore(CLI::App& parent) {
  auto args = std::make_shared<ScoreArgs>();
  auto* cmd = parent.add_subcommand(
      "score", "Robustness card: per disturbance family the threshold at which the walk stops surviving (docs/card.md)");
  cmd->add_option("scenario", args->scenario, "base scenario (TOML)")->check(CLI::ExistingFile);
  cmd->add_flag("--leaderboard", args->leaderboard,
                "instead of SCENARIO: the leaderboard's cards (law40, pd_walk on dehghani and rabbit, the DSP "
                "controller) and DIR/leaderboard.json");
  cmd->add_option("--out", args->out_dir, "output folder (card.json, card.png, families/)")->required();
  cmd->add_option("--controller", args->controller, "controller type instead of the scenario's (its default options)");
  cmd->add_option("--families", args->families, "families to score, comma-separated (default: all)")->delimiter(',');
  cmd->add_option("--set", args->sets, "KEY=VALUE on every family that has KEY (repeatable)");
  cmd->add_option("--reference", args->reference, "a card.json the bars of card.png are normalised to")
      ->check(CLI::ExistingFile);
  cmd->add_option("--jobs,-j", args->jobs, "worker threads (families in parallel)")->check(CLI::Range(1, 1024));
  cmd->add_flag("--no-plot", args->no_plot, "skip card.png");
  return [args]() {
    using namespace fivelink;
    const auto t0 = std::chrono::steady_clock::now();
    if (args->leaderboard == !args->scenario.empty()) {
      std::fprintf(stderr, "fivelink score: give a scenario or --leaderboard (not both)\n");
      return cli::kExitUsage;
    }
    if (args->leaderboard) {
      card::LeaderboardOptions lo;
      lo.entries = card::defaultLeaderboardEntries();
      lo.out_dir = args->out_dir;
      lo.jobs = args->jobs;
      lo.plot = !args->no_plot;
      harness::tuneAllocatorForSweeps();
      const nlohmann::json lb = card::runLeaderboard(lo);
      std::cout << card::leaderboardMarkdown(lb);
      std::printf("leaderboard: %zu cards in %.1f s wall on %d jobs -> %s/leaderboard.json\n", lb["rows"].size(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), args->jobs,
                  args->out_dir.c_str());
      return cli::kExitSuccess;
    }
    card::CardOptions o;
    o.scenario = args->scenario;
    o.controller_type = args->controller;
    o.families = args->families;
    for (const std::string& s : args->sets) {
      const size_t eq = s.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::fprintf(stderr, "fivelink score: --set %s: expected KEY=VALUE\n", s.c_str());
        return cli::kExitUsage;
      }
      o.sets.emplace_back(s.substr(0, eq), s.substr(eq + 1));
    }
    if (!args->reference.empty()) {
      try {
        o.reference = nlohmann::json::parse(harness::readText(args->reference));
      } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(args->reference + ": not a card.json (" + e.what() + ")");
      }
      if (!o.reference.contains("families") || !o.reference["families"].is_array())
        throw std::runtime_error(args->reference + ": key 'families' must be the array of a card.json");
    }
    o.jobs = args->jobs;
    o.out_dir = args->out_dir;
    o.plot = !args->no_plot;
    harness::tuneAllocatorForSweeps();
    const nlohmann::json c = card::scoreCard(o);
    std::cout << card::cardTable(c);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("card %s on %s: %zu families in %.1f s wall on %d jobs -> %s\n", c["controller"].get<std::string>().c_str(),
                c["robot"].get<std::string>().c_str(), c["families"].size(), wall, c["jobs"].get<int>(),
                args->out_dir.c_str());
    return cli::kExitSuccess;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("score", setupScore);
