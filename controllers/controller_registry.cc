#include "controllers/controller_registry.h"

#include <fmt/format.h>

namespace fivelink::controllers {
namespace {
std::map<std::string, ControllerType>& registry() {
  static std::map<std::string, ControllerType> r;
  return r;
}
}  // namespace

OptionKey numberOption(std::string key, double fallback, double lo, double hi, std::string unit,
                       std::string meaning, bool lo_open) {
  return config::numberKey(std::move(key), lo, hi, std::move(unit), std::move(meaning), fallback, lo_open);
}

OptionKey integerOption(std::string key, int64_t fallback, int64_t lo, int64_t hi, std::string meaning) {
  return config::integerKey(std::move(key), lo, hi, std::move(meaning), fallback);
}

OptionKey boolOption(std::string key, bool fallback, std::string meaning) {
  return config::boolKey(std::move(key), fallback, std::move(meaning));
}

OptionKey stringOption(std::string key, std::string fallback, std::vector<std::string> allowed,
                       std::string meaning) {
  return config::stringKey(std::move(key), std::move(allowed), std::move(fallback), std::move(meaning));
}

OptionKey numbersOption(std::string key, std::vector<double> fallback, size_t count, double lo, double hi,
                        std::string unit, std::string meaning, std::string default_doc) {
  // An empty fallback means "no default" (the builder derives one).
  return config::fixedNumberListKey(std::move(key), std::move(fallback), count, lo, hi, std::move(unit),
                                    std::move(meaning), std::move(default_doc));
}

const OptionValue& Options::at(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw BuildError(fmt::format("controller option '{}' is not declared", key));
  return it->second;
}

template <class T>
static const T& typed(const OptionValue& v, const std::string& key, const char* what) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw BuildError(fmt::format("controller option '{}' is not {}", key, what));
}

double Options::number(const std::string& key) const { return typed<double>(at(key), key, "a number"); }
int64_t Options::integer(const std::string& key) const { return typed<int64_t>(at(key), key, "an integer"); }
bool Options::boolean(const std::string& key) const { return typed<bool>(at(key), key, "a boolean"); }
const std::string& Options::string(const std::string& key) const {
  return typed<std::string>(at(key), key, "a string");
}
const std::vector<double>& Options::numbers(const std::string& key) const {
  static const std::vector<double> kNone;
  const OptionValue& v = at(key);
  if (std::holds_alternative<std::monostate>(v)) return kNone;
  return typed<std::vector<double>>(v, key, "a list of numbers");
}

std::string Options::where(const std::string& key) const {
  const auto it = where_.find(key);
  return it == where_.end() ? fmt::format("key 'controller.options.{}'", key) : it->second;
}

void Options::set(const std::string& key, OptionValue v, bool given, std::string where) {
  values_[key] = std::move(v);
  if (given) given_.insert(key);
  where_[key] = std::move(where);
}

const std::map<std::string, ControllerType>& controllerRegistry() { return registry(); }

std::vector<std::string> builtinControllerTypes() {
  std::vector<std::string> names;
  for (const auto& [name, type] : registry())
    if (type.builtin) names.push_back(name);
  return names;
}

const ControllerType* findControllerType(const std::string& name) {
  const auto it = registry().find(name);
  return it == registry().end() ? nullptr : &it->second;
}

bool registerController(ControllerType type) {
  const std::string name = type.name;
  if (!registry().emplace(name, std::move(type)).second)
    throw std::logic_error(fmt::format("controller type '{}' registered twice", name));
  return true;
}

std::string initialStateRefusal(const std::string& theta_where, const std::string& dtheta_where,
                                const std::string& who, const std::string& how, const std::string& instead) {
  const std::string& where = theta_where.empty() ? dtheta_where : theta_where;
  if (where.empty()) return "";
  return fmt::format("{}: {} starts {}, never at a given initial.theta/initial.dtheta; remove the key ({})", where,
                     who, how, instead);
}

void startOnOwnState(ControllerBuild& b, const BuildInputs& in, const model::ChainState& x0, const std::string& type,
                     const std::string& how, const std::string& instead) {
  const std::string refusal = initialStateRefusal(in.theta_where, in.dtheta_where,
                                                  fmt::format("controller.type = \"{}\"", type), how, instead);
  if (!refusal.empty()) throw BuildError(refusal);
  b.initial = in.initial;
  b.initial.theta = x0.theta;
  b.initial.dtheta = x0.dtheta;
  b.initial.v_W_base.setZero();
}

}  // namespace fivelink::controllers
