#pragma once
/// Pixel statistics used by the render tests to tell a real picture from a
/// blank or broken one.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <optional>

#include "render/image.h"

namespace fivelink::render::test {

/// Pixels where a and b differ by more than `tol` in any channel (same size).
inline int countDiffering(const Image& a, const Image& b, int tol = 24) {
  int n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto* p = a.pixel(x, y);
      const auto* q = b.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(q[c])) > tol) {
          ++n;
          break;
        }
    }
  return n;
}

/// Pixels satisfying `pred(r, g, b)`.
inline int countIf(const Image& img, const std::function<bool(int, int, int)>& pred) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.pixel(x, y);
      n += pred(p[0], p[1], p[2]) ? 1 : 0;
    }
  return n;
}

/// Pixels within `tol` of `rgb` in every channel.
inline int countNear(const Image& img, std::array<int, 3> rgb, int tol) {
  return countIf(img, [&](int r, int g, int b) {
    return std::abs(r - rgb[0]) <= tol && std::abs(g - rgb[1]) <= tol && std::abs(b - rgb[2]) <= tol;
  });
}

/// Number of distinct colours, capped at `cap` (a uniform image has 1).
inline int distinctColours(const Image& img, int cap = 64) {
  std::array<std::uint32_t, 64> seen{};
  int n = 0;
  for (std::size_t i = 0; i + 2 < img.rgb.size() && n < cap; i += 3) {
    const std::uint32_t c = (img.rgb[i] << 16) | (img.rgb[i + 1] << 8) | img.rgb[i + 2];
    bool found = false;
    for (int k = 0; k < n; ++k) found = found || seen[k] == c;
    if (!found) seen[n++] = c;
  }
  return n;
}

/// Centroid (x, y) in pixels of the pixels where a and b differ; nullopt if none.
struct Centroid {
  double x = 0, y = 0;
  int count = 0;
};
inline Centroid diffCentroid(const Image& a, const Image& b, int tol = 24) {
  Centroid c;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto* p = a.pixel(x, y);
      const auto* q = b.pixel(x, y);
      bool d = false;
      for (int k = 0; k < 3; ++k) d = d || std::abs(int(p[k]) - int(q[k])) > tol;
      if (d) {
        c.x += x;
        c.y += y;
        ++c.count;
      }
    }
  if (c.count > 0) {
    c.x /= c.count;
    c.y /= c.count;
  }
  return c;
}

/// Blue-dominant, red-dominant and dark pixels: the stick diagram's default
/// left-leg, right-leg and torso colours after lighting.
inline bool isBlue(int r, int g, int b) { return b > r + 60 && b > g + 20; }
inline bool isRed(int r, int g, int b) { return r > g + 60 && r > b + 60; }
inline bool isDark(int r, int g, int b) { return r < 90 && g < 90 && b < 90; }

}  // namespace fivelink::render::test
