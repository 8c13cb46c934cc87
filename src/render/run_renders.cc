#include "render/run_renders.h"

#include <fmt/format.h>

#include <stdexcept>

namespace fivelink::render {

RunRenders::RunRenders(const mjModel* model, std::filesystem::path run_dir, RunRenderOptions options)
    : model_(model), run_dir_(std::move(run_dir)), options_(std::move(options)) {
  if (!std::filesystem::is_directory(run_dir_)) {
    throw std::invalid_argument(fmt::format("RunRenders: run directory {} does not exist", run_dir_.string()));
  }
  if (options_.frames) {
    renderer_ = std::make_unique<OffscreenRenderer>(model, options_.width, options_.height, 2000, options_.samples);
    frames_ = std::make_unique<FrameWriter>(*renderer_, run_dir_ / "frames", options_.fps, options_.camera);
  }
  if (options_.stick) stick_ = std::make_unique<StickDiagram>(model, options_.stick_options);
}

RunRenders::~RunRenders() = default;

void RunRenders::observe(const mjData* data) {
  if (frames_) frames_->maybeWrite(data);
  if (stick_) stick_->maybeCapture(data);
}

std::optional<std::filesystem::path> RunRenders::finish(const mjData* data) {
  if (!stick_) return std::nullopt;
  const auto path = run_dir_ / "stick.png";
  if (finished_) return path;
  // The final pose closes the diagram unless it was just captured.
  const std::size_t n = stick_->snapshotCount();
  if (n == 0 || stick_->snapshotTime(n - 1) != data->time) stick_->capture(data);
  stick_->writePng(path, data);
  finished_ = true;
  return path;
}

int RunRenders::framesWritten() const { return frames_ ? frames_->framesWritten() : 0; }
std::size_t RunRenders::stickSnapshots() const { return stick_ ? stick_->snapshotCount() : 0; }

}  // namespace fivelink::render
