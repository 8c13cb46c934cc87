#pragma once
/// CLI options shared by several subcommands.
#include <CLI/CLI.hpp>

#include <string>

#include "model/params.h"

namespace fivelink::apps {

/// `--model NAME` (required): one of the named parameter sets of src/model/params.h.
inline CLI::Option* addModelOption(CLI::App* sub, std::string& model) {
  return sub->add_option("--model", model, "parameter set")
      ->required()
      ->check(CLI::IsMember(model::namedParamsList()));
}

}  // namespace fivelink::apps
