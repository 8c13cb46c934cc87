#include "gait/gait_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>


namespace fivelink::gait {
namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  throw std::runtime_error(fmt::format("gait file {}: key '{}': {}", origin, key, what));
}

double number(const nlohmann::json& doc, const std::string& origin, const char* key, double lo,
              double hi) {
  if (!doc.contains(key)) fail(origin, key, fmt::format("missing (number in ({}, {}]) ", lo, hi));
  const auto& v = doc.at(key);
  if (!v.is_number()) fail(origin, key, "must be a number");
  const double x = v.get<double>();
  if (!(std::isfinite(x) && x > lo && x <= hi))
    fail(origin, key, fmt::format("{} is outside ({}, {}]", x, lo, hi));
  return x;
}

bool isRobotName(const std::string& s) {
  return !s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") == std::string::npos;
}

}  // namespace

GaitRobot parseGaitRobot(const nlohmann::json& doc, const std::string& origin) {
  GaitRobot r;
  if (!doc.contains("robot")) {
    if (!doc.contains("params") || !doc.at("params").is_string() || !isRobotName(doc.at("params")))
      fail(origin, "robot",
           "missing (an object {\"name\", \"file\", \"hash\"} naming the robot the gait was designed for; "
           "older files: \"params\" = a robot name under models/robots/)");
    r.name = doc.at("params").get<std::string>();
    return r;
  }
  const auto& b = doc.at("robot");
  if (!b.is_object()) fail(origin, "robot", "must be an object {\"name\", \"file\", \"hash\"}");
  auto text = [&](const char* key, const char* what) {
    if (!b.contains(key) || !b.at(key).is_string() || b.at(key).get<std::string>().empty())
      fail(origin, fmt::format("robot.{}", key), fmt::format("missing or not a string ({})", what));
    return b.at(key).get<std::string>();
  };
  r.name = text("name", "the robot file's name, [a-z0-9_-]+");
  if (!isRobotName(r.name)) fail(origin, "robot.name", fmt::format("'{}' must match [a-z0-9_-]+", r.name));
  const std::filesystem::path file = text("file", "the robot file's path, relative to the gait file's folder");
  r.file = file.is_absolute() ? file.string()
                              : (std::filesystem::path(origin).parent_path() / file).lexically_normal().string();
  r.hash = text("hash", "\"fnv1a64:\" and 16 hex digits");
  if (r.hash.size() != 24 || r.hash.compare(0, 8, "fnv1a64:") != 0 ||
      r.hash.find_first_not_of("0123456789abcdef", 8) != std::string::npos)
    fail(origin, "robot.hash", fmt::format("'{}' must be \"fnv1a64:\" and 16 lower-case hex digits", r.hash));
  return r;
}

model::Leg parseStanceLeg(const nlohmann::json& doc, const std::string& origin) {
  if (!doc.contains("stance_leg")) return model::Leg::kLeft;
  const auto& v = doc.at("stance_leg");
  if (v == "left") return model::Leg::kLeft;
  if (v == "right") return model::Leg::kRight;
  fail(origin, "stance_leg", "must be \"left\" or \"right\"");
}

nlohmann::json parseGaitJson(std::string_view text, const std::string& origin) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e999
    // Python's json.dump writes NaN/Infinity for non-finite floats; JSON has no such numbers.
    const bool non_finite = text.find("NaN") != std::string_view::npos ||
                            text.find("Infinity") != std::string_view::npos;
    throw std::runtime_error(fmt::format("gait file {}: invalid JSON: {}{}", origin, e.what(),
                                         non_finite ? " (NaN and Infinity are not JSON numbers: every "
                                                      "value must be a finite number)"
                                                    : ""));
  }
}

GaitFile parseGait(const nlohmann::json& doc, const std::string& origin) {
  if (!doc.is_object()) fail(origin, "<root>", "must be a JSON object");
  if (!doc.contains("format") || doc.at("format") != "fivelink-gait-v1")
    fail(origin, "format", "must be \"fivelink-gait-v1\"");
  if (doc.contains("method") && doc.at("method") != "time_scale")
    fail(origin, "method",
         fmt::format("{} is not a time-scale gait (allowed here: \"time_scale\" or no key; an \"hzd\" gait "
                     "is read by gait/hzd/hzd_gait_file.h, controller.type = \"hzd\")",
                     doc.at("method").dump()));
  GaitFile g;
  g.robot = parseGaitRobot(doc, origin);
  g.stance = parseStanceLeg(doc, origin);
  g.mu = number(doc, origin, "mu", 0.0, 10.0);
  if (doc.contains("step_length")) g.step_length = number(doc, origin, "step_length", 0.0, 0.6);
  if (!doc.contains("coefficients")) fail(origin, "coefficients", "missing (5 arrays of 6 numbers)");
  const auto& c = doc.at("coefficients");
  if (!c.is_array())
    fail(origin, "coefficients", "must be an array of 5 arrays (one per joint) of 6 numbers");
  if (c.size() != 5)
    fail(origin, "coefficients",
         fmt::format("has {} rows, must be an array of 5 arrays (one per joint) of 6 numbers", c.size()));
  Coeffs a;
  for (int i = 0; i < 5; ++i) {
    const auto& row = c.at(i);
    if (!row.is_array())
      fail(origin, fmt::format("coefficients[{}]", i), "must be an array of 6 numbers (a0..a5)");
    if (row.size() != 6)
      fail(origin, fmt::format("coefficients[{}]", i),
           fmt::format("has {} numbers, must be an array of 6 numbers (a0..a5)", row.size()));
    for (int k = 0; k < 6; ++k) {
      if (!row.at(k).is_number())
        fail(origin, fmt::format("coefficients[{}][{}]", i, k), "must be a number");
      a(i, k) = row.at(k).get<double>();
      if (!std::isfinite(a(i, k)) || std::abs(a(i, k)) > 1e4)
        fail(origin, fmt::format("coefficients[{}][{}]", i, k),
             fmt::format("{} is outside [-1e4, 1e4]", a(i, k)));
    }
  }
  g.trajectory = TimeScaleTrajectory(a);
  // ṡ(0) > 0: the phase advances (seed 002 time scaling); it sets the initial velocity of a run.
  if (doc.contains("sdot0")) g.sdot0 = number(doc, origin, "sdot0", 0.0, 1e3);
  for (const char* key : {"predicted", "margins", "solver", "notes", "targets"})
    if (doc.contains(key)) g.record[key] = doc.at(key);
  return g;
}

GaitFile parseGaitText(std::string_view text, const std::string& origin) {
  return parseGait(parseGaitJson(text, origin), origin);
}

GaitFile loadGaitFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("gait file {}: cannot open", path));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(fmt::format("gait file {}: cannot read", path));
  return parseGaitText(text.str(), path);
}

nlohmann::json gaitJsonHeader(const GaitRobot& robot, model::Leg stance, double step_length, double mu) {
  nlohmann::json j;
  j["format"] = "fivelink-gait-v1";
  j["robot"] = {{"name", robot.name}, {"file", robot.file}, {"hash", robot.hash}};
  j["stance_leg"] = stance == model::Leg::kLeft ? "left" : "right";
  j["step_length"] = step_length;
  j["mu"] = mu;
  j["angles"] =
      "absolute link angles from the upward vertical (docs/conventions.md), rad; chain order "
      "stance shank, stance thigh, torso, swing thigh, swing shank";
  return j;
}

nlohmann::json gaitToJson(const GaitFile& g) {
  nlohmann::json j = gaitJsonHeader(g.robot, g.stance, g.step_length, g.mu);
  if (g.robot.hash.empty()) {  // an older gait, kept as it was
    j.erase("robot");
    j["params"] = g.robot.name;
  }
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 5; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < 6; ++k) row.push_back(g.trajectory.coeffs()(i, k));
    rows.push_back(row);
  }
  j["coefficients"] = rows;
  j["coefficients_note"] = "q_d,i(s) = sum_k coefficients[i][k] * s^k, s in [0, 1] (seed 002 eq. 34)";
  j["sdot0"] = g.sdot0;
  for (auto it = g.record.begin(); it != g.record.end(); ++it) j[it.key()] = it.value();
  return j;
}

GaitRobot robotRelativeTo(const GaitRobot& robot, const std::string& path) {
  namespace fs = std::filesystem;
  GaitRobot written = robot;
  if (!robot.file.empty()) {
    const fs::path file = fs::absolute(robot.file);
    fs::path folder = fs::path(path).parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    const fs::path rel = fs::relative(file, fs::absolute(folder), ec);
    written.file = !ec && !rel.empty() ? rel.generic_string() : file.string();
  }
  return written;
}

void writeGaitJson(const std::string& path, const nlohmann::json& doc) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(fmt::format("gait file {}: cannot write", tmp));
    out << doc.dump(2) << "\n";
    if (!out) throw std::runtime_error(fmt::format("gait file {}: write failed", tmp));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(fmt::format("gait file {}: cannot rename from {}", path, tmp));
}

void saveGaitFile(const std::string& path, const GaitFile& gait) {
  GaitFile written = gait;
  written.robot = robotRelativeTo(gait.robot, path);
  writeGaitJson(path, gaitToJson(written));
}

}  // namespace fivelink::gait
