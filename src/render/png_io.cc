#include "render/png_io.h"

#include <fmt/format.h>
#include <lodepng.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace fivelink::render {

void writePng(const std::filesystem::path& path, const std::uint8_t* rgb, int width, int height) {
  if (rgb == nullptr || width <= 0 || height <= 0) {
    throw std::invalid_argument(
        fmt::format("writePng({}): image must be non-empty, got {}x{}", path.string(), width, height));
  }
  lodepng::State state;
  state.info_raw.colortype = LCT_RGB;
  state.info_raw.bitdepth = 8;
  state.info_png.color.colortype = LCT_RGB;
  state.info_png.color.bitdepth = 8;
  state.encoder.auto_convert = 0;
  // Renders are smooth, flat-shaded areas: Paeth filtering with a short LZ77
  // window and no lazy matching keeps the size of lodepng's defaults (within
  // 5 %) at about half the encoding time (measured on a 960x540 frame).
  state.encoder.zlibsettings.windowsize = 512;
  state.encoder.zlibsettings.lazymatching = 0;
  state.encoder.filter_strategy = LFS_FOUR;
  std::vector<unsigned char> png;
  const unsigned err = lodepng::encode(png, rgb, static_cast<unsigned>(width),
                                       static_cast<unsigned>(height), state);
  if (err != 0) {
    throw std::runtime_error(
        fmt::format("writePng({}): PNG encoding failed: {}", path.string(), lodepng_error_text(err)));
  }
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::runtime_error(fmt::format("writePng({}): cannot open {} for writing", path.string(),
                                           tmp.string()));
    }
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(fmt::format("writePng({}): write to {} failed", path.string(), tmp.string()));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(fmt::format("writePng({}): rename from {} failed: {}", path.string(),
                                         tmp.string(), ec.message()));
  }
}

void writePng(const std::filesystem::path& path, const Image& image) {
  if (image.empty() || image.rgb.size() != 3u * image.width * image.height) {
    throw std::invalid_argument(fmt::format("writePng({}): image is {}x{} with {} bytes, expected 3*w*h > 0",
                                            path.string(), image.width, image.height, image.rgb.size()));
  }
  writePng(path, image.rgb.data(), image.width, image.height);
}

Image readPng(const std::filesystem::path& path) {
  std::vector<unsigned char> pixels;
  unsigned w = 0, h = 0;
  const unsigned err = lodepng::decode(pixels, w, h, path.string(), LCT_RGB, 8);
  if (err != 0) {
    throw std::runtime_error(fmt::format("readPng({}): {}", path.string(), lodepng_error_text(err)));
  }
  Image img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.rgb.assign(pixels.begin(), pixels.end());
  return img;
}

}  // namespace fivelink::render
