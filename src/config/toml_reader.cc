#include "config/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "config/key_suggestion.h"

namespace fivelink::config {

namespace {
/// toml++ quotes the offending text in some descriptions; a control
/// character there must not break the one-line error.
std::string oneLine(std::string_view text) {
  std::string out;
  for (const char c : text) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
  return out;
}

const toml::table& emptyTable() {
  static const toml::table empty;
  return empty;
}
}  // namespace

TomlReader::TomlReader(const toml::table& table, std::string source, std::string prefix,
                       std::map<std::string, uint32_t> lines)
    : table_(&table), lines_(std::move(lines)), source_(std::move(source)), prefix_(std::move(prefix)) {}

int TomlReader::lineOf(const std::string& key) const {
  if (key.empty()) return static_cast<int>(table_->source().begin.line);
  const toml::node* n = table_->get(key);
  auto line = n ? n->source().begin.line : table_->source().begin.line;
  if (line == 0 && lines_.count(key)) line = lines_.at(key);
  return static_cast<int>(line);
}

std::string TomlReader::where(const std::string& key) const {
  // Every key a scenario reads gets its "FILE:LINE: key 'k'" (most are never
  // printed): appended, not formatted.
  const int line = lineOf(key);
  const std::string name = printable(dotted(key));
  std::string out;
  out.reserve(source_.size() + name.size() + 20);
  out += source_;
  if (line != 0) {  // keys set by a sweep (setKey) have no source line
    out += ':';
    out += std::to_string(line);
  }
  out += ": key '";
  out += name;
  out += '\'';
  return out;
}

const toml::node* TomlReader::get(const std::string& key) {
  read_.insert(key);
  return table_->get(key);
}

bool TomlReader::has(const std::string& key) const { return table_->contains(key); }

void TomlReader::require(const std::string& key) const {
  if (has(key)) return;
  const int line = lineOf();
  throw ConfigError(line > 0 ? fmt::format("{}:{}: missing key '{}'", source_, line, dotted(key))
                             : fmt::format("{}: missing key '{}'", source_, dotted(key)));
}

bool TomlReader::take(const std::string& key) { return get(key) != nullptr; }

const toml::node* TomlReader::node(const std::string& key) { return get(key); }

std::vector<TomlReader> TomlReader::tableArray(const std::string& key) {
  std::vector<TomlReader> out;
  const toml::node* n = get(key);
  if (!n) return out;
  const toml::array* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables())
    throw ConfigError(fmt::format("{} must be an array of tables [[{}]]", where(key), dotted(key)));
  for (size_t i = 0; i < arr->size(); ++i)
    out.emplace_back(*arr->get(i)->as_table(), source_, fmt::format("{}[{}].", dotted(key), i));
  return out;
}

double TomlReader::number(const std::string& key, double fallback, double lo, double hi,
                          const std::string& unit, bool lo_open) {
  const toml::node* n = get(key);
  double v = fallback;
  if (n) {
    if (auto d = n->value_exact<double>()) v = *d;
    else if (auto i = n->value_exact<int64_t>()) v = static_cast<double>(*i);
    else throw ConfigError(fmt::format("{} must be a number{}", where(key), unit.empty() ? "" : " (" + unit + ")"));
  }
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok) {
    throw ConfigError(fmt::format("{} = {} is outside {}{}, {}]{}", where(key), v,
                                    lo_open ? "(" : "[", lo, hi, unit.empty() ? "" : " " + unit));
  }
  return v;
}

std::optional<double> TomlReader::optionalNumber(const std::string& key, double lo, double hi,
                                                 const std::string& unit, bool lo_open) {
  if (!has(key)) {
    read_.insert(key);
    return std::nullopt;
  }
  return number(key, 0.0, lo, hi, unit, lo_open);
}

int TomlReader::integer(const std::string& key, int fallback, int lo, int hi) {
  return static_cast<int>(integer64(key, fallback, lo, hi));
}

int64_t TomlReader::integer64(const std::string& key, int64_t fallback, int64_t lo, int64_t hi) {
  const toml::node* n = get(key);
  int64_t v = fallback;
  if (n) {
    auto i = n->value_exact<int64_t>();
    if (!i) throw ConfigError(fmt::format("{} must be an integer in [{}, {}]", where(key), lo, hi));
    v = *i;
  }
  if (v < lo || v > hi)
    throw ConfigError(fmt::format("{} = {} is outside [{}, {}]", where(key), v, lo, hi));
  return v;
}

bool TomlReader::boolean(const std::string& key, bool fallback) {
  const toml::node* n = get(key);
  if (!n) return fallback;
  auto b = n->value_exact<bool>();
  if (!b) throw ConfigError(fmt::format("{} must be true or false", where(key)));
  return *b;
}

std::string TomlReader::string(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& allowed) {
  const toml::node* n = get(key);
  std::string v = fallback;
  if (n) {
    auto s = n->value_exact<std::string>();
    if (!s) throw ConfigError(fmt::format("{} must be a string", where(key)));
    v = *s;
  }
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    throw ConfigError(
        fmt::format("{} = \"{}\" is not one of: {}", where(key), v, fmt::join(allowed, ", ")));
  }
  return v;
}

std::vector<double> TomlReader::numbers(const std::string& key, const std::vector<double>& fallback,
                                        size_t n, double lo, double hi, const std::string& unit) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  const toml::array* arr = node->as_array();
  if (!arr || arr->size() != n)
    throw ConfigError(fmt::format("{} must be an array of {} numbers ({})", where(key), n, unit));
  std::vector<double> out;
  for (const auto& el : *arr) {
    double v;
    if (auto d = el.value_exact<double>()) v = *d;
    else if (auto i = el.value_exact<int64_t>()) v = static_cast<double>(*i);
    else throw ConfigError(fmt::format("{} must hold numbers ({})", where(key), unit));
    if (!std::isfinite(v) || v < lo || v > hi)
      throw ConfigError(fmt::format("{} element {} is outside [{}, {}] {}", where(key), v, lo, hi, unit));
    out.push_back(v);
  }
  return out;
}

TomlReader TomlReader::sub(const std::string& key) {
  const toml::node* n = get(key);
  if (!n) return TomlReader(emptyTable(), source_, dotted(key) + ".");
  const toml::table* t = n->as_table();
  if (!t) throw ConfigError(fmt::format("{} must be a table", where(key)));
  return TomlReader(*t, source_, dotted(key) + ".");
}

const toml::table* TomlReader::rawTable(const std::string& key) {
  const toml::node* n = get(key);
  if (!n) return nullptr;
  const toml::table* t = n->as_table();
  if (!t) throw ConfigError(fmt::format("{} must be a table", where(key)));
  return t;
}

void TomlReader::unknownKey(const std::string& key, const std::string& allowed_list,
                            const std::vector<std::string>& known) const {
  const int line = lineOf(key);
  const std::string at = line > 0 ? fmt::format("{}:{}", source_, line) : source_;
  const std::string allowed = allowed_list.empty() ? "" : " (allowed: " + allowed_list + ")";
  throw ConfigError(
      fmt::format("{}: unknown key '{}'{}{}", at, dotted(key), allowed, didYouMean(key, known, prefix_)));
}

void TomlReader::only(const std::vector<std::string>& allowed) const {
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      unknownKey(key, fmt::format("{}", fmt::join(allowed, ", ")), allowed);
  }
}

void TomlReader::finish() const {
  const std::vector<std::string> known(read_.begin(), read_.end());
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (!read_.count(key)) unknownKey(key, "", known);
  }
}

toml::table parseTomlText(std::string_view text, const std::string& source) {
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ConfigError(fmt::format("{}:{}: TOML syntax error: {}", source, e.source().begin.line,
                                    oneLine(e.description())));
  }
  if (table.empty()) throw ConfigError(fmt::format("{}: no keys (empty file or only comments)", source));
  return table;
}

toml::table readTomlFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw ConfigError(fmt::format("{}: file does not exist", path));
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw ConfigError(fmt::format("{}: cannot read the file", path));
  return parseTomlText(text.str(), path);
}

}  // namespace fivelink::config
