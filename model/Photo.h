// Photo: an 8-bit image in row-major interleaved storage (1 = grey, 3 = RGB, 4 = RGBA channels),
// with an optional file path it was loaded from. Kept free of OpenCV so model/ stays light;
// io/ converts to and from cv::Mat.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hairdig {

struct Photo {
  int width = 0, height = 0, channels = 3;
  std::vector<std::uint8_t> pixels;   // height * width * channels
  std::string path;

  bool empty() const { return pixels.empty(); }
  std::uint8_t* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * width * channels; }
  const std::uint8_t* row(int y) const { return pixels.data() + static_cast<std::size_t>(y) * width * channels; }
  static Photo blank(int width, int height, int channels, std::uint8_t fill = 0) {
    Photo p;
    p.width = width;
    p.height = height;
    p.channels = channels;
    p.pixels.assign(static_cast<std::size_t>(width) * height * channels, fill);
    return p;
  }
};

}  // namespace hairdig
