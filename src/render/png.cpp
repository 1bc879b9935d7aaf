// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// PNG encoding and decoding through libpng (Debian's libpng-dev). No time or text chunks are written, so
// equal images give equal files.

#include <prominent/render/render.h>

#include "io/atomic_file.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

namespace prominent::render {

namespace {

/// closes a FILE* on scope exit.
struct File_closer {
  void operator()(std::FILE* file) const {
    if (file) std::fclose(file);
  }
};
using File = std::unique_ptr<std::FILE, File_closer>;

[[noreturn]] void png_failure(png_structp png, png_const_charp message) {
  // libpng requires this handler not to return; the message is kept for the exception.
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text) *text = message;
  png_longjmp(png, 1);
}

void png_warning_ignored(png_structp, png_const_charp) {}

}  // namespace

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw std::runtime_error(path + ": cannot write an empty image");
  bool is_opaque = true;
  for (std::size_t i = 3; i < image.rgba.size() && is_opaque; i += 4) is_opaque = image.rgba[i] == 255;
  bool is_grey = is_opaque;
  for (std::size_t i = 0; i < image.rgba.size() && is_grey; i += 4)
    is_grey = image.rgba[i] == image.rgba[i + 1] && image.rgba[i] == image.rgba[i + 2];
  const int channels = is_grey ? 1 : is_opaque ? 3 : 4;
  const int color_type = is_grey ? PNG_COLOR_TYPE_GRAY : is_opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA;
  std::vector<std::uint8_t> rows(std::size_t(image.width) * image.height * channels);
  for (std::size_t p = 0, n = std::size_t(image.width) * image.height; p < n; ++p)
    for (int c = 0; c < channels; ++c) rows[p * channels + c] = image.rgba[p * 4 + c];

  // through the library's atomic file: the previous image or the complete new one, whatever happens
  io::Atomic_file file(path);
  std::string error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, png_failure, png_warning_ignored);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": cannot initialise the PNG encoder");
  }
  if (setjmp(png_jmpbuf(png))) {
    const int write_error = errno;
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(
        path + ": PNG encoding failed: " + error +
        (write_error != 0 ? std::string(": ") + std::strerror(write_error) : std::string()));
  }
  png_init_io(png, file.stream());
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, rows.data() + std::size_t(y) * image.width * channels);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  file.commit();
}

Image read_png(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error(path + ": cannot open");
  std::string error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, png_failure, png_warning_ignored);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": cannot initialise the PNG decoder");
  }
  Image image;
  std::vector<std::uint8_t> row;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": not a readable PNG: " + error);
  }
  png_init_io(png, file.get());
  png_read_info(png, info);
  const int color_type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) != 8 ||
      (color_type != PNG_COLOR_TYPE_RGB && color_type != PNG_COLOR_TYPE_RGBA &&
       color_type != PNG_COLOR_TYPE_GRAY)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": only 8-bit grey, RGB and RGBA PNG are read");
  }
  const int channels = color_type == PNG_COLOR_TYPE_GRAY ? 1 : color_type == PNG_COLOR_TYPE_RGB ? 3 : 4;
  image = Image(int(png_get_image_width(png, info)), int(png_get_image_height(png, info)));
  row.resize(std::size_t(image.width) * channels);
  for (int y = 0; y < image.height; ++y) {
    png_read_row(png, row.data(), nullptr);
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      if (channels == 1) {
        p[0] = p[1] = p[2] = row[std::size_t(x)];
      } else {
        for (int c = 0; c < channels; ++c) p[c] = row[std::size_t(x) * channels + c];
      }
      if (channels < 4) p[3] = 255;
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace prominent::render
