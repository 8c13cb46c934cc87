#include "harness/output/trace_recorder.h"

#include <cstdio>

#include <fmt/format.h>

namespace fivelink::harness {

namespace {

TraceColumn column(std::string name, std::string unit, std::string quantity, std::string meaning, int index = 0) {
  TraceColumn c;
  c.name = std::move(name);
  c.unit = std::move(unit);
  c.quantity = std::move(quantity);
  c.meaning = std::move(meaning);
  c.index = index;
  return c;
}

TraceColumn withFootAxis(TraceColumn c, std::string foot, std::string axis) {
  c.foot = std::move(foot);
  c.axis = std::move(axis);
  return c;
}

}  // namespace

std::vector<TraceColumn> traceColumns(const std::vector<std::string>& actuators,
                                      const std::vector<controllers::SignalInfo>& signals) {
  std::vector<TraceColumn> c;
  c.push_back(column("t", "s", "time", "simulated time"));
  c.push_back(column("stance", "", "stance_leg", "chain-base leg of the controller: 0 left, 1 right"));
  for (int i = 1; i <= 5; ++i)
    c.push_back(column(fmt::format("theta{}", i), "rad", "link_angle",
                       fmt::format("absolute angle of link {} from the upward vertical (docs/conventions.md)", i), i));
  for (int i = 1; i <= 5; ++i)
    c.push_back(column(fmt::format("dtheta{}", i), "rad/s", "link_rate", fmt::format("d theta{}/dt", i), i));
  c.push_back(withFootAxis(column("hip_x", "m", "hip_position", "hip (torso root) world x"), "", "x"));
  c.push_back(withFootAxis(column("hip_y", "m", "hip_position", "hip (torso root) world height"), "", "y"));
  for (const std::string& a : actuators) {
    TraceColumn t = column("tau_" + a, "N·m", "joint_torque", "actuator torque of joint " + a);
    t.joint = a;
    c.push_back(t);
  }
  const char* feet[2] = {"left", "right"};
  const char* tag[2] = {"l", "r"};
  for (int k = 0; k < 2; ++k)
    for (const char* axis : {"x", "z"})
      c.push_back(withFootAxis(column(fmt::format("f{}_{}", axis, tag[k]), "N", "ground_force",
                                      fmt::format("force on the {} foot from the ground, world {}", feet[k], axis)),
                               feet[k], axis));
  for (int k = 0; k < 2; ++k)
    c.push_back(withFootAxis(column(fmt::format("fric_{}", tag[k]), "1", "friction_ratio",
                                    fmt::format("|F_t|/F_n of the {} foot in the contact frames (0 without load)",
                                                feet[k])),
                             feet[k], ""));
  for (const controllers::SignalInfo& s : signals) {
    TraceColumn t = withFootAxis(column(s.name, s.unit, s.quantity, s.meaning, s.index), s.foot, s.axis);
    t.coordinate = s.coordinate;
    c.push_back(t);
  }
  return c;
}

TraceRecorder::TraceRecorder(std::vector<TraceColumn> columns, int every, long expected_steps)
    : columns_(std::move(columns)), every_(every) {
  data_.reserve(static_cast<size_t>(expected_steps / every_ + 2) * columns_.size());
}

void TraceRecorder::onStep(const StepSample& s) {
  if (s.engine_step % every_ == 0) record(s);
}

void TraceRecorder::record(const StepSample& s) {
  const controllers::Observation& obs = *s.obs;
  data_.push_back(s.t);
  data_.push_back(static_cast<double>(static_cast<int>(s.stance)));
  for (int i = 0; i < 5; ++i) data_.push_back(obs.state.theta(i));
  for (int i = 0; i < 5; ++i) data_.push_back(obs.state.dtheta(i));
  data_.push_back(obs.p_W_hip.x());
  data_.push_back(obs.p_W_hip.y());
  for (double u : s.ctrl) data_.push_back(u);
  for (const engine::FootContact& fc : *s.contacts) {
    data_.push_back(fc.force_W.x());
    data_.push_back(fc.force_W.y());
  }
  for (const engine::FootContact& fc : *s.contacts) data_.push_back(fc.frictionRatio());
  data_.insert(data_.end(), signals_.begin(), signals_.end());
  data_.insert(data_.end(), extra_.begin(), extra_.end());
}

std::string TraceRecorder::csv() const {
  std::string out;
  out.reserve(data_.size() * 12 + 256);
  for (size_t c = 0; c < columns_.size(); ++c) out += (c ? "," : "") + columns_[c].name;
  out += "\n";
  char buf[32];
  for (size_t i = 0; i < data_.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.9g", data_[i]);
    out += buf;
    out += ((i + 1) % columns_.size() == 0) ? "\n" : ",";
  }
  return out;
}

}  // namespace fivelink::harness
