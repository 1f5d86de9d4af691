#include "spectrad/io/png.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>

#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"

namespace spectrad::io {

namespace {
struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
}  // namespace

void write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb, bool overwrite) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw InputError({path, 0, "image"},
                     "PNG pixel buffer does not match " + std::to_string(width) + "x" + std::to_string(height));
  write_path_atomically(
      path,
      [&](const std::string& tmp) {
        std::unique_ptr<std::FILE, FileCloser> f(std::fopen(tmp.c_str(), "wb"));
        if (!f) throw Error("cannot create " + tmp);
        png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
        png_infop info = png ? png_create_info_struct(png) : nullptr;
        if (!png || !info) {
          png_destroy_write_struct(&png, &info);
          throw Error("libpng: out of memory");
        }
        // libpng reports errors by longjmp; nothing with a destructor lives between here
        // and the calls below except `f`, which is closed on the throw path.
        if (setjmp(png_jmpbuf(png))) {
          png_destroy_write_struct(&png, &info);
          throw Error("libpng failed writing " + path);
        }
        png_init_io(png, f.get());
        png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                     PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
        png_write_info(png, info);
        for (int y = 0; y < height; ++y) png_write_row(png, rgb.data() + static_cast<std::size_t>(y) * width * 3);
        png_write_end(png, nullptr);
        png_destroy_write_struct(&png, &info);
        if (std::fflush(f.get()) != 0) throw Error("cannot write " + tmp);
      },
      overwrite, ".png");
}

std::vector<std::uint8_t> read_png(const std::string& path, int& width, int& height) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) throw InputError({path, 0, "png"}, img.message);
  img.format = PNG_FORMAT_RGB;
  if (static_cast<long long>(img.width) * img.height > 64LL * 1024 * 1024) {
    png_image_free(&img);
    throw InputError({path, 0, "png"}, "image larger than 64 Mpixel");
  }
  std::vector<std::uint8_t> out(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.data(), 0, nullptr)) {
    png_image_free(&img);
    throw InputError({path, 0, "png"}, img.message);
  }
  width = static_cast<int>(img.width);
  height = static_cast<int>(img.height);
  return out;
}

}  // namespace spectrad::io
