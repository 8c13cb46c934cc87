#pragma once
/// trace.csv: one row every record.trace_every engine steps, with the columns
/// the harness measures (time, stance, θ, θ̇, hip, actuator torques, ground
/// forces and friction ratios per foot) followed by the controller's
/// signals. Every column is described once (name, unit, quantity) and the
/// same description is written to schema.json. The buffer is reserved for
/// the whole run: recording does not allocate.
#include <string>
#include <vector>

#include "harness/core/step_observer.h"
#include "harness/core/trace_column.h"

namespace fivelink::harness {

/// The harness columns for a plant with these actuator names (MJCF order,
/// "_motor" suffix removed) plus the controller's signals.
std::vector<TraceColumn> traceColumns(const std::vector<std::string>& actuators,
                                      const std::vector<controllers::SignalInfo>& signals);

class TraceRecorder final : public StepObserver {
 public:
  TraceRecorder(std::vector<TraceColumn> columns, int every, long expected_steps);
  void onStart(const StepSample& initial) override { record(initial); }
  void onStep(const StepSample& sample) override;
  /// The controller's current signal values, read at each recorded row.
  void setSignalSource(std::span<const double> signals) { signals_ = signals; }
  /// Values of the columns after the signals (the disturbances'), read at each row.
  void setExtraSource(std::span<const double> extra) { extra_ = extra; }
  const std::vector<TraceColumn>& columns() const { return columns_; }
  const std::vector<double>& data() const { return data_; }  ///< row-major
  std::string csv() const;

 private:
  void record(const StepSample& s);
  std::vector<TraceColumn> columns_;
  int every_;
  std::span<const double> signals_;
  std::span<const double> extra_;
  std::vector<double> data_;
};

}  // namespace fivelink::harness
