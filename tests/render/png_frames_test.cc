// PNG round trip and atomic writes; the frame writer's numbering and rate.
#include <gtest/gtest.h>

#include <fstream>

#include "render/frame_writer.h"
#include "render/image_checks.h"
#include "render/png_io.h"
#include "render/render_fixture.h"

namespace fivelink::render::test {
namespace {

std::filesystem::path freshDir(const std::string& name) {
  auto dir = testOutRoot() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(PngIo, RoundTripIsExactAndAtomic) {
  Image img;
  img.width = 37;
  img.height = 23;
  img.rgb.resize(3 * 37 * 23);
  // Fixed pseudo-random pattern (LCG, seed 12345): not compressible to nothing.
  std::uint32_t s = 12345;
  for (auto& v : img.rgb) v = static_cast<std::uint8_t>((s = s * 1664525u + 1013904223u) >> 24);
  const auto dir = freshDir("png");
  const auto path = dir / "a.png";
  writePng(path, img);
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png.tmp"));
  const Image back = readPng(path);
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, img.rgb);
  // Overwriting replaces the file whole.
  img.rgb.assign(img.rgb.size(), 7);
  writePng(path, img);
  EXPECT_EQ(readPng(path).rgb, img.rgb);
}

TEST(PngIo, BadInputThrows) {
  const auto dir = freshDir("png_bad");
  Image img;
  img.width = 4;
  img.height = 4;
  img.rgb.resize(10);  // wrong size
  EXPECT_THROW(writePng(dir / "x.png", img), std::invalid_argument);
  EXPECT_THROW(writePng(dir / "x.png", Image{}), std::invalid_argument);
  img.rgb.resize(48);
  EXPECT_THROW(writePng(dir / "missing_dir" / "x.png", img), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing_dir"));
  EXPECT_THROW(readPng(dir / "nope.png"), std::runtime_error);
  std::ofstream(dir / "text.png") << "not a png";
  EXPECT_THROW(readPng(dir / "text.png"), std::runtime_error);
}

using FrameWriterTest = RenderTest;

TEST_P(FrameWriterTest, WritesNumberedFramesAtTheRate) {
  OffscreenRenderer r(model_.get(), 160, 120);
  const auto dir = freshDir("frames_" + modelName({GetParam(), 0})) / "frames";
  FrameWriter fw(r, dir, 20.0);  // created by the writer
  ASSERT_TRUE(std::filesystem::is_directory(dir));
  int written = 0;
  for (int i = 0; i <= 20; ++i) {  // t = 0 .. 0.2 s by 10 ms
    pose(model_.get(), data_.get(), 0.1 * i, 0.0, 0.3 * i);
    data_->time = 0.01 * i;
    written += fw.maybeWrite(data_.get());
  }
  // Frames due at 0, 0.05, 0.10, 0.15, 0.20 s.
  EXPECT_EQ(written, 5);
  EXPECT_EQ(fw.framesWritten(), 5);
  for (int k = 0; k < 5; ++k) {
    const auto p = FrameWriter::framePath(dir, k);
    ASSERT_TRUE(std::filesystem::exists(p)) << p;
    const Image img = readPng(p);
    EXPECT_EQ(img.width, 160);
    EXPECT_GT(distinctColours(img), 10);  // a rendered scene, not a blank
  }
  EXPECT_EQ(FrameWriter::framePath(dir, 3).filename(), "00003.png");
  EXPECT_FALSE(std::filesystem::exists(FrameWriter::framePath(dir, 5)));
  // A jump over several frame times writes one frame, not duplicates.
  data_->time = 1.0;
  EXPECT_TRUE(fw.maybeWrite(data_.get()));
  data_->time = 1.01;
  EXPECT_FALSE(fw.maybeWrite(data_.get()));
  EXPECT_EQ(fw.framesWritten(), 6);
  EXPECT_THROW(FrameWriter(r, dir, 0.0), std::invalid_argument);
  EXPECT_THROW(FrameWriter(r, dir, 5000.0), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Models, FrameWriterTest, ::testing::ValuesIn(renderTestModels()), modelName);

}  // namespace
}  // namespace fivelink::render::test
