#pragma once
// 8-bit RGB images written and read as PNG files through libpng.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace griplab::experiments {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major, top row first, 3 bytes per pixel

  RgbImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(3 * w * h), 0) {}
  [[nodiscard]] std::uint8_t* pixel(int u, int v) {
    return &rgb[3 * (static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u))];
  }
};

/// Writes `image` to `file` (replaced atomically). Throws InputError naming the file.
void write_png(const RgbImage& image, const std::filesystem::path& file);
/// Reads an RGB PNG (any PNG, converted to 8-bit RGB). Throws InputError naming the file.
[[nodiscard]] RgbImage read_png(const std::filesystem::path& file);

}  // namespace griplab::experiments
