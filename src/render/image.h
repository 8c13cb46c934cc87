#pragma once
/// An 8-bit RGB image, rows stored top-down (row 0 is the top of the picture),
/// pixel (x, y) at rgb[3·(y·width + x) + c], c = 0 red, 1 green, 2 blue.
#include <cstdint>
#include <vector>

namespace fivelink::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3·width·height bytes, top-down rows

  bool empty() const { return width <= 0 || height <= 0; }
  const std::uint8_t* pixel(int x, int y) const { return &rgb[3 * (static_cast<std::size_t>(y) * width + x)]; }
  std::uint8_t* pixel(int x, int y) { return &rgb[3 * (static_cast<std::size_t>(y) * width + x)]; }
};

}  // namespace fivelink::render
