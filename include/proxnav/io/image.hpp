// RgbImage: a plain 8-bit RGB picture, and PNG encoding / atomic PNG writing (via cairo).
// Costmap renders are produced as RgbImage so tests can check pixels before anything is written.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace proxnav::io {

using Rgb = std::array<std::uint8_t, 3>;

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< row-major, top row first, 3 bytes (r, g, b) per pixel

  RgbImage() = default;
  RgbImage(int w, int h, Rgb fill = {255, 255, 255});
  Rgb at(int x, int y) const;
  void set(int x, int y, Rgb c);
};

/// Largest side accepted for an image [pixels] (checked before allocating).
inline constexpr int kMaxImageSide = 16384;

/// PNG bytes of the image. Throws std::runtime_error when encoding fails.
std::string encode_png(const RgbImage& image);
/// Writes the image as PNG atomically. Throws std::runtime_error on I/O failure.
void write_png(const RgbImage& image, const std::filesystem::path& path);
/// Width and height of a PNG file (reads the IHDR chunk), or {0, 0} when it is not a PNG.
std::array<int, 2> png_size(const std::filesystem::path& path);

}  // namespace proxnav::io
