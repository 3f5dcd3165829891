#pragma once
// RgbImage: an 8-bit RGB raster for the error-map picture, and PNG encoding/decoding of it (libpng).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace engine {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(Rgb, Rgb) = default;
};

class RgbImage {
 public:
  /// A `width` x `height` image filled with `background`.
  RgbImage(int width, int height, Rgb background = {255, 255, 255});
  int width() const { return width_; }
  int height() const { return height_; }
  /// Pixel (x, y), y down from the top; writes outside the image are ignored.
  void set(int x, int y, Rgb c);
  Rgb at(int x, int y) const;
  /// Fills the rectangle [x, x + w) x [y, y + h), clipped to the image.
  void fill_rect(int x, int y, int w, int h, Rgb c);
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
};

/// PNG bytes of `image` (8-bit RGB). Throws common::RuntimeError if libpng fails.
std::string encode_png(const RgbImage& image);

/// Writes `image` as a PNG file atomically; throws common::RuntimeError naming the path on failure.
void write_png(const std::filesystem::path& path, const RgbImage& image);

/// Decodes a PNG file into RGB (any bit depth/colour type libpng can expand); throws common::InputError
/// naming the path when it is missing or not a PNG.
RgbImage read_png(const std::filesystem::path& path);

}  // namespace engine
