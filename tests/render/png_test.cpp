// The PNG files: a picture of every byte value in every channel, encoded, read back by libpng and by
// ffmpeg (readers no one here wrote) to the same pixels; the writer's exchange hands each picture over
// without a copy and every file holds its own picture.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <versor/render/png.hpp>

// GCC 12 sees an overlap in "e" + std::to_string(k) + ".png" that is not there (a false -Wrestrict)
#pragma GCC diagnostic ignored "-Wrestrict"

namespace {

namespace fs = std::filesystem;
namespace render = versor::render;

// w × h with pixel (x, y) = (x + 7y, 3x + y, x·y + seed) mod 256, alpha 255: every value, no flat runs.
render::Image pattern(int w, int h, int seed) {
  render::Image im;
  im.width = w;
  im.height = h;
  im.rgba.resize(4 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto* p = im.rgba.data() + 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x));
      p[0] = static_cast<std::uint8_t>(x + 7 * y), p[1] = static_cast<std::uint8_t>(3 * x + y);
      p[2] = static_cast<std::uint8_t>(x * y + seed), p[3] = 255;
    }
  return im;
}

fs::path folder() { return fs::temp_directory_path() / ("versor_png_test_" + std::to_string(getpid())); }

void expect_same_rgb(const render::Image& a, const render::Image& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  for (std::size_t k = 0; k < a.rgba.size(); k += 4)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(a.rgba[k + c], b.rgba[k + c]) << "byte " << k + c;
}

TEST(Png, LibpngAndFfmpegReadThePixelsBack) {
  fs::create_directories(folder());
  const auto file = folder() / "pattern.png";
  const auto im = pattern(300, 77, 5);  // an odd width: rows are not multiples of anything
  render::write_png(file, im);
  expect_same_rgb(render::read_png(file), im);
  const std::string command = "ffmpeg -v error -i '" + file.string() + "' -f rawvideo -pix_fmt rgb24 - 2>/dev/null";
  FILE* p = popen(command.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::vector<unsigned char> rgb(3 * 300 * 77 + 1);
  const std::size_t n = std::fread(rgb.data(), 1, rgb.size(), p);
  const int status = pclose(p);
  if (status != 0 && n == 0) GTEST_SKIP() << "no ffmpeg here";
  ASSERT_EQ(n, 3u * 300 * 77);
  for (std::size_t k = 0; k < 300u * 77; ++k)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(rgb[3 * k + c], im.rgba[4 * k + c]) << "pixel " << k;
  // a broken picture is refused with what it was
  render::Image bad{.width = 10, .height = 10, .rgba = std::vector<std::uint8_t>(12)};
  EXPECT_THROW((void)render::encode_png(bad), render::RenderError);
  fs::remove_all(folder());
}

TEST(Png, ExchangeHandsPicturesOverWithoutACopy) {
  fs::create_directories(folder());
  {
    render::PngWriter writer(2, 2);
    render::Image im;
    for (int k = 0; k < 6; ++k) {
      im = pattern(64, 32, k);
      const auto* storage = im.rgba.data();
      writer.exchange(folder() / ("e" + std::to_string(k) + ".png"), im);
      EXPECT_NE(im.rgba.data(), storage);  // the storage went to the writer
    }
    writer.finish();
    EXPECT_EQ(writer.written(), 6);
  }
  for (int k = 0; k < 6; ++k) expect_same_rgb(render::read_png(folder() / ("e" + std::to_string(k) + ".png")), pattern(64, 32, k));
  fs::remove_all(folder());
}

}  // namespace
