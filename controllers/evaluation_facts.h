#pragma once
/// Model-side facts a controller's builder hands the harness for its
/// evaluation of the run (e.g. the gait's Poincaré fixed point, or what the
/// analytic replay of a time-scale walk needs). They are never used to
/// control. The list is keyed by the fact's type: a builder adds a value of
/// any copyable type, the harness asks for the types it knows with find<T>().
/// A controller type with nothing to hand over adds nothing, and the fact
/// types stay in headers next to what they describe, not in the registry.
///
/// One fact per type: adding a second of the same type throws
/// std::logic_error (two code paths of one builder disagreeing about a fact
/// is a bug; keeping either one silently would hide it).
///
/// Read once per run at set-up and after the run; not for a hot path.
#include <any>
#include <map>
#include <stdexcept>
#include <type_traits>
#include <typeindex>
#include <typeinfo>
#include <utility>

namespace fivelink::controllers {

class EvaluationFacts {
 public:
  /// Adds `fact`; throws std::logic_error if a fact of type T is already held.
  template <class T>
  void add(T fact) {
    static_assert(std::is_same_v<T, std::decay_t<T>>, "a fact is held by value");
    const auto [it, inserted] = facts_.try_emplace(std::type_index(typeid(T)), std::move(fact));
    if (!inserted) throw std::logic_error("EvaluationFacts::add: a fact of this type was already added");
  }

  /// The fact of type T, or nullptr when none was added.
  template <class T>
  const T* find() const {
    static_assert(std::is_same_v<T, std::decay_t<T>>, "look a fact up by its value type");
    const auto it = facts_.find(std::type_index(typeid(T)));
    return it == facts_.end() ? nullptr : std::any_cast<T>(&it->second);
  }

  size_t size() const { return facts_.size(); }
  bool empty() const { return facts_.empty(); }

 private:
  std::map<std::type_index, std::any> facts_;
};

}  // namespace fivelink::controllers
