#include "voxflow/data/image.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <png.h>

#include "voxflow/io/atomic_file.h"
#include "voxflow/image/premultiply.h"

namespace voxflow {

// libpng's "simplified API" (png_image_*) is used throughout: it catches
// libpng's errors internally with setjmp and reports them in
// png_image::message, so no longjmp ever crosses a C++ frame here.

Image::Image(int width, int height, glm::vec4 clearColor, float clearDepth)
    : width_(width), height_(height) {
  if (width < 0 || height < 0) {
    throw std::invalid_argument("Image: negative size " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  color_.assign(n, clearColor);
  depth_.assign(n, clearDepth);
}

std::vector<unsigned char> Image::rgba8() const {
  std::vector<unsigned char> out(color_.size() * 4);
  auto to8 = [](float v) {
    // NaN (a shader bug upstream) becomes 0 rather than undefined behaviour.
    if (!(v > 0.0f)) return static_cast<unsigned char>(0);
    return static_cast<unsigned char>(std::lround(std::min(v, 1.0f) * 255.0f));
  };
  for (std::size_t i = 0; i < color_.size(); ++i) {
    // Stored premultiplied; files and textures want straight alpha.
    const glm::vec4 c = color_[i];
    const float a = c.a;
    const glm::vec3 rgb = a > 0.0f && a < 1.0f ? glm::vec3(c) / a : glm::vec3(c);
    out[4 * i + 0] = to8(rgb.r);
    out[4 * i + 1] = to8(rgb.g);
    out[4 * i + 2] = to8(rgb.b);
    out[4 * i + 3] = to8(a);
  }
  return out;
}

void writePng(const Image& image, const std::filesystem::path& path) {
  if (image.empty()) {
    throw std::runtime_error("cannot write '" + path.string() + "': the image is empty (" +
                             std::to_string(image.width()) + "x" + std::to_string(image.height()) + ")");
  }
  const std::vector<unsigned char> pixels = image.rgba8();
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width());
  png.height = static_cast<png_uint_32>(image.height());
  png.format = PNG_FORMAT_RGBA;
  // Encode into memory first: the atomic file write then only copies bytes,
  // and an encoder failure never touches the file system.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, pixels.data(), 0, nullptr)) {
    std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("cannot encode PNG '" + path.string() + "': " + why);
  }
  std::string encoded(size, '\0');
  if (!png_image_write_to_memory(&png, encoded.data(), &size, 0, pixels.data(), 0, nullptr)) {
    std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("cannot encode PNG '" + path.string() + "': " + why);
  }
  encoded.resize(size);
  writeFileAtomically(path, encoded);  // throws naming the path
}

Image readPng(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open PNG '" + path.string() + "'");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read PNG '" + path.string() + "'");

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
    std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("'" + path.string() + "' is not a readable PNG: " + why);
  }
  png.format = PNG_FORMAT_RGBA;  // libpng converts grey, palette and 16-bit
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr)) {
    std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("cannot decode PNG '" + path.string() + "': " + why);
  }
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  auto& colors = image.colors();
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const glm::vec4 straight =
        glm::vec4(pixels[4 * i], pixels[4 * i + 1], pixels[4 * i + 2], pixels[4 * i + 3]) / 255.0f;
    colors[i] = premultiply(straight);
  }
  return image;
}

}  // namespace voxflow
