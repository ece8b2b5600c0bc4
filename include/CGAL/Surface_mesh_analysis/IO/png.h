// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_PNG_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_PNG_H

/// \file png.h
/// An RGBA image and an RGB colour in memory, and a dependency-free PNG writer for the image
/// (8 bits per channel, RGB or RGBA, deflate compression written by the package itself).

#include <CGAL/Surface_mesh_analysis/IO/output_file.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/zlib_stream.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {

/// An 8-bit RGB colour.
struct Rgb
{
  std::uint8_t r = 0; ///< red
  std::uint8_t g = 0; ///< green
  std::uint8_t b = 0; ///< blue

  /// Channel-wise equality.
  friend bool operator==(const Rgb& x, const Rgb& y) { return x.r == y.r && x.g == y.g && x.b == y.b; }
  /// Channel-wise inequality.
  friend bool operator!=(const Rgb& x, const Rgb& y) { return !(x == y); }
};

/// An 8-bit RGBA raster image, rows from top to bottom, pixels from left to right.
struct Image
{
  int width = 0;  ///< number of columns
  int height = 0; ///< number of rows
  /// `4 * width * height` bytes: red, green, blue, alpha of pixel (x, y) at `4 * (y * width + x)`.
  std::vector<std::uint8_t> rgba;

  /// An empty image (0 × 0).
  Image() = default;

  /// A `columns` × `rows` image filled with the RGBA colour `fill`.
  /// \param columns the width, ≥ 0
  /// \param rows the height, ≥ 0
  /// \param fill the RGBA colour of every pixel
  /// \throws Invalid_input of kind `bad_parameter` when a size is negative (a zero size is
  ///         allowed here; `write_png()` rejects it)
  Image(int columns, int rows, std::array<std::uint8_t, 4> fill = {0, 0, 0, 255})
    : width(columns), height(rows)
  {
    if (columns < 0 || rows < 0)
      throw Invalid_input(Error_kind::bad_parameter, "Image: negative size " +
                          std::to_string(columns) + " x " + std::to_string(rows));
    rgba.resize(std::size_t(width) * std::size_t(height) * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i)
      rgba[i] = fill[i % 4];
  }

  /// The four channels of pixel (`x`, `y`).
  /// \param x the column
  /// \param y the row, from the top
  /// \returns the RGBA channels
  /// \pre `0 <= x < width`, `0 <= y < height`
  std::array<std::uint8_t, 4> pixel(int x, int y) const
  {
    const std::size_t i = byte_offset(x, y);
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }

  /// Sets the four channels of pixel (`x`, `y`).
  /// \param x the column
  /// \param y the row, from the top
  /// \param value the RGBA channels
  /// \pre `0 <= x < width`, `0 <= y < height`
  void set_pixel(int x, int y, std::array<std::uint8_t, 4> value)
  {
    const std::size_t i = byte_offset(x, y);
    for (std::size_t c = 0; c < 4; ++c)
      rgba[i + c] = value[c];
  }

private:
  std::size_t byte_offset(int x, int y) const
  {
    return 4 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
  }
};

/// How `write_png()` and `encode_png()` compress the pixel data.
enum class Png_compression {
  deflate, ///< LZ77 + dynamic Huffman codes: small files (the default)
  stored   ///< uncompressed deflate blocks: larger files, fastest to write
};

} // namespace IO

namespace internal {
namespace render {

inline std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0)
{
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k)
        c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i)
    crc = table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

inline void append_big_endian(std::vector<std::uint8_t>& out, std::uint32_t value)
{
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(std::uint8_t((value >> shift) & 0xFF));
}

/// Appends a chunk: length, type, data, CRC-32 of type and data.
inline void append_chunk(std::vector<std::uint8_t>& out, const char (&type)[5],
                         const std::vector<std::uint8_t>& data)
{
  append_big_endian(out, std::uint32_t(data.size()));
  const std::size_t type_start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  append_big_endian(out, crc32(out.data() + type_start, out.size() - type_start));
}

inline void check_image(const IO::Image& image, const char* caller)
{
  if (image.width <= 0 || image.height <= 0)
    throw Invalid_input(Error_kind::bad_parameter,
                        std::string(caller) + ": the image is " + std::to_string(image.width) +
                            " x " + std::to_string(image.height) +
                            " pixels; a PNG needs at least 1 x 1");
  const std::size_t expected = 4 * std::size_t(image.width) * std::size_t(image.height);
  if (image.rgba.size() != expected)
    throw Invalid_input(Error_kind::bad_parameter,
                        std::string(caller) + ": a " + std::to_string(image.width) + " x " +
                            std::to_string(image.height) + " image needs " +
                            std::to_string(expected) + " bytes of RGBA data; it has " +
                            std::to_string(image.rgba.size()));
}

inline bool is_opaque(const IO::Image& image)
{
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    if (image.rgba[i] != 255)
      return false;
  return true;
}

inline int paeth_predictor(int left, int up, int up_left)
{
  const int p = left + up - up_left;
  const int to_left = std::abs(p - left), to_up = std::abs(p - up), to_up_left = std::abs(p - up_left);
  if (to_left <= to_up && to_left <= to_up_left)
    return left;
  return to_up <= to_up_left ? up : up_left;
}

/// Row `row` filtered with PNG filter `type` (0 none, 1 sub, 2 up, 3 average, 4 Paeth).
inline std::vector<std::uint8_t> filtered_row(const std::uint8_t* row, const std::uint8_t* above,
                                              std::size_t row_bytes, std::size_t pixel_bytes, int type)
{
  std::vector<std::uint8_t> out(row_bytes);
  for (std::size_t i = 0; i < row_bytes; ++i) {
    const int left = i >= pixel_bytes ? row[i - pixel_bytes] : 0;
    const int up = above ? above[i] : 0;
    const int up_left = (above && i >= pixel_bytes) ? above[i - pixel_bytes] : 0;
    int prediction = 0;
    switch (type) {
      case 1: prediction = left; break;
      case 2: prediction = up; break;
      case 3: prediction = (left + up) / 2; break;
      case 4: prediction = paeth_predictor(left, up, up_left); break;
      default: break;
    }
    out[i] = std::uint8_t((row[i] - prediction) & 0xFF);
  }
  return out;
}

/// The usual heuristic of PNG encoders: per row, the filter whose output has the smallest sum
/// of absolute values taken as signed bytes compresses best.
inline void append_best_filtered_row(std::vector<std::uint8_t>& out, const std::uint8_t* row,
                                     const std::uint8_t* above, std::size_t row_bytes,
                                     std::size_t pixel_bytes)
{
  std::vector<std::uint8_t> best;
  long long best_cost = -1;
  int best_type = 0;
  for (int type = 0; type <= 4; ++type) {
    auto candidate = filtered_row(row, above, row_bytes, pixel_bytes, type);
    long long cost = 0;
    for (std::uint8_t byte : candidate)
      cost += std::abs(int(static_cast<std::int8_t>(byte)));
    if (best_cost < 0 || cost < best_cost) {
      best_cost = cost;
      best_type = type;
      best.swap(candidate);
    }
  }
  out.push_back(std::uint8_t(best_type));
  out.insert(out.end(), best.begin(), best.end());
}

/// The PNG scanlines (filter byte + pixels) of rows of `row_bytes` packed bytes each.
inline std::vector<std::uint8_t> filtered_rows(const std::vector<std::uint8_t>& packed, std::size_t row_bytes,
                                               std::size_t height, std::size_t pixel_bytes, bool filter)
{
  std::vector<std::uint8_t> out;
  out.reserve((row_bytes + 1) * height);
  for (std::size_t y = 0; y < height; ++y) {
    const std::uint8_t* row = &packed[y * row_bytes];
    const std::uint8_t* above = y > 0 ? row - row_bytes : nullptr;
    if (filter) {
      append_best_filtered_row(out, row, above, row_bytes, pixel_bytes);
    } else {
      out.push_back(0);
      out.insert(out.end(), row, row + row_bytes);
    }
  }
  return out;
}

/// The PNG scanlines (filter byte + pixels) of `image`, 3 or 4 bytes per pixel.
inline std::vector<std::uint8_t> filtered_scanlines(const IO::Image& image, std::size_t pixel_bytes,
                                                    bool filter)
{
  const std::size_t width = std::size_t(image.width);
  std::vector<std::uint8_t> packed(width * pixel_bytes * std::size_t(image.height));
  for (std::size_t p = 0; p < width * std::size_t(image.height); ++p)
    std::memcpy(&packed[p * pixel_bytes], &image.rgba[4 * p], pixel_bytes);
  return filtered_rows(packed, width * pixel_bytes, std::size_t(image.height), pixel_bytes, filter);
}

/// The IHDR chunk's data: size, bit depth, colour type, deflate, adaptive filters, no interlacing.
inline std::vector<std::uint8_t> png_header(int width, int height, std::uint8_t bit_depth, std::uint8_t colour_type)
{
  std::vector<std::uint8_t> header;
  append_big_endian(header, std::uint32_t(width));
  append_big_endian(header, std::uint32_t(height));
  header.insert(header.end(), {bit_depth, colour_type, 0, 0, 0});
  return header;
}

/// A whole PNG file of the given header and scanlines, one IDAT chunk.
inline std::vector<std::uint8_t> png_file(const std::vector<std::uint8_t>& header,
                                          const std::vector<std::uint8_t>& scanlines, bool compress)
{
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  append_chunk(png, "IHDR", header);
  append_chunk(png, "IDAT", Surface_mesh_analysis::internal::compiled::zlib_stream(scanlines, compress));
  append_chunk(png, "IEND", {});
  return png;
}

} // namespace render
} // namespace internal

namespace IO {

/// The bytes of a PNG file holding `image`: 8 bits per channel, colour type RGB when every
/// pixel is opaque (alpha 255), RGBA otherwise; no interlacing; one IDAT chunk.
///
/// \ingroup PkgSmaIO
/// \param image the picture; `rgba` holds `4 * width * height` bytes
/// \param compression `Png_compression::deflate` (adaptive row filters, LZ77 and Huffman
///        codes) or `Png_compression::stored` (no filter, uncompressed blocks)
/// \returns the bytes of the file
/// \complexity linear in the number of pixels
/// \throws Invalid_input of kind `bad_parameter` when the image is empty or `rgba` does not
///         hold `4 * width * height` bytes
inline std::vector<std::uint8_t> encode_png(const Image& image,
                                            Png_compression compression = Png_compression::deflate)
{
  // Inside IO, `internal` could name IO::internal (read_mesh.h has one): qualify fully.
  namespace detail = Surface_mesh_analysis::internal::render;
  detail::check_image(image, "encode_png");
  const bool opaque = detail::is_opaque(image);
  const bool compress = compression == Png_compression::deflate;

  const auto header = detail::png_header(image.width, image.height, 8, opaque ? 2 : 6); // RGB or RGBA
  return detail::png_file(header, detail::filtered_scanlines(image, opaque ? 3 : 4, compress), compress);
}

/// The bytes of a 16-bit RGB PNG file (colour type 2, bit depth 16) of `width` × `height`
/// pixels: `rgb` holds 3 values per pixel, rows from top to bottom (for data images, such as
/// geometry images, whose 8 bits per channel would lose precision).
/// \ingroup PkgSmaIO
/// \param width the number of columns, > 0
/// \param height the number of rows, > 0
/// \param rgb 3 values per pixel, rows from top to bottom
/// \param compression as for `encode_png()`
/// \returns the bytes of the file
/// \throws Invalid_input of kind `bad_parameter` when a size is not positive or `rgb` does not
///         hold `3 * width * height` values
inline std::vector<std::uint8_t> encode_png16_rgb(int width, int height, const std::vector<std::uint16_t>& rgb,
                                                  Png_compression compression = Png_compression::deflate)
{
  namespace detail = Surface_mesh_analysis::internal::render;
  if (width <= 0 || height <= 0 || rgb.size() != 3 * std::size_t(width) * std::size_t(height))
    throw Invalid_input(Error_kind::bad_parameter, "encode_png16_rgb: " + std::to_string(rgb.size()) +
                        " values for a " + std::to_string(width) + " x " + std::to_string(height) + " image");
  std::vector<std::uint8_t> packed;
  packed.reserve(2 * rgb.size());
  for (std::uint16_t value : rgb) { // PNG samples are big-endian
    packed.push_back(std::uint8_t(value >> 8));
    packed.push_back(std::uint8_t(value & 0xFF));
  }
  const bool compress = compression == Png_compression::deflate;
  const auto scanlines = detail::filtered_rows(packed, 6 * std::size_t(width), std::size_t(height), 6, compress);
  return detail::png_file(detail::png_header(width, height, 16, 2), scanlines, compress);
}

/// Writes `image` to the PNG file `path` (see `encode_png()` for the format) through an
/// `Output_file`: a failure leaves no partial file.
///
/// \ingroup PkgSmaIO
/// \param path the file to create or replace
/// \param image the picture
/// \param compression as for `encode_png()`
/// \throws Invalid_input of kind `bad_parameter` when the image is empty or its `rgba` size is
///         wrong, of kind `unreadable_file` when the file cannot be created or written (the
///         message names the path and the system's reason, see `Output_file`)
inline void write_png(const std::string& path, const Image& image,
                      Png_compression compression = Png_compression::deflate)
{
  const auto bytes = encode_png(image, compression);
  Output_file file(path);
  file.stream().write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  file.commit();
}

} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_PNG_H
