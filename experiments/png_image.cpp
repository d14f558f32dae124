#include "experiments/png_image.h"

#include "engine/input_error.h"

#include <png.h>

#include <cstring>
#include <string>
#include <system_error>

namespace griplab::experiments {

void write_png(const RgbImage& image, const std::filesystem::path& file) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const std::filesystem::path partial = file.string() + ".partial";
  if (png_image_write_to_file(&png, partial.c_str(), 0, image.rgb.data(), 0, nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw InputError(file.string() + ": cannot write the PNG image: " + why);
  }
  std::error_code error;
  std::filesystem::rename(partial, file, error);
  if (error) throw InputError(file.string() + ": cannot write the PNG image: " + error.message());
}

RgbImage read_png(const std::filesystem::path& file) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, file.c_str()) == 0) {
    throw InputError(file.string() + ": not a readable PNG image: " + png.message);
  }
  png.format = PNG_FORMAT_RGB;
  RgbImage image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw InputError(file.string() + ": not a readable PNG image: " + why);
  }
  return image;
}

}  // namespace griplab::experiments
