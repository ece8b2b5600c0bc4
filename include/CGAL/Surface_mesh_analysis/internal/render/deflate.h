// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_DEFLATE_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_DEFLATE_H

// A small zlib stream writer (RFC 1950) around a deflate compressor (RFC 1951), so that
// IO/png.h needs no library. Two modes:
//  - stored: uncompressed blocks, trivially correct, used to test the container;
//  - compressed: greedy LZ77 with hash chains and one dynamic-Huffman block per chunk of
//    symbols. Rendered pictures (flat backgrounds, smooth shading after PNG filtering) compress
//    to a small fraction of their raw size with this, which is all the package needs.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace render {

inline std::uint32_t adler32(const std::vector<std::uint8_t>& data)
{
  constexpr std::uint32_t modulus = 65521;
  // 5552 is the largest n such that 255 n (n + 1) / 2 + (n + 1) (modulus − 1) fits 32 bits,
  // so the modulo can wait that long.
  constexpr std::size_t chunk = 5552;
  std::uint32_t a = 1, b = 0;
  for (std::size_t start = 0; start < data.size(); start += chunk) {
    const std::size_t end = (std::min)(data.size(), start + chunk);
    for (std::size_t i = start; i < end; ++i) {
      a += data[i];
      b += a;
    }
    a %= modulus;
    b %= modulus;
  }
  return (b << 16) | a;
}

/// Appends bits to a byte vector least-significant bit first, as deflate wants.
class Bit_writer
{
public:
  explicit Bit_writer(std::vector<std::uint8_t>& out) : out_(out) {}

  void write_bits(std::uint32_t value, int count)
  {
    buffer_ |= std::uint64_t(value) << filled_;
    filled_ += count;
    while (filled_ >= 8) {
      out_.push_back(std::uint8_t(buffer_ & 0xFF));
      buffer_ >>= 8;
      filled_ -= 8;
    }
  }

  /// Huffman codes are defined most-significant bit first, hence the reversal.
  void write_code(std::uint32_t code, int length)
  {
    std::uint32_t reversed = 0;
    for (int i = 0; i < length; ++i)
      reversed |= ((code >> i) & 1u) << (length - 1 - i);
    write_bits(reversed, length);
  }

  void align_to_byte()
  {
    if (filled_ > 0)
      write_bits(0, 8 - filled_);
  }

private:
  std::vector<std::uint8_t>& out_;
  std::uint64_t buffer_ = 0;
  int filled_ = 0;
};

// ------------------------------------------------------------------ deflate's alphabets

constexpr int end_of_block = 256;
constexpr int literal_length_symbols = 286;
constexpr int distance_symbols = 30;
constexpr int code_length_symbols = 19;
constexpr int min_match = 3;
constexpr int max_match = 258;
constexpr int window_size = 32768;

inline const std::array<int, 29>& length_bases()
{
  static const std::array<int, 29> bases = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,
                                            15, 17, 19, 23, 27, 31, 35, 43, 51,  59,
                                            67, 83, 99, 115, 131, 163, 195, 227, 258};
  return bases;
}
inline const std::array<int, 29>& length_extra_bits()
{
  static const std::array<int, 29> extra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                            2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  return extra;
}
inline const std::array<int, 30>& distance_bases()
{
  static const std::array<int, 30> bases = {1,    2,    3,    4,    5,    7,     9,     13,
                                            17,   25,   33,   49,   65,   97,    129,   193,
                                            257,  385,  513,  769,  1025, 1537,  2049,  3073,
                                            4097, 6145, 8193, 12289, 16385, 24577};
  return bases;
}
inline const std::array<int, 30>& distance_extra_bits()
{
  static const std::array<int, 30> extra = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                            6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
  return extra;
}

/// The index of the last base not greater than `value`.
template <std::size_t N>
int bucket_of(int value, const std::array<int, N>& bases)
{
  return int(std::upper_bound(bases.begin(), bases.end(), value) - bases.begin()) - 1;
}

/// One LZ77 token: a literal byte (`length == 0`) or a back-reference.
struct Lz_token
{
  std::uint16_t length_or_literal = 0;
  std::uint16_t distance = 0; ///< 0 for a literal
};

/// Greedy LZ77 over `data` with hash chains on 3-byte prefixes. The chain walk is bounded so
/// the cost stays linear on long runs (flat image backgrounds).
inline std::vector<Lz_token> lz77_tokens(const std::vector<std::uint8_t>& data)
{
  constexpr int hash_bits = 15;
  constexpr int max_chain = 48;
  std::vector<int> head(std::size_t(1) << hash_bits, -1);
  std::vector<int> previous(data.size(), -1);
  const auto hash_at = [&](std::size_t i) {
    const std::uint32_t key = (std::uint32_t(data[i]) << 16) | (std::uint32_t(data[i + 1]) << 8) |
                              std::uint32_t(data[i + 2]);
    return (key * 2654435761u) >> (32 - hash_bits);
  };
  const auto insert = [&](std::size_t i) {
    if (i + min_match > data.size())
      return;
    const auto h = hash_at(i);
    previous[i] = head[h];
    head[h] = int(i);
  };

  std::vector<Lz_token> tokens;
  tokens.reserve(data.size() / 2);
  std::size_t i = 0;
  while (i < data.size()) {
    int best_length = 0, best_distance = 0;
    if (i + min_match <= data.size()) {
      const int limit = int((std::min)(std::size_t(max_match), data.size() - i));
      int candidate = head[hash_at(i)];
      for (int chain = 0; candidate >= 0 && chain < max_chain; ++chain) {
        const int distance = int(i) - candidate;
        if (distance > window_size)
          break;
        int length = 0;
        while (length < limit && data[std::size_t(candidate) + length] == data[i + length])
          ++length;
        if (length > best_length) {
          best_length = length;
          best_distance = distance;
          if (length == limit)
            break;
        }
        candidate = previous[std::size_t(candidate)];
      }
    }
    if (best_length >= min_match) {
      tokens.push_back({std::uint16_t(best_length), std::uint16_t(best_distance)});
      for (int k = 0; k < best_length; ++k)
        insert(i + k);
      i += std::size_t(best_length);
    } else {
      tokens.push_back({data[i], 0});
      insert(i);
      ++i;
    }
  }
  return tokens;
}

// ------------------------------------------------------------------ Huffman codes

/// Code lengths of a Huffman code for `frequencies`, none longer than `max_length`. Unused
/// symbols get length 0. When the optimal code is too deep, the frequencies are flattened
/// (halved, keeping used symbols used) and the code rebuilt: slightly suboptimal, always valid.
/// At least two symbols get a code, because a one-symbol code is incomplete and some inflaters
/// reject it.
inline std::vector<int> huffman_code_lengths(std::vector<std::uint64_t> frequencies, int max_length)
{
  const std::size_t n = frequencies.size();
  std::size_t used = std::count_if(frequencies.begin(), frequencies.end(),
                                   [](std::uint64_t f) { return f > 0; });
  for (std::size_t s = 0; used < 2 && s < n; ++s)
    if (frequencies[s] == 0) {
      frequencies[s] = 1;
      ++used;
    }

  while (true) {
    // Nodes 0..n-1 are the symbols; internal nodes follow. parent[] links them.
    std::vector<int> parent(2 * n, -1);
    using Entry = std::pair<std::uint64_t, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for (std::size_t s = 0; s < n; ++s)
      if (frequencies[s] > 0)
        queue.push({frequencies[s], int(s)});
    int next_node = int(n);
    while (queue.size() > 1) {
      const Entry a = queue.top();
      queue.pop();
      const Entry b = queue.top();
      queue.pop();
      parent[std::size_t(a.second)] = parent[std::size_t(b.second)] = next_node;
      queue.push({a.first + b.first, next_node++});
    }
    std::vector<int> lengths(n, 0);
    int deepest = 0;
    for (std::size_t s = 0; s < n; ++s) {
      if (frequencies[s] == 0)
        continue;
      int depth = 0;
      for (int node = int(s); parent[std::size_t(node)] >= 0; node = parent[std::size_t(node)])
        ++depth;
      lengths[s] = depth;
      deepest = (std::max)(deepest, depth);
    }
    if (deepest <= max_length)
      return lengths;
    for (auto& f : frequencies)
      if (f > 0)
        f = f / 2 + 1;
  }
}

/// Canonical codes from code lengths (RFC 1951, 3.2.2).
inline std::vector<std::uint32_t> canonical_codes(const std::vector<int>& lengths)
{
  const int max_length = lengths.empty() ? 0 : *std::max_element(lengths.begin(), lengths.end());
  std::vector<std::uint32_t> count(std::size_t(max_length) + 2, 0), next(std::size_t(max_length) + 2, 0);
  for (int l : lengths)
    if (l > 0)
      ++count[std::size_t(l)];
  std::uint32_t code = 0;
  for (int bits = 1; bits <= max_length; ++bits) {
    code = (code + count[std::size_t(bits) - 1]) << 1;
    next[std::size_t(bits)] = code;
  }
  std::vector<std::uint32_t> codes(lengths.size(), 0);
  for (std::size_t s = 0; s < lengths.size(); ++s)
    if (lengths[s] > 0)
      codes[s] = next[std::size_t(lengths[s])]++;
  return codes;
}

struct Huffman_code
{
  std::vector<int> lengths;
  std::vector<std::uint32_t> codes;

  void write(Bit_writer& out, std::size_t symbol) const { out.write_code(codes[symbol], lengths[symbol]); }
};

inline Huffman_code make_huffman_code(const std::vector<std::uint64_t>& frequencies, int max_length)
{
  Huffman_code code;
  code.lengths = huffman_code_lengths(frequencies, max_length);
  code.codes = canonical_codes(code.lengths);
  return code;
}

// ------------------------------------------------------------------ dynamic blocks

/// A run-length encoded code-length sequence: symbols 0..18 of the code-length alphabet with
/// the value of their extra bits (16: repeat previous 3-6 times, 17: 3-10 zeros, 18: 11-138 zeros).
struct Code_length_item
{
  int symbol;
  int extra;
};

inline std::vector<Code_length_item> run_length_encode(const std::vector<int>& lengths)
{
  std::vector<Code_length_item> items;
  std::size_t i = 0;
  while (i < lengths.size()) {
    const int value = lengths[i];
    std::size_t run = 1;
    while (i + run < lengths.size() && lengths[i + run] == value)
      ++run;
    std::size_t left = run;
    if (value == 0) {
      while (left >= 11) {
        const std::size_t take = (std::min)(left, std::size_t(138));
        items.push_back({18, int(take - 11)});
        left -= take;
      }
      if (left >= 3) {
        items.push_back({17, int(left - 3)});
        left = 0;
      }
    } else {
      items.push_back({value, 0});
      --left;
      while (left >= 3) {
        const std::size_t take = (std::min)(left, std::size_t(6));
        items.push_back({16, int(take - 3)});
        left -= take;
      }
    }
    for (; left > 0; --left)
      items.push_back({value, 0});
    i += run;
  }
  return items;
}

inline void write_dynamic_block(Bit_writer& out, const std::vector<Lz_token>& tokens,
                                std::size_t begin, std::size_t end, bool last)
{
  std::vector<std::uint64_t> literal_frequencies(literal_length_symbols, 0);
  std::vector<std::uint64_t> distance_frequencies(distance_symbols, 0);
  for (std::size_t t = begin; t < end; ++t) {
    const Lz_token& token = tokens[t];
    if (token.distance == 0) {
      ++literal_frequencies[token.length_or_literal];
    } else {
      ++literal_frequencies[257 + std::size_t(bucket_of(token.length_or_literal, length_bases()))];
      ++distance_frequencies[std::size_t(bucket_of(token.distance, distance_bases()))];
    }
  }
  literal_frequencies[end_of_block] = 1;
  const Huffman_code literal_code = make_huffman_code(literal_frequencies, 15);
  const Huffman_code distance_code = make_huffman_code(distance_frequencies, 15);

  // HLIT and HDIST: trailing unused symbols need not be sent.
  std::size_t literal_count = literal_length_symbols;
  while (literal_count > 257 && literal_code.lengths[literal_count - 1] == 0)
    --literal_count;
  std::size_t distance_count = distance_symbols;
  while (distance_count > 1 && distance_code.lengths[distance_count - 1] == 0)
    --distance_count;

  std::vector<int> all_lengths(literal_code.lengths.begin(),
                               literal_code.lengths.begin() + std::ptrdiff_t(literal_count));
  all_lengths.insert(all_lengths.end(), distance_code.lengths.begin(),
                     distance_code.lengths.begin() + std::ptrdiff_t(distance_count));
  const auto items = run_length_encode(all_lengths);
  std::vector<std::uint64_t> length_frequencies(code_length_symbols, 0);
  for (const auto& item : items)
    ++length_frequencies[std::size_t(item.symbol)];
  const Huffman_code length_code = make_huffman_code(length_frequencies, 7);

  static const std::array<int, code_length_symbols> order = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                             11, 4,  12, 3, 13, 2, 14, 1, 15};
  std::size_t length_code_count = code_length_symbols;
  while (length_code_count > 4 && length_code.lengths[std::size_t(order[length_code_count - 1])] == 0)
    --length_code_count;

  out.write_bits(last ? 1 : 0, 1);
  out.write_bits(2, 2); // BTYPE 10: dynamic Huffman codes
  out.write_bits(std::uint32_t(literal_count - 257), 5);
  out.write_bits(std::uint32_t(distance_count - 1), 5);
  out.write_bits(std::uint32_t(length_code_count - 4), 4);
  for (std::size_t k = 0; k < length_code_count; ++k)
    out.write_bits(std::uint32_t(length_code.lengths[std::size_t(order[k])]), 3);
  static const std::array<int, 3> repeat_extra_bits = {2, 3, 7};
  for (const auto& item : items) {
    length_code.write(out, std::size_t(item.symbol));
    if (item.symbol >= 16)
      out.write_bits(std::uint32_t(item.extra), repeat_extra_bits[std::size_t(item.symbol - 16)]);
  }

  for (std::size_t t = begin; t < end; ++t) {
    const Lz_token& token = tokens[t];
    if (token.distance == 0) {
      literal_code.write(out, token.length_or_literal);
      continue;
    }
    const int length_bucket = bucket_of(token.length_or_literal, length_bases());
    literal_code.write(out, 257 + std::size_t(length_bucket));
    out.write_bits(std::uint32_t(token.length_or_literal - length_bases()[std::size_t(length_bucket)]),
                   length_extra_bits()[std::size_t(length_bucket)]);
    const int distance_bucket = bucket_of(token.distance, distance_bases());
    distance_code.write(out, std::size_t(distance_bucket));
    out.write_bits(std::uint32_t(token.distance - distance_bases()[std::size_t(distance_bucket)]),
                   distance_extra_bits()[std::size_t(distance_bucket)]);
  }
  literal_code.write(out, end_of_block);
}

inline void deflate_compressed(const std::vector<std::uint8_t>& data, std::vector<std::uint8_t>& out)
{
  // Blocks of bounded size let the codes adapt to changing statistics along the image.
  constexpr std::size_t tokens_per_block = 1 << 16;
  const auto tokens = lz77_tokens(data);
  Bit_writer bits(out);
  if (tokens.empty()) {
    write_dynamic_block(bits, tokens, 0, 0, true);
  } else {
    for (std::size_t begin = 0; begin < tokens.size(); begin += tokens_per_block) {
      const std::size_t end = (std::min)(tokens.size(), begin + tokens_per_block);
      write_dynamic_block(bits, tokens, begin, end, end == tokens.size());
    }
  }
  bits.align_to_byte();
}

inline void deflate_stored(const std::vector<std::uint8_t>& data, std::vector<std::uint8_t>& out)
{
  constexpr std::size_t max_stored = 65535;
  std::size_t begin = 0;
  do {
    const std::size_t length = (std::min)(max_stored, data.size() - begin);
    const bool last = begin + length == data.size();
    out.push_back(last ? 1 : 0); // BFINAL, BTYPE 00, then padding to the byte boundary
    out.push_back(std::uint8_t(length & 0xFF));
    out.push_back(std::uint8_t(length >> 8));
    out.push_back(std::uint8_t(~length & 0xFF));
    out.push_back(std::uint8_t((~length >> 8) & 0xFF));
    out.insert(out.end(), data.begin() + std::ptrdiff_t(begin),
               data.begin() + std::ptrdiff_t(begin + length));
    begin += length;
  } while (begin < data.size());
}

/// A complete zlib stream (header, deflate data, Adler-32) holding `data`.
inline std::vector<std::uint8_t> zlib_stream(const std::vector<std::uint8_t>& data, bool compress)
{
  // CMF 0x78: deflate with a 32 KiB window; FLG chosen so that (CMF*256 + FLG) % 31 == 0.
  std::vector<std::uint8_t> out = {0x78, std::uint8_t(compress ? 0xDA : 0x01)};
  if (compress)
    deflate_compressed(data, out);
  else
    deflate_stored(data, out);
  const std::uint32_t checksum = adler32(data);
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(std::uint8_t((checksum >> shift) & 0xFF));
  return out;
}

} // namespace render
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_DEFLATE_H
