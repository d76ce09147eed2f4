#include "io/ImageIO.h"

#include "IoTestUtil.h"
#include "model/Error.h"

using namespace hairdig;
using namespace hairdig::test;

namespace {
Photo gradient(int w, int h, int channels) {
  Photo p = Photo::blank(w, h, channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) p.row(y)[x * channels + c] = std::uint8_t((x * 7 + y * 13 + c * 50) & 255);
  return p;
}
}  // namespace

TEST(ImageIO, RgbPngRoundTripIsExactAndChannelOrderKept) {
  const auto dir = tempDir();
  Photo p = gradient(17, 9, 3);
  p.row(0)[0] = 255;  // pure red top-left pixel
  p.row(0)[1] = 0;
  p.row(0)[2] = 0;
  writePhoto((dir / "a.png").string(), p);
  const Photo r = readPhoto((dir / "a.png").string());
  EXPECT_EQ(r.width, 17);
  EXPECT_EQ(r.height, 9);
  EXPECT_EQ(r.channels, 3);
  EXPECT_EQ(r.pixels, p.pixels);
  EXPECT_EQ(r.path, (dir / "a.png").string());
  EXPECT_TRUE(noTemporaries(dir));
}

TEST(ImageIO, GreyAndRgbaAreConvertedToRgb) {
  const auto dir = tempDir();
  const Photo g = gradient(5, 4, 1);
  writePhoto((dir / "g.png").string(), g);
  const Photo r = readPhoto((dir / "g.png").string());
  ASSERT_EQ(r.channels, 3);
  for (std::size_t i = 0; i < g.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(r.pixels[3 * i + c], g.pixels[i]);
  EXPECT_EQ(readImageAnyChannels((dir / "g.png").string()).pixels, g.pixels);

  const Photo a = gradient(5, 4, 4);
  writePhoto((dir / "a.png").string(), a);
  const Photo ra = readPhoto((dir / "a.png").string());
  ASSERT_EQ(ra.channels, 3);
  EXPECT_EQ(ra.pixels[3], a.pixels[4]);
  EXPECT_EQ(readImageAnyChannels((dir / "a.png").string()).pixels, a.pixels);
}

TEST(ImageIO, UndecodableFilesAreInputErrors) {
  const auto dir = tempDir();
  writeBytes(dir / "x.png", "not an image at all");
  try {
    readPhoto((dir / "x.png").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a decodable image"), std::string::npos);
  }
  std::string png = readBytes(dir / "x.png");
  writePhoto((dir / "ok.png").string(), gradient(8, 8, 3));
  png = readBytes(dir / "ok.png");
  writeBytes(dir / "trunc.png", png.substr(0, png.size() / 3));
  EXPECT_THROW(readPhoto((dir / "trunc.png").string()), InputError);
  writeBytes(dir / "empty.jpg", "");
  EXPECT_THROW(readPhoto((dir / "empty.jpg").string()), InputError);
  EXPECT_THROW(readPhoto((dir / "missing.png").string()), InputError);
  Photo bad = gradient(4, 4, 3);
  bad.pixels.pop_back();
  EXPECT_THROW(writePhoto((dir / "bad.png").string(), bad), std::invalid_argument);
}
