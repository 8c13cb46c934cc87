#pragma once
/// Subcommand registry of the `fivelink` CLI. Each apps/cmd_*.cc file adds
/// one subcommand with a static FIVELINK_REGISTER_COMMAND; main.cc only parses
/// flags and dispatches. A callback returns the process exit code; a thrown
/// std::exception becomes one line "fivelink: error: ..." and exit code 1.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace fivelink::cli {

/// Sets up a subcommand on `parent`; the returned function runs it.
using CommandSetup = std::function<std::function<int()>(CLI::App& parent)>;

struct CommandEntry {
  std::string name;
  CommandSetup setup;
};

inline std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

inline bool registerCommand(std::string name, CommandSetup setup) {
  commandRegistry().push_back({std::move(name), std::move(setup)});
  return true;
}

}  // namespace fivelink::cli

#define FIVELINK_CONCAT_INNER(a, b) a##b
#define FIVELINK_CONCAT(a, b) FIVELINK_CONCAT_INNER(a, b)
#define FIVELINK_REGISTER_COMMAND(name, setup) \
  static const bool FIVELINK_CONCAT(fivelink_registered_, __LINE__) = \
      ::fivelink::cli::registerCommand(name, setup)
