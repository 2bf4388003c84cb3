#include "sim/image_io.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace hmp::sim {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through a callback that must not return; we longjmp back (libpng's
// documented mechanism) and turn the message into an exception outside the C frames.
struct PngErrorState {
  char message[256] = "unknown libpng error";
};

void OnPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", message);
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

}  // namespace

void WritePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw ImageIoError("WritePng(" + path + "): malformed image " + std::to_string(image.width) +
                       "x" + std::to_string(image.height) + " with " +
                       std::to_string(image.rgb.size()) + " bytes");
  }
  FilePtr file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    throw ImageIoError("WritePng: cannot open '" + path + "' for writing: " + std::strerror(errno));
  }
  PngErrorState state;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, OnPngError, OnPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw ImageIoError("WritePng(" + path + "): out of memory creating libpng structures");
  }
  // Everything that can longjmp sits between setjmp and the end of this block, with no C++
  // objects constructed inside that would need destructors.
  volatile bool failed = false;  // volatile: read after a longjmp.
  if (setjmp(png_jmpbuf(png))) {
    failed = true;
  } else {
    png_init_io(png, file.get());
    png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 3);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) {
      png_write_row(png, const_cast<png_bytep>(image.Row(y)));
    }
    png_write_end(png, nullptr);
  }
  png_destroy_write_struct(&png, &info);
  if (failed) throw ImageIoError("WritePng(" + path + "): " + state.message);
  if (std::fflush(file.get()) != 0 || std::ferror(file.get())) {
    throw ImageIoError("WritePng(" + path + "): write failed: " + std::strerror(errno));
  }
  if (std::fclose(file.release()) != 0) {
    throw ImageIoError("WritePng(" + path + "): close failed: " + std::strerror(errno));
  }
}

Image ReadPng(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    throw ImageIoError("ReadPng: cannot open '" + path + "': " + std::strerror(errno));
  }
  unsigned char signature[8];
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    throw ImageIoError("ReadPng(" + path + "): not a PNG file");
  }
  PngErrorState state;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, OnPngError, OnPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw ImageIoError("ReadPng(" + path + "): out of memory creating libpng structures");
  }
  // Allocated before setjmp so that a longjmp never skips a C++ destructor or constructor.
  Image image;
  std::vector<png_bytep> rows;
  volatile bool failed = false;  // volatile: read after a longjmp.
  if (setjmp(png_jmpbuf(png))) {
    failed = true;
  } else {
    png_init_io(png, file.get());
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    // Normalise every colour type to 8-bit RGB.
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    png_set_packing(png);
    png_set_expand(png);
    png_set_gray_to_rgb(png);
    png_read_update_info(png, info);
    image.width = static_cast<int>(png_get_image_width(png, info));
    image.height = static_cast<int>(png_get_image_height(png, info));
    if (png_get_rowbytes(png, info) != image.stride()) {
      png_error(png, "unexpected row size after conversion to RGB8");
    }
    image.rgb.resize(image.stride() * image.height);
    rows.resize(image.height);
    for (int y = 0; y < image.height; ++y) rows[y] = image.Row(y);
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (failed) throw ImageIoError("ReadPng(" + path + "): " + state.message);
  return image;
}

}  // namespace hmp::sim
