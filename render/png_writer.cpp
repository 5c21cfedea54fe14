#include "render/png_writer.h"

#include <png.h>
#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include "io/atomic_file.h"

namespace debrisbox {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error("PNG " + path.string() + ": " + what);
}

// libpng's full API, for its zlib settings: frames are mostly runs of one colour, and run-length matching
// without a row filter (Z_RLE, level 1, PNG_FILTER_NONE) compresses them about as well as level 1's hash
// search with filters, in 30 % less time. libpng reports errors by longjmp, so this function holds no object
// with a destructor; the output vector belongs to the caller and is only appended to.
struct PngSink {
  std::vector<std::uint8_t>* out;
  char* message;
};

void append_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  sink->out->insert(sink->out->end(), data, data + n);
}
void no_flush(png_structp) {}
void record_error(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, 256, "%s", msg);
  png_longjmp(png, 1);
}
void ignore_warning(png_structp, png_const_charp) {}

bool encode_fast(const std::uint8_t* rgb, int width, int height, std::vector<std::uint8_t>* out, char* message) {
  PngSink sink{out, message};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, record_error, ignore_warning);
  if (!png) return std::snprintf(message, 256, "out of memory"), false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    if (!info && !message[0]) std::snprintf(message, 256, "out of memory");
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_set_write_fn(png, &sink, append_bytes, no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_RLE);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  for (int j = 0; j < height; ++j) {
    png_write_row(png, rgb + static_cast<std::size_t>(j) * static_cast<std::size_t>(width) * 3);
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

// libpng's simplified API with its default (smaller, slower) compression; it reports errors in
// image.message. One pass into a buffer of the format's worst case (png_image_write_get_memory_size would
// compress the whole image once more just to learn the size).
bool encode_small(const std::uint8_t* rgb, int width, int height, std::vector<std::uint8_t>* out, char* message) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = PNG_IMAGE_PNG_SIZE_MAX(image);
  out->resize(size);
  if (!png_image_write_to_memory(&image, out->data(), &size, 0, rgb, 0, nullptr)) {
    std::snprintf(message, 256, "%s", image.message);
    png_image_free(&image);
    return false;
  }
  out->resize(size);
  return true;
}

}  // namespace

void write_png(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgb,
               bool fast, bool sync) {
  if (width <= 0 || height <= 0) fail(path, "bad size " + std::to_string(width) + "x" + std::to_string(height));
  if (rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
    fail(path, "pixel buffer of " + std::to_string(rgb.size()) + " bytes for " + std::to_string(width) + "x" +
                   std::to_string(height) + " RGB");
  }
  thread_local std::vector<std::uint8_t> encoded;  // kept per thread: no fresh megabytes a frame
  encoded.clear();
  char message[256] = {};
  if (fast ? !encode_fast(rgb.data(), width, height, &encoded, message)
           : !encode_small(rgb.data(), width, height, &encoded, message)) {
    fail(path, std::string("cannot encode (") + message + ")");
  }
  const std::size_t size = encoded.size();
  try {
    AtomicFileWriter file(path);
    file.write(std::string_view(reinterpret_cast<const char*>(encoded.data()), size));
    file.commit(sync);
  } catch (const std::runtime_error& e) {
    fail(path, e.what());
  }
}

void write_png(const std::filesystem::path& path, const RgbImage& image, bool fast) {
  write_png(path, image.width, image.height, image.rgb, fast);
}

RgbImage read_png(const std::filesystem::path& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    const std::string msg = image.message;
    png_image_free(&image);
    fail(path, "cannot read (" + msg + ")");
  }
  image.format = PNG_FORMAT_RGB;
  RgbImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  png_color black{0, 0, 0};
  if (!png_image_finish_read(&image, &black, out.rgb.data(), 0, nullptr)) {
    const std::string msg = image.message;
    png_image_free(&image);
    fail(path, "cannot decode (" + msg + ")");
  }
  return out;
}

}  // namespace debrisbox
