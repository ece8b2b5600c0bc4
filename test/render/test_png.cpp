#include <boost/test/unit_test.hpp>

#include "png_decoder.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/internal/render/deflate.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#ifdef SMA_TEST_HAVE_ZLIB
#include <zlib.h>

BOOST_AUTO_TEST_SUITE(png)
#endif

namespace SMA = CGAL::Surface_mesh_analysis;
using SMA::IO::Image;
using SMA::IO::Png_compression;

namespace {

/// Noise, so that nothing compresses; `opaque` forces alpha to 255.
Image noise_image(int width, int height, bool opaque, unsigned seed)
{
  std::mt19937 random(seed);
  Image image(width, height);
  for (auto& byte : image.rgba)
    byte = std::uint8_t(random() & 0xFF);
  if (opaque)
    for (std::size_t i = 3; i < image.rgba.size(); i += 4)
      image.rgba[i] = 255;
  return image;
}

/// What a rendered picture looks like to the compressor: a flat background, smooth gradients,
/// a few hard edges, and a little noise.
Image picture_like_image(int width, int height)
{
  std::mt19937 random(7);
  Image image(width, height, {255, 255, 255, 255});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int dx = x - width / 2, dy = y - height / 2;
      if (dx * dx + dy * dy < (height / 3) * (height / 3)) {
        const auto shade = std::uint8_t(60 + (150 * (x + y)) / (width + height) + (random() % 3));
        image.set_pixel(x, y, {shade, std::uint8_t(shade / 2), 200, 255});
      }
    }
  return image;
}

void check_round_trip(const Image& image, Png_compression compression, int expected_colour_type)
{
  const auto png = sma_test::decode_png(SMA::IO::encode_png(image, compression));
  BOOST_TEST(png.width == std::uint32_t(image.width));
  BOOST_TEST(png.height == std::uint32_t(image.height));
  BOOST_TEST(png.colour_type == expected_colour_type);
  BOOST_TEST((png.chunk_types == std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  BOOST_TEST(png.rgba == image.rgba, boost::test_tools::per_element());
  for (int type : png.block_types)
    BOOST_TEST(type == (compression == Png_compression::stored ? 0 : 2));
}

std::vector<std::uint8_t> read_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

template <class F>
void check_throws_kind(F&& f, SMA::Error_kind kind, const std::string& words_in_message)
{
  try {
    f();
    BOOST_ERROR("no exception");
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST(SMA::to_string(e.kind()) == SMA::to_string(kind));
    BOOST_TEST(std::string(e.what()).find(words_in_message) != std::string::npos, e.what());
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(known_checksums)
{
  // Published values: CRC-32 of "IEND" is the last four bytes of every PNG; Adler-32 of
  // "Wikipedia" is the example of RFC 1950's Wikipedia article.
  const std::string iend = "IEND", wikipedia = "Wikipedia";
  BOOST_TEST(SMA::internal::render::crc32(reinterpret_cast<const std::uint8_t*>(iend.data()), 4) ==
             0xAE426082u);
  BOOST_TEST(SMA::internal::render::adler32(std::vector<std::uint8_t>(wikipedia.begin(), wikipedia.end())) ==
             0x11E60398u);
  const auto png = SMA::IO::encode_png(Image(1, 1));
  const std::vector<std::uint8_t> iend_chunk = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  BOOST_TEST(std::vector<std::uint8_t>(png.end() - 12, png.end()) == iend_chunk,
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(rgba_noise_round_trips_in_both_modes)
{
  for (auto compression : {Png_compression::deflate, Png_compression::stored})
    for (int size : {1, 2, 3, 17, 64}) {
      check_round_trip(noise_image(size, size + 1, false, unsigned(size)), compression, 6);
      check_round_trip(noise_image(size + 2, size, true, unsigned(size) + 100), compression, 2);
    }
}

BOOST_AUTO_TEST_CASE(large_image_needs_many_stored_blocks)
{
  // 300 x 200 RGB = 180 600 bytes of scanlines: three stored blocks of at most 65 535 bytes.
  const Image image = noise_image(300, 200, true, 3);
  const auto png = sma_test::decode_png(SMA::IO::encode_png(image, Png_compression::stored));
  BOOST_TEST(png.block_types.size() == 3u);
  BOOST_TEST(png.rgba == image.rgba);
}

BOOST_AUTO_TEST_CASE(pictures_compress_well)
{
  const Image image = picture_like_image(640, 480);
  check_round_trip(image, Png_compression::deflate, 2);
  const std::size_t raw_size = 640 * 480 * 3;
  const std::size_t compressed = SMA::IO::encode_png(image).size();
  BOOST_TEST_MESSAGE("640x480 picture: " << compressed << " bytes, raw " << raw_size);
  BOOST_TEST(compressed * 10 < raw_size);

  // One colour everywhere: long matches (length 258) and a tiny file.
  const Image flat(1000, 1000, {10, 20, 30, 255});
  check_round_trip(flat, Png_compression::deflate, 2);
  BOOST_TEST(SMA::IO::encode_png(flat).size() < 10000u);
}

BOOST_AUTO_TEST_CASE(huffman_lengths_are_limited_and_complete)
{
  // Fibonacci frequencies give the deepest possible Huffman tree (one more level per symbol):
  // the length limit must kick in, and the code must stay complete (Kraft sum exactly 1).
  std::vector<std::uint64_t> frequencies(30);
  frequencies[0] = frequencies[1] = 1;
  for (std::size_t i = 2; i < frequencies.size(); ++i)
    frequencies[i] = frequencies[i - 1] + frequencies[i - 2];
  for (int limit : {7, 15}) {
    const auto lengths = SMA::internal::render::huffman_code_lengths(frequencies, limit);
    double kraft = 0;
    for (int l : lengths) {
      BOOST_TEST(l >= 1);
      BOOST_TEST(l <= limit);
      kraft += std::ldexp(1.0, -l);
    }
    BOOST_TEST(kraft == 1.0);
  }
}

#ifdef SMA_TEST_HAVE_ZLIB
BOOST_AUTO_TEST_CASE(zlib_agrees)
{
  // A second, widely used inflater reads our stream too.
  const Image image = picture_like_image(200, 150);
  const auto bytes = SMA::IO::encode_png(image);
  const auto decoded = sma_test::decode_png(bytes);
  // The IDAT chunk starts after the signature (8) and IHDR (25 bytes), at its length field.
  const std::size_t idat = 8 + 25;
  const std::size_t length = sma_test::read_u32(bytes, idat);
  std::vector<std::uint8_t> raw((3 * 200 + 1) * 150);
  uLongf raw_size = uLongf(raw.size());
  BOOST_TEST(uncompress(raw.data(), &raw_size, &bytes[idat + 8], uLong(length)) == Z_OK);
  BOOST_TEST(raw_size == raw.size());
  BOOST_TEST(decoded.rgba == image.rgba);
}
#endif

BOOST_AUTO_TEST_CASE(write_png_writes_the_encoded_bytes)
{
  const Image image = noise_image(20, 10, false, 11);
  const std::string path = "test_png_output.png";
  SMA::IO::write_png(path, image);
  BOOST_TEST(read_bytes(path) == SMA::IO::encode_png(image));
  std::remove(path.c_str());
}

BOOST_AUTO_TEST_CASE(bad_images_and_paths_are_rejected)
{
  check_throws_kind([] { SMA::IO::encode_png(Image()); }, SMA::Error_kind::bad_parameter, "0 x 0");
  check_throws_kind([] { SMA::IO::write_png("x.png", Image(0, 5)); }, SMA::Error_kind::bad_parameter,
                    "at least 1 x 1");
  Image truncated(4, 4);
  truncated.rgba.pop_back();
  check_throws_kind([&] { SMA::IO::encode_png(truncated); }, SMA::Error_kind::bad_parameter,
                    "needs 64 bytes");
  check_throws_kind([] { Image(-1, 3); }, SMA::Error_kind::bad_parameter, "negative");
  check_throws_kind([] { SMA::IO::write_png("/no/such/folder/x.png", Image(2, 2)); },
                    SMA::Error_kind::unreadable_file, "/no/such/folder/x.png");
}

BOOST_AUTO_TEST_SUITE_END()
