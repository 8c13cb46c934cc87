#pragma once
/// Off-screen renders of a finished run, replayed from the qpos snapshots the
/// session recorded: frames/NNNNN.png (side camera tracking the torso) and
/// stick.png (seed 000 Fig. 5 / seed 002 Fig. 7 style). Every PNG is written
/// atomically by src/render.
#include <string>

namespace fivelink::harness {

class Session;
struct Scenario;

struct RenderStats {
  int frames = 0;
  std::string stick_path;
};

/// Throws std::runtime_error if rendering is unavailable or fails.
RenderStats writeRenders(const Session& session, const Scenario& scenario, const std::string& out_dir);

}  // namespace fivelink::harness
