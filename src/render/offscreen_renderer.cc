#include "render/offscreen_renderer.h"

#include <GL/osmesa.h>
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

namespace fivelink::render {

namespace {
constexpr int kMaxSize = 8192;  // px; llvmpipe supports 16384, keep memory sane
}  // namespace

struct OffscreenRenderer::Impl {
  const mjModel* model = nullptr;
  int width = 0;
  int height = 0;
  std::thread::id owner;
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> gl_buffer;  // OSMesa's own (window) buffer, RGBA
  mjrContext con;
  mjvScene scene;
  mjvOption opt;
  mjvPerturb pert;
  std::vector<unsigned char> rgb_gl;  // bottom-up read-back
  std::vector<float> depth_gl;
  std::optional<std::array<std::uint8_t, 3>> frame_background = std::array<std::uint8_t, 3>{200, 220, 240};
  bool con_made = false;
  bool scene_made = false;

  void makeCurrent() {
    if (std::this_thread::get_id() != owner) {
      throw std::logic_error("OffscreenRenderer: used from a thread other than the one that created it "
                             "(one OSMesa context per thread)");
    }
    if (!OSMesaMakeCurrent(osmesa, gl_buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("OffscreenRenderer: OSMesaMakeCurrent failed");
    }
  }
};

int resolveTrackBody(const mjModel* model, const std::string& name) {
  if (!name.empty()) {
    const int id = mj_name2id(model, mjOBJ_BODY, name.c_str());
    if (id < 0) {
      throw std::invalid_argument(fmt::format("render camera: track_body '{}' is not a body of the model", name));
    }
    return id;
  }
  for (int b = 1; b < model->nbody; ++b) {
    if (model->body_parentid[b] == 0) return b;
  }
  return 0;
}

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height, int maxgeom, int samples)
    : impl_(std::make_unique<Impl>()) {
  if (model == nullptr) throw std::invalid_argument("OffscreenRenderer: model is null");
  if (width == 0) width = model->vis.global.offwidth;
  if (height == 0) height = model->vis.global.offheight;
  if (width < 1 || width > kMaxSize || height < 1 || height > kMaxSize) {
    throw std::invalid_argument(fmt::format(
        "OffscreenRenderer: size {}x{} out of range, width and height must be in [1, {}]", width, height, kMaxSize));
  }
  if (maxgeom < 1) {
    throw std::invalid_argument(fmt::format("OffscreenRenderer: maxgeom {} must be >= 1", maxgeom));
  }
  if (samples < -1 || samples > 16) {
    throw std::invalid_argument(fmt::format("OffscreenRenderer: samples {} out of range, allowed [-1, 16]", samples));
  }
  Impl& s = *impl_;
  s.model = model;
  s.width = width;
  s.height = height;
  s.owner = std::this_thread::get_id();
  s.osmesa = OSMesaCreateContextExt(GL_RGBA, 24, 8, 8, nullptr);
  if (s.osmesa == nullptr) throw std::runtime_error("OffscreenRenderer: OSMesaCreateContextExt failed");
  s.gl_buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  try {
    s.makeCurrent();
    mjr_defaultContext(&s.con);
    mjv_defaultScene(&s.scene);
    mjv_defaultOption(&s.opt);
    mjv_defaultPerturb(&s.pert);
    // mjr_makeContext sizes the off-screen framebuffer from vis.global.offwidth/
    // offheight and its multisampling from vis.quality.offsamples; a shallow
    // copy of the model struct (all arrays shared, read only) carries the
    // requested values instead.
    mjModel sized = *model;
    sized.vis.global.offwidth = width;
    sized.vis.global.offheight = height;
    if (samples >= 0) sized.vis.quality.offsamples = samples;
    mjr_makeContext(&sized, &s.con, mjFONTSCALE_100);
    s.con_made = true;
    mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
    if (s.con.currentBuffer != mjFB_OFFSCREEN) {
      throw std::runtime_error("OffscreenRenderer: off-screen framebuffer not available (mjr_setBuffer)");
    }
    if (s.con.offWidth < width || s.con.offHeight < height) {
      throw std::runtime_error(fmt::format("OffscreenRenderer: off-screen buffer is {}x{}, requested {}x{}",
                                           s.con.offWidth, s.con.offHeight, width, height));
    }
    mjv_makeScene(model, &s.scene, maxgeom);
    s.scene_made = true;
  } catch (...) {
    if (s.scene_made) mjv_freeScene(&s.scene);
    if (s.con_made) mjr_freeContext(&s.con);
    OSMesaDestroyContext(s.osmesa);
    throw;
  }
  s.rgb_gl.resize(static_cast<std::size_t>(width) * height * 3);
  s.depth_gl.resize(static_cast<std::size_t>(width) * height);
}

OffscreenRenderer::~OffscreenRenderer() {
  Impl& s = *impl_;
  // mjr_freeContext needs the context current; ignore a wrong-thread
  // destruction rather than throwing from a destructor.
  if (std::this_thread::get_id() == s.owner) {
    OSMesaMakeCurrent(s.osmesa, s.gl_buffer.data(), GL_UNSIGNED_BYTE, s.width, s.height);
    mjr_freeContext(&s.con);
  }
  mjv_freeScene(&s.scene);
  OSMesaDestroyContext(s.osmesa);
}

int OffscreenRenderer::width() const { return impl_->width; }
int OffscreenRenderer::height() const { return impl_->height; }
const mjModel* OffscreenRenderer::model() const { return impl_->model; }
int OffscreenRenderer::maxgeom() const { return impl_->scene.maxgeom; }
mjvOption& OffscreenRenderer::options() { return impl_->opt; }
void OffscreenRenderer::setFrameBackground(std::optional<std::array<std::uint8_t, 3>> rgb) {
  impl_->frame_background = rgb;
}

Image OffscreenRenderer::renderFrame(const mjData* data, const CameraSpec& camera) {
  return render(data, camera, mjCAT_ALL, nullptr, impl_->frame_background);
}

Image OffscreenRenderer::render(const mjData* data, const CameraSpec& camera, int catmask, const SceneHook& hook,
                                std::optional<std::array<std::uint8_t, 3>> background,
                                const std::array<std::optional<bool>, mjNRNDFLAG>& render_flags) {
  if (data == nullptr) throw std::invalid_argument("OffscreenRenderer::render: data is null");
  Impl& s = *impl_;
  const mjModel* m = s.model;
  if (!(camera.distance_m > 0.0) || !(std::abs(camera.elevation_deg) < 90.0)) {
    throw std::invalid_argument(fmt::format(
        "render camera: distance_m {} must be > 0 and elevation_deg {} in (-90, 90)", camera.distance_m,
        camera.elevation_deg));
  }
  s.makeCurrent();

  mjvCamera cam;
  mjv_defaultCamera(&cam);
  const int camid = camera.model_camera.empty() ? -1 : mj_name2id(m, mjOBJ_CAMERA, camera.model_camera.c_str());
  if (camid < 0 && camera.require_model_camera) {
    throw std::invalid_argument(
        fmt::format("render camera: model_camera '{}' is not a camera of the model", camera.model_camera));
  }
  if (camid >= 0) {
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = camid;
  } else {
    const int body = resolveTrackBody(m, camera.track_body);
    cam.type = mjCAMERA_FREE;
    for (int k = 0; k < 3; ++k) cam.lookat[k] = data->xpos[3 * body + k];
    if (std::isfinite(camera.lookat_z_m)) cam.lookat[2] = camera.lookat_z_m;
    cam.distance = camera.distance_m;
    cam.azimuth = camera.azimuth_deg;
    cam.elevation = camera.elevation_deg;
  }

  mjv_updateScene(m, const_cast<mjData*>(data), &s.opt, &s.pert, &cam, catmask, &s.scene);
  std::array<mjtByte, mjNRNDFLAG> saved_flags;
  std::memcpy(saved_flags.data(), s.scene.flags, sizeof(s.scene.flags));
  for (int f = 0; f < mjNRNDFLAG; ++f) {
    if (render_flags[f].has_value()) s.scene.flags[f] = *render_flags[f] ? 1 : 0;
  }
  if (hook) hook(s.scene);
  const mjrRect viewport{0, 0, s.width, s.height};
  mjr_render(viewport, &s.scene, &s.con);
  mjr_readPixels(s.rgb_gl.data(), background ? s.depth_gl.data() : nullptr, viewport, &s.con);
  std::memcpy(s.scene.flags, saved_flags.data(), sizeof(s.scene.flags));

  Image img;
  img.width = s.width;
  img.height = s.height;
  img.rgb.resize(s.rgb_gl.size());
  const std::size_t row = 3 * static_cast<std::size_t>(s.width);
  for (int y = 0; y < s.height; ++y) {
    const std::size_t src_row = static_cast<std::size_t>(s.height - 1 - y);
    std::memcpy(&img.rgb[y * row], &s.rgb_gl[src_row * row], row);
    if (background) {
      for (int x = 0; x < s.width; ++x) {
        // Depth 1 is the far plane: no geometry was drawn at this pixel.
        if (s.depth_gl[src_row * s.width + x] >= 1.0f) {
          std::memcpy(img.pixel(x, y), background->data(), 3);
        }
      }
    }
  }
  return img;
}

}  // namespace fivelink::render
