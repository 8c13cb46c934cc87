#pragma once
/// PNG output (and input, for tests and reference images) through lodepng.
#include <filesystem>

#include "render/image.h"

namespace fivelink::render {

/// Encodes `image` (RGB8, top-down) as PNG and writes it atomically: the bytes
/// go to `path` + ".tmp", which is then renamed to `path`, so a crash never
/// leaves a truncated PNG under the final name. The parent directory must
/// exist. Throws std::invalid_argument for an empty/mis-sized image and
/// std::runtime_error (naming the path) when encoding, writing or renaming fails.
void writePng(const std::filesystem::path& path, const Image& image);

/// Same, from a raw top-down RGB8 buffer of 3·width·height bytes.
void writePng(const std::filesystem::path& path, const std::uint8_t* rgb, int width, int height);

/// Decodes a PNG file to RGB8 (top-down). Throws std::runtime_error naming the
/// path and lodepng's error text when the file is missing or not a PNG.
Image readPng(const std::filesystem::path& path);

}  // namespace fivelink::render
