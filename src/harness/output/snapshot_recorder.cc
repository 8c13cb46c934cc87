#include "harness/output/snapshot_recorder.h"

namespace fivelink::harness {

SnapshotRecorder::SnapshotRecorder(const RecordSpec& record, double duration, const engine::Plant& plant)
    : record_(record), plant_(plant), nq_(plant.nq()) {
  frames_.reserve(static_cast<size_t>((duration * record.frame_fps + 2) * (nq_ + 1)));
  sticks_.reserve(static_cast<size_t>((duration / record.stick_dt + 2) * (nq_ + 1)));
}

void SnapshotRecorder::snapshot(std::vector<double>& buf, double t) {
  buf.push_back(t);
  const size_t at = buf.size();
  buf.resize(at + static_cast<size_t>(nq_));  // within the reserved capacity
  plant_.copyQpos(buf.data() + at);
}

void SnapshotRecorder::onStart(const StepSample& initial) {
  snapshot(frames_, initial.t);
  snapshot(sticks_, initial.t);
  next_frame_t_ = 1.0 / record_.frame_fps;
  next_stick_t_ = record_.stick_dt;
}

void SnapshotRecorder::onStep(const StepSample& s) {
  if (s.t >= next_frame_t_ - 1e-12) {
    snapshot(frames_, s.t);
    next_frame_t_ += 1.0 / record_.frame_fps;
  }
  if (s.t >= next_stick_t_ - 1e-12) {
    snapshot(sticks_, s.t);
    next_stick_t_ += record_.stick_dt;
  }
}

}  // namespace fivelink::harness
