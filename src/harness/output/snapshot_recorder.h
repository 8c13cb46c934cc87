#pragma once
/// qpos snapshots (time, then nq values) for the frames (record.frame_fps)
/// and the stick diagram (record.stick_dt), replayed by the renderer after
/// the run. Buffers are reserved for the whole run.
#include <vector>

#include "harness/config/scenario.h"
#include "harness/core/step_observer.h"

namespace fivelink::harness {

class SnapshotRecorder final : public StepObserver {
 public:
  SnapshotRecorder(const RecordSpec& record, double duration, const engine::Plant& plant);
  void onStart(const StepSample& initial) override;
  void onStep(const StepSample& sample) override;
  const std::vector<double>& frames() const { return frames_; }
  const std::vector<double>& sticks() const { return sticks_; }

 private:
  void snapshot(std::vector<double>& buf, double t);
  const RecordSpec& record_;
  const engine::Plant& plant_;
  int nq_;
  double next_frame_t_ = 0.0, next_stick_t_ = 0.0;
  std::vector<double> frames_, sticks_;
};

}  // namespace fivelink::harness
