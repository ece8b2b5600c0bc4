// An independent PNG decoder for the tests of IO/png.h: it shares no code with the writer
// (bitwise CRC instead of a table, canonical-Huffman decoding by code counts in the manner of
// zlib's puff.c), so a bug in the writer cannot be mirrored here. Every violation of the format
// throws std::runtime_error with a description.

#ifndef SMA_TEST_PNG_DECODER_H
#define SMA_TEST_PNG_DECODER_H

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace sma_test {

struct Decoded_png
{
  std::uint32_t width = 0, height = 0;
  int colour_type = 0;                  ///< 2 RGB, 6 RGBA
  int bit_depth = 8;                    ///< 8, or 16 (RGB only)
  std::vector<std::string> chunk_types; ///< in file order
  std::vector<int> block_types;         ///< deflate BTYPE of every block, in order
  std::vector<std::uint8_t> rgba;       ///< always 4 channels (alpha 255 for RGB); 8-bit files
  std::vector<std::uint16_t> rgb16;     ///< 3 channels per pixel; 16-bit files
};

inline void fail(const std::string& what) { throw std::runtime_error("PNG decoder: " + what); }

inline std::uint32_t bitwise_crc32(const std::uint8_t* data, std::size_t size)
{
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k)
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

inline std::uint32_t read_u32(const std::vector<std::uint8_t>& bytes, std::size_t at)
{
  if (at + 4 > bytes.size())
    fail("truncated");
  return (std::uint32_t(bytes[at]) << 24) | (std::uint32_t(bytes[at + 1]) << 16) |
         (std::uint32_t(bytes[at + 2]) << 8) | std::uint32_t(bytes[at + 3]);
}

class Bit_reader
{
public:
  Bit_reader(const std::vector<std::uint8_t>& bytes, std::size_t begin, std::size_t end)
    : bytes_(bytes), position_(begin), end_(end)
  {}
  int bit()
  {
    if (position_ >= end_)
      fail("deflate data ends early");
    const int b = (bytes_[position_] >> used_) & 1;
    if (++used_ == 8) {
      used_ = 0;
      ++position_;
    }
    return b;
  }
  int bits(int count)
  {
    int value = 0;
    for (int i = 0; i < count; ++i)
      value |= bit() << i;
    return value;
  }
  void skip_to_byte()
  {
    if (used_ != 0) {
      used_ = 0;
      ++position_;
    }
  }
  std::uint8_t byte()
  {
    if (position_ >= end_)
      fail("stored block ends early");
    return bytes_[position_++];
  }
  std::size_t position() const { return position_; }

private:
  const std::vector<std::uint8_t>& bytes_;
  std::size_t position_, end_;
  int used_ = 0;
};

/// Canonical Huffman decoding table: how many codes of each length, symbols in code order.
struct Huffman_table
{
  std::array<int, 16> count{};
  std::vector<int> symbols;

  /// `require_complete`: the code fills its whole code space, as every Huffman tree does
  /// (the writer builds Huffman trees, so anything else is a writer bug).
  explicit Huffman_table(const std::vector<int>& lengths, bool require_complete = true)
  {
    for (int l : lengths)
      ++count[std::size_t(l)];
    count[0] = 0;
    int left = 1; // codes still available at the current length; negative: over-subscribed
    for (int len = 1; len < 16; ++len) {
      left = 2 * left - count[std::size_t(len)];
      if (left < 0)
        fail("over-subscribed Huffman code");
    }
    if (require_complete && left != 0)
      fail("incomplete Huffman code");
    std::array<int, 16> offset{};
    for (int len = 1; len < 15; ++len)
      offset[std::size_t(len) + 1] = offset[std::size_t(len)] + count[std::size_t(len)];
    symbols.assign(lengths.size(), 0);
    for (std::size_t s = 0; s < lengths.size(); ++s)
      if (lengths[s] != 0)
        symbols[std::size_t(offset[std::size_t(lengths[s])]++)] = int(s);
  }

  int decode(Bit_reader& in) const
  {
    int code = 0, first = 0, index = 0;
    for (int len = 1; len < 16; ++len) {
      code |= in.bit();
      const int n = count[std::size_t(len)];
      if (code - n < first)
        return symbols[std::size_t(index + (code - first))];
      index += n;
      first = (first + n) << 1;
      code <<= 1;
    }
    fail("invalid Huffman code");
    return -1;
  }
};

inline void inflate_codes(Bit_reader& in, const Huffman_table& literals,
                          const Huffman_table& distances, std::vector<std::uint8_t>& out)
{
  static const int length_base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                      31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  static const int length_extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  static const int distance_base[30] = {1,    2,    3,    4,    5,    7,     9,     13,    17,  25,
                                        33,   49,   65,   97,   129,  193,   257,   385,   513, 769,
                                        1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
  static const int distance_extra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                         6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
  while (true) {
    const int symbol = literals.decode(in);
    if (symbol < 256) {
      out.push_back(std::uint8_t(symbol));
      continue;
    }
    if (symbol == 256)
      return;
    const int l = symbol - 257;
    if (l >= 29)
      fail("invalid length symbol");
    const int length = length_base[l] + in.bits(length_extra[l]);
    const int d = distances.decode(in);
    if (d >= 30)
      fail("invalid distance symbol");
    const std::size_t distance = std::size_t(distance_base[d] + in.bits(distance_extra[d]));
    if (distance > out.size())
      fail("distance before the start of the data");
    for (int k = 0; k < length; ++k)
      out.push_back(out[out.size() - distance]);
  }
}

inline void inflate_dynamic(Bit_reader& in, std::vector<std::uint8_t>& out)
{
  const int nlen = in.bits(5) + 257, ndist = in.bits(5) + 1, ncode = in.bits(4) + 4;
  static const int order[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
  std::vector<int> code_lengths(19, 0);
  for (int k = 0; k < ncode; ++k)
    code_lengths[std::size_t(order[k])] = in.bits(3);
  const Huffman_table length_table(code_lengths);
  std::vector<int> lengths;
  while (int(lengths.size()) < nlen + ndist) {
    const int symbol = length_table.decode(in);
    if (symbol < 16) {
      lengths.push_back(symbol);
    } else if (symbol == 16) {
      if (lengths.empty())
        fail("repeat with no previous length");
      const int repeat = 3 + in.bits(2);
      lengths.insert(lengths.end(), std::size_t(repeat), lengths.back());
    } else {
      const int repeat = symbol == 17 ? 3 + in.bits(3) : 11 + in.bits(7);
      lengths.insert(lengths.end(), std::size_t(repeat), 0);
    }
  }
  if (int(lengths.size()) != nlen + ndist)
    fail("code lengths overrun");
  if (lengths[256] == 0)
    fail("no end-of-block code");
  const Huffman_table literals(std::vector<int>(lengths.begin(), lengths.begin() + nlen));
  const Huffman_table distances(std::vector<int>(lengths.begin() + nlen, lengths.end()));
  inflate_codes(in, literals, distances, out);
}

inline void inflate_fixed(Bit_reader& in, std::vector<std::uint8_t>& out)
{
  std::vector<int> lengths(288, 8);
  for (int s = 144; s < 256; ++s)
    lengths[std::size_t(s)] = 9;
  for (int s = 256; s < 280; ++s)
    lengths[std::size_t(s)] = 7;
  inflate_codes(in, Huffman_table(lengths), Huffman_table(std::vector<int>(30, 5), false), out);
}

inline void inflate_stored(Bit_reader& in, std::vector<std::uint8_t>& out)
{
  in.skip_to_byte();
  // One call per statement: the evaluation order of the operands of | is unspecified.
  const auto read_u16 = [&in] {
    const int low = in.byte();
    const int high = in.byte();
    return low | (high << 8);
  };
  const int len = read_u16();
  const int nlen = read_u16();
  if ((len ^ 0xFFFF) != nlen)
    fail("stored block length and its complement disagree");
  for (int k = 0; k < len; ++k)
    out.push_back(in.byte());
}

/// Inflates a zlib stream and checks its header and Adler-32.
inline std::vector<std::uint8_t> zlib_decompress(const std::vector<std::uint8_t>& z,
                                                 std::vector<int>& block_types)
{
  if (z.size() < 6)
    fail("zlib stream too short");
  if ((z[0] & 0x0F) != 8 || (z[0] >> 4) > 7)
    fail("not deflate with a window of at most 32K");
  if (((unsigned(z[0]) << 8) | z[1]) % 31 != 0)
    fail("zlib header check bits wrong");
  if (z[1] & 0x20)
    fail("preset dictionary not allowed in PNG");
  Bit_reader in(z, 2, z.size() - 4);
  std::vector<std::uint8_t> out;
  int last = 0;
  do {
    last = in.bit();
    const int type = in.bits(2);
    block_types.push_back(type);
    if (type == 0)
      inflate_stored(in, out);
    else if (type == 1)
      inflate_fixed(in, out);
    else if (type == 2)
      inflate_dynamic(in, out);
    else
      fail("reserved block type 3");
  } while (!last);
  in.skip_to_byte();
  if (in.position() != z.size() - 4)
    fail("data after the final deflate block");
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t byte : out) {
    a = (a + byte) % 65521;
    b = (b + a) % 65521;
  }
  if (((b << 16) | a) != read_u32(z, z.size() - 4))
    fail("Adler-32 mismatch");
  return out;
}

inline int paeth(int a, int b, int c)
{
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
}

/// Decodes a whole PNG file held in `bytes`.
inline Decoded_png decode_png(const std::vector<std::uint8_t>& bytes)
{
  static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (bytes.size() < 8 || !std::equal(signature, signature + 8, bytes.begin()))
    fail("bad signature");
  Decoded_png png;
  std::vector<std::uint8_t> compressed;
  std::size_t at = 8;
  while (at < bytes.size()) {
    const std::uint32_t length = read_u32(bytes, at);
    if (at + 12 + length > bytes.size())
      fail("chunk runs past the end of the file");
    const std::string type(bytes.begin() + std::ptrdiff_t(at + 4), bytes.begin() + std::ptrdiff_t(at + 8));
    if (bitwise_crc32(&bytes[at + 4], length + 4) != read_u32(bytes, at + 8 + length))
      fail("CRC mismatch in chunk " + type);
    png.chunk_types.push_back(type);
    const std::size_t data = at + 8;
    if (type == "IHDR") {
      if (length != 13)
        fail("IHDR length");
      png.width = read_u32(bytes, data);
      png.height = read_u32(bytes, data + 4);
      png.colour_type = bytes[data + 9];
      png.bit_depth = bytes[data + 8];
      const bool depth_ok = png.bit_depth == 8 || (png.bit_depth == 16 && png.colour_type == 2);
      if (!depth_ok || (png.colour_type != 2 && png.colour_type != 6) ||
          bytes[data + 10] != 0 || bytes[data + 11] != 0 || bytes[data + 12] != 0)
        fail("unsupported IHDR");
    } else if (type == "IDAT") {
      compressed.insert(compressed.end(), bytes.begin() + std::ptrdiff_t(data),
                        bytes.begin() + std::ptrdiff_t(data + length));
    }
    at += 12 + length;
  }
  if (png.chunk_types.empty() || png.chunk_types.front() != "IHDR" || png.chunk_types.back() != "IEND")
    fail("chunks must start with IHDR and end with IEND");

  const auto raw = zlib_decompress(compressed, png.block_types);
  const std::size_t channels = png.colour_type == 6 ? 4 : 3;
  const std::size_t pixel_bytes = channels * std::size_t(png.bit_depth / 8);
  const std::size_t row_bytes = pixel_bytes * png.width;
  if (raw.size() != (row_bytes + 1) * png.height)
    fail("wrong amount of pixel data");
  std::vector<std::uint8_t> pixels(row_bytes * png.height);
  for (std::size_t y = 0; y < png.height; ++y) {
    const int filter = raw[y * (row_bytes + 1)];
    if (filter > 4)
      fail("unknown filter type");
    for (std::size_t i = 0; i < row_bytes; ++i) {
      const int x = raw[y * (row_bytes + 1) + 1 + i];
      const int a = i >= pixel_bytes ? pixels[y * row_bytes + i - pixel_bytes] : 0;
      const int b = y > 0 ? pixels[(y - 1) * row_bytes + i] : 0;
      const int c = (y > 0 && i >= pixel_bytes) ? pixels[(y - 1) * row_bytes + i - pixel_bytes] : 0;
      const int predictor[5] = {0, a, b, (a + b) / 2, paeth(a, b, c)};
      pixels[y * row_bytes + i] = std::uint8_t((x + predictor[filter]) & 0xFF);
    }
  }
  if (png.bit_depth == 16) {
    for (std::size_t i = 0; i + 1 < pixels.size(); i += 2)
      png.rgb16.push_back(std::uint16_t((pixels[i] << 8) | pixels[i + 1]));
    return png;
  }
  png.rgba.resize(4 * std::size_t(png.width) * png.height);
  for (std::size_t p = 0; p < std::size_t(png.width) * png.height; ++p)
    for (std::size_t k = 0; k < 4; ++k)
      png.rgba[4 * p + k] = k < channels ? pixels[channels * p + k] : 255;
  return png;
}

} // namespace sma_test

#endif // SMA_TEST_PNG_DECODER_H
