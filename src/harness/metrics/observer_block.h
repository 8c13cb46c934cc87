#pragma once
/// What a registered observer (observer_registry.h) hands the run's summary:
/// one named block of typed leaves. summary_json.cc writes each block as
/// "metrics.<name>" = {leaf: value, ...} without knowing the observer, and a
/// sweep's results.csv gets one "<name>.<leaf>" cell per numeric leaf.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace fivelink::harness {

/// A leaf's value; std::monostate is written as null.
using ObserverValue = std::variant<std::monostate, bool, int64_t, double, std::string, std::vector<double>>;

struct ObserverLeaf {
  std::string key;  ///< the leaf's name inside the block
  ObserverValue value;
};

struct ObserverBlock {
  std::string name;  ///< the key under "metrics" (the observer's registered name)
  std::vector<ObserverLeaf> leaves;

  /// Appends a leaf; returns *this for chaining.
  ObserverBlock& add(std::string key, ObserverValue value) {
    leaves.push_back({std::move(key), std::move(value)});
    return *this;
  }
  /// nullptr when the block has no such leaf.
  const ObserverValue* find(const std::string& key) const {
    for (const ObserverLeaf& l : leaves)
      if (l.key == key) return &l.value;
    return nullptr;
  }
};

/// The block called `name` in `blocks`, nullptr when absent.
inline const ObserverBlock* findBlock(const std::vector<ObserverBlock>& blocks, const std::string& name) {
  for (const ObserverBlock& b : blocks)
    if (b.name == name) return &b;
  return nullptr;
}

}  // namespace fivelink::harness
