#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hmp::sim {

// An 8-bit RGB image, rows top-down (row 0 is the top of the picture), 3 bytes per pixel, no row
// padding: the layout PNG and ffmpeg's rgb24 expect.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes.

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}

  bool empty() const { return width == 0 || height == 0; }
  size_t stride() const { return static_cast<size_t>(width) * 3; }
  std::uint8_t* Row(int y) { return rgb.data() + stride() * y; }
  const std::uint8_t* Row(int y) const { return rgb.data() + stride() * y; }
  const std::uint8_t* Pixel(int x, int y) const { return Row(y) + 3 * x; }
};

// Thrown when an image cannot be written or read; the message names the path.
class ImageIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `image` as an 8-bit RGB PNG (fast zlib level: frames are written in bulk).
// Throws ImageIoError naming `path` if the image is malformed or the file cannot be written.
void WritePng(const Image& image, const std::string& path);

// Reads a PNG of any colour type and bit depth, converted to 8-bit RGB (alpha dropped).
// Throws ImageIoError naming `path` on failure.
Image ReadPng(const std::string& path);

}  // namespace hmp::sim
