#include "sim/image_io.h"

#include <gtest/gtest.h>

#include "sim/renderer.h"
#include "tests/render/render_test_util.h"

namespace hmp::sim {
namespace {

TEST(ImageIoTest, RenderedPngRoundTrips) {
  testing::Model model = testing::LoadModelFromXmlString(testing::kRenderTestXml);
  testing::Data data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  Renderer renderer(model.get(), options);
  const Image image = renderer.Render(data.get());

  const std::string path = testing::OutputDir("png") + "/frame.png";
  WritePng(image, path);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 320);
  EXPECT_EQ(back.height, 240);
  EXPECT_EQ(back.rgb, image.rgb);  // PNG is lossless.
}

TEST(ImageIoTest, OddSizedSyntheticImageRoundTrips) {
  Image image(5, 3);
  for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>(i * 7);
  const std::string path = testing::OutputDir("png_odd") + "/odd.png";
  WritePng(image, path);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(ImageIoTest, ErrorsNameThePath) {
  Image image(4, 4);
  const std::string bad = "/nonexistent_dir_hmp/frame.png";
  try {
    WritePng(image, bad);
    FAIL() << "expected ImageIoError";
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  try {
    ReadPng(bad);
    FAIL() << "expected ImageIoError";
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  Image malformed;
  malformed.width = 4;
  malformed.height = 4;  // No pixel data.
  EXPECT_THROW(WritePng(malformed, testing::OutputDir("png_bad") + "/x.png"), ImageIoError);
}

}  // namespace
}  // namespace hmp::sim
