#pragma once
/// Everything `fivelink run --render` writes into a run directory, behind one
/// object: frames/NNNNN.png at a fixed rate and stick.png at the end.
/// Construct and use it on one thread (it owns an OSMesa context).
#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "render/frame_writer.h"
#include "render/offscreen_renderer.h"
#include "render/stick_diagram.h"

namespace fivelink::render {

struct RunRenderOptions {
  bool frames = true;          ///< write RUN_DIR/frames/NNNNN.png
  double fps = 30.0;           ///< frames per simulated second, (0, 1000]
  int width = 0;               ///< frame size, px; 0 = model offwidth/offheight
  int height = 0;
  int samples = -1;            ///< multisampling, -1 = model offsamples, 0 = off
  CameraSpec camera;           ///< frame camera (default: model "side" camera or tracking side view)
  bool stick = true;           ///< write RUN_DIR/stick.png at finish()
  StickOptions stick_options;  ///< snapshot interval (default 0.1 s), colours, sizing
};

class RunRenders {
 public:
  /// `model` must outlive this object; `run_dir` must exist (frames/ is
  /// created). Throws as OffscreenRenderer / FrameWriter / StickDiagram do.
  RunRenders(const mjModel* model, std::filesystem::path run_dir, RunRenderOptions options = {});
  ~RunRenders();

  /// Call after every control step (data after mj_step/mj_forward): writes a
  /// frame and takes a stick snapshot when each is due. Cheap when neither is
  /// due (two time comparisons).
  void observe(const mjData* data);

  /// Captures the final pose and writes stick.png (atomically). Idempotent:
  /// a second call does nothing. Returns the stick path, or nullopt if the
  /// stick diagram is disabled.
  std::optional<std::filesystem::path> finish(const mjData* data);

  int framesWritten() const;
  std::size_t stickSnapshots() const;

 private:
  const mjModel* model_;
  std::filesystem::path run_dir_;
  RunRenderOptions options_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<FrameWriter> frames_;
  std::unique_ptr<StickDiagram> stick_;
  bool finished_ = false;
};

}  // namespace fivelink::render
