// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_INTERNAL_FILE_CHECKS_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_INTERNAL_FILE_CHECKS_H

// Checks of a mesh file's bytes that CGAL's readers do not make, or make with a message that
// does not say what is wrong. CGAL's OFF and PLY readers reserve what a file's header announces,
// and resize a polygon to the vertex count its face record announces, before reading them: a
// 200-byte file announcing 4e9 faces or a face of 4e9 vertices makes them allocate gigabytes
// (or loop for minutes). Every count is checked here against the bytes that remain in the file
// first, so that what is then allocated is bounded by a small multiple of the file's size.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <locale>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {
namespace internal {

/// Removes the comment ('#' to the end) of `line`; true when something else than blanks is left.
inline bool strip_comment(std::string& line)
{
  const auto hash = line.find('#');
  if (hash != std::string::npos)
    line.erase(hash);
  return line.find_first_not_of(" \t\r\f\v") != std::string::npos;
}

/// Walks the bytes of a file kept in memory: tokens, lines, and the bytes that remain.
class Byte_cursor
{
public:
  explicit Byte_cursor(const std::string& bytes) : s_(bytes) {}

  std::size_t remaining() const { return s_.size() - pos_; }
  bool at_end() const { return pos_ >= s_.size(); }
  std::size_t position() const { return pos_; }
  void skip(std::size_t n) { pos_ += (std::min)(n, remaining()); }
  const char* data() const { return s_.data() + pos_; }

  /// The next whitespace-separated token; a '#' starts a comment to the end of its line when
  /// `comments` is set. Empty at the end of the file.
  std::string token(bool comments)
  {
    for (;;) {
      while (!at_end() && is_blank(s_[pos_]))
        ++pos_;
      if (comments && !at_end() && s_[pos_] == '#')
        skip_line();
      else
        break;
    }
    const std::size_t start = word_start_ = pos_;
    while (!at_end() && !is_blank(s_[pos_]) && !(comments && s_[pos_] == '#'))
      ++pos_;
    return s_.substr(start, pos_ - start);
  }

  /// The first word of an OFF file as CGAL's header reader takes it: after blanks and comment
  /// lines, the bytes up to the next blank, a '#' among them included (CGAL's reader reads the
  /// keyword as a run of letters and digits and swallows the byte after it, so that a '#' right
  /// after the keyword starts no comment).
  std::string first_word()
  {
    token(true); // nothing but blanks and comments before the word: an empty token
    pos_ = word_start_;
    const std::size_t start = pos_;
    while (!at_end() && !is_blank(s_[pos_]))
      ++pos_;
    return s_.substr(start, pos_ - start);
  }

  /// The rest of the current line, without its end; the cursor moves past the line's end.
  std::string line()
  {
    const std::size_t start = pos_;
    while (!at_end() && s_[pos_] != '\n')
      ++pos_;
    std::string text = s_.substr(start, pos_ - start);
    if (!at_end())
      ++pos_;
    return text;
  }

  void skip_line()
  {
    const void* end = std::memchr(s_.data() + pos_, '\n', remaining());
    pos_ = end ? std::size_t(static_cast<const char*>(end) - s_.data()) + 1 : s_.size();
  }

  /// The next line that has something other than blanks and a comment, or false at the end.
  bool next_meaningful_line(std::string& text)
  {
    while (!at_end()) {
      text = line();
      if (strip_comment(text))
        return true;
    }
    return false;
  }

  Byte_cursor(const Byte_cursor&) = default;
  /// Takes the position of a copy of this cursor (over the same bytes).
  Byte_cursor& operator=(const Byte_cursor& other)
  {
    pos_ = other.pos_;
    word_start_ = other.word_start_;
    return *this;
  }

private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

  const std::string& s_;
  std::size_t pos_ = 0;
  std::size_t word_start_ = 0; // where the last token() started
};

/// `text` as a count: a non-negative integer that fits 64 bits; false otherwise.
inline bool parse_count(std::string_view text, std::uint64_t& count)
{
  if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string_view::npos)
    return false;
  count = 0;
  for (char c : text)
    count = count * 10 + std::uint64_t(c - '0');
  return true;
}

/// The blank-separated tokens of `line` (views into it).
inline void split_tokens(const std::string& line, std::vector<std::string_view>& tokens)
{
  tokens.clear();
  const std::string_view text(line);
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
      ++i;
    const std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])))
      ++i;
    if (i > start)
      tokens.push_back(text.substr(start, i - start));
  }
}

/// "needs at least X bytes but the file has only Y after the header", as a reason.
inline std::string too_few_bytes(const std::string& what, long double needed, std::size_t available)
{
  std::ostringstream reason;
  reason.precision(3);
  reason << what << ", which needs at least " << needed << " bytes, but only " << available
         << " remain in the file (truncated, or the count is wrong)";
  return reason.str();
}

/// A list of an ASCII file announces `count` items, and `tokens_after` tokens follow the count on
/// its line: the line must hold them, or (for a record spread over several lines) the rest of
/// the file must have room for them.
inline std::string ascii_list_problem(const std::string& element, std::uint64_t index,
                                      std::uint64_t count, std::size_t tokens_after,
                                      std::size_t remaining_bytes)
{
  if (count <= tokens_after || (long double)(count) * 2 <= (long double)(remaining_bytes) + 1)
    return std::string();
  return too_few_bytes(element + " " + std::to_string(index) + " announces " + std::to_string(count) +
                           " vertex indices",
                       (long double)(count) * 2 - 1, remaining_bytes);
}

/// Why an ASCII OFF file whose counts need more bytes than it has is short, said as the lines it
/// has ("it announces 3 vertices but ends after 2"); `otherwise` when its lines are all there
/// (they are then shorter than numbers can be, and the file malformed). Reads at most the file.
inline std::string off_truncation(Byte_cursor& in, std::uint64_t vertices, std::uint64_t faces,
                                  const std::string& otherwise)
{
  std::string line;
  std::uint64_t found = 0;
  while (found < vertices && in.next_meaningful_line(line))
    ++found;
  if (found < vertices)
    return "the file is truncated: it announces " + std::to_string(vertices) + " vertices but ends after " +
           std::to_string(found);
  found = 0;
  while (found < faces && in.next_meaningful_line(line))
    ++found;
  if (found < faces)
    return "the file is truncated: it announces " + std::to_string(faces) + " faces but ends after " +
           std::to_string(found);
  return otherwise;
}

/// The flags of an OFF keyword, as CGAL's header reader parses them: [ST][C][N][4][n]OFF.
struct Off_keyword
{
  bool valid = false, textures = false, colors = false, normals = false, homogeneous = false,
       dimensional = false;
  std::string text;
};

inline Off_keyword parse_off_keyword(const std::string& text)
{
  Off_keyword k;
  k.text = text;
  std::size_t j = 0;
  auto flag = [&](const char* letters) {
    const std::size_t n = std::strlen(letters);
    if (text.compare(j, n, letters) != 0)
      return false;
    j += n;
    return true;
  };
  k.textures = flag("ST");
  k.colors = flag("C");
  k.normals = flag("N");
  k.homogeneous = flag("4");
  k.dimensional = flag("n");
  k.valid = text.compare(j, std::string::npos, "OFF") == 0;
  return k;
}

/// The first control byte (other than blanks and line ends) of `bytes` after `from`, or npos.
inline std::size_t first_control_byte(const std::string& bytes, std::size_t from)
{
  for (std::size_t i = from; i < bytes.size(); ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if ((c < 32 && !std::isspace(c)) || c == 127)
      return i;
  }
  return std::string::npos;
}

/// Each element of a binary OFF file (keyword OFF only) checked against the bytes that remain:
/// 3 floats per vertex, then per face a count, its indices, a colour count and its colours.
inline std::string binary_off_problem(Byte_cursor& in)
{
  auto be32 = [&]() {
    const auto* b = reinterpret_cast<const unsigned char*>(in.data());
    const std::uint32_t value =
        (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | b[3];
    in.skip(4);
    return value;
  };
  if (in.remaining() < 12)
    return "the binary OFF file ends inside its counts";
  const std::uint64_t vertices = be32(), faces = be32(), edges = be32();
  if (edges >= (std::uint64_t(1) << 30)) // CGAL's reader doubles it in an int (File_header_OFF)
    return "the binary OFF header's edge count " + std::to_string(edges) +
           " is not an integer from 0 to 2^30 - 1 (a negative count reads as one above 2^31)";
  const long double needed = 12.0L * vertices + 8.0L * faces;
  if (needed > in.remaining())
    return too_few_bytes("the binary OFF header announces " + std::to_string(vertices) + " vertices and " +
                             std::to_string(faces) + " faces",
                         needed, in.remaining());
  in.skip(std::size_t(vertices) * 12);
  for (std::uint64_t f = 0; f < faces; ++f)
    for (const char* what : {" vertex indices", " colour values"}) {
      if (in.remaining() < 4)
        return "the binary OFF file is truncated inside face " + std::to_string(f);
      const std::uint64_t count = be32();
      if (4.0L * count > in.remaining())
        return too_few_bytes("face " + std::to_string(f) + " announces " + std::to_string(count) + what,
                             4.0L * count, in.remaining());
      in.skip(std::size_t(count) * 4);
    }
  return std::string();
}

/// A vertex line of `tokens` numbers checked against what the keyword says it holds: its
/// coordinates (and normal, texture coordinates), and for C, 1, 3 or 4 colour values (CGAL's
/// reader overruns its buffer otherwise).
inline std::string off_vertex_problem(const Off_keyword& k, std::uint64_t v, std::size_t tokens)
{
  const std::size_t base = (k.homogeneous ? 4 : 3) + (k.normals ? 3 : 0) + (k.textures ? 2 : 0);
  const std::size_t colors = tokens >= base ? tokens - base : 0;
  if (tokens >= base && (!k.colors || colors == 1 || colors == 3 || colors == 4))
    return std::string();
  return "vertex " + std::to_string(v) + " has " + std::to_string(tokens) + " numbers on its line; a " + k.text +
         " vertex needs " + std::to_string(base) + (k.colors ? " and 1, 3 or 4 colour values" : "") +
         " (one vertex per line)";
}

/// Reads each token as one number with the stream operator, as CGAL's OFF scanner reads the
/// numbers of a line; returns the index of the first token that is not exactly one number (`3-3`
/// is two numbers to CGAL), or npos. CGAL indexes colours and texture coordinates by the count.
inline std::size_t read_whole_numbers(const std::vector<std::string_view>& tokens, std::vector<double>& values)
{
  values.clear();
  for (std::size_t t = 0; t < tokens.size(); ++t) {
    std::istringstream in{std::string(tokens[t])};
    in.imbue(std::locale::classic());
    double value = 0;
    if (!(in >> value) || in.peek() != std::istringstream::traits_type::eof())
      return t;
    values.push_back(value);
  }
  return std::string::npos;
}

/// `value` as a person writes it ("256", "0.5"), not std::to_string's "256.000000".
inline std::string shown_number(double value)
{
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << value;
  return out.str();
}

/// Colour values CGAL's OFF reader converts to bytes without overflow: one value is an index
/// into its colour map (read as an int, negative ones past the map's start); three or four are
/// integers in [0, 255], or fractions in [0, 1] (multiplied by 255) when one is not an integer.
inline std::string off_color_problem(const std::string& where, const std::vector<double>& color)
{
  if (color.empty())
    return std::string();
  if (color.size() == 1)
    return color[0] >= 0 && color[0] < 2147483648.0
               ? std::string()
               : where + "'s colour index " + shown_number(color[0]) + " is not in [0, 2^31)";
  if (color.size() < 3)
    return std::string(); // a count CGAL does not read as a colour: off_vertex_problem() says so
  const bool integers = std::all_of(color.begin(), color.begin() + 3, [](double c) { return std::floor(c) == c; });
  for (std::size_t c = 0; c < 3; ++c)
    if (!(color[c] >= 0 && color[c] <= (integers ? 255.0 : 1.0)))
      return where + "'s colour value " + shown_number(color[c]) +
             (integers ? " is not an integer from 0 to 255" : " is not a fraction from 0 to 1");
  return std::string();
}

/// A vertex line of a file with colours or texture coordinates whose token `bad` is not a number
/// the stream operator reads (CGAL's reader would then index its colour past the numbers read).
inline std::string off_vertex_token_problem(std::uint64_t v, std::string_view bad, Error_kind& kind)
{
  std::string lower(bad);
  for (char& c : lower)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  const bool non_finite = lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos;
  if (non_finite)
    kind = Error_kind::non_finite_coordinates;
  return "vertex " + std::to_string(v) + " has '" + std::string(bad) + "' on its line, " +
         (non_finite ? "a non-finite number" : "which is not a number");
}

/// The colour values of a face line, as CGAL's scanner converts them (File_scanner_OFF::scan_color,
/// as for a vertex): each token must be a number the stream operator reads whole, and the values
/// must pass off_color_problem() (a fraction among them makes all three fractions).
inline std::string off_face_color_problem(const std::string& where, const std::vector<std::string_view>& tokens)
{
  std::vector<double> values;
  if (const std::size_t bad = read_whole_numbers(tokens, values); bad != std::string::npos)
    return where + "'s colour value '" + std::string(tokens[bad]) + "' is not a number";
  return off_color_problem(where, values);
}

/// A face line: a vertex count, that many indices of existing vertices, and 0, 1, 3 or 4
/// colour values (one face per line, as CGAL's reader then reads its colour to the line's end).
///
/// CGAL's scanner (File_scanner_OFF::scan_facet) of a file with colours (keyword C) reads the
/// colours of every face once one face has some: `colored_faces` says whether one had, and a face
/// without colours after it is refused (its colour would be read past the numbers of its line).
inline std::string off_face_problem(const std::vector<std::string_view>& tokens, std::uint64_t f,
                                    std::uint64_t vertices, std::size_t remaining_bytes, bool& colored_faces)
{
  std::uint64_t count = 0;
  const std::string where = "face " + std::to_string(f);
  if (tokens.empty() || !parse_count(tokens[0], count))
    return where + " does not start with a non-negative integer vertex count";
  const std::string list = ascii_list_problem("face", f, count, tokens.size() - 1, remaining_bytes);
  if (!list.empty())
    return list;
  if (count > tokens.size() - 1)
    return where + " announces " + std::to_string(count) + " vertices but its line has " +
           std::to_string(tokens.size() - 1) + " values (one face per line)";
  for (std::size_t i = 1; i <= count; ++i) {
    std::uint64_t index = 0;
    if (!parse_count(tokens[i], index) || index >= vertices)
      return "invalid polygon: " + where + " refers to vertex " + std::string(tokens[i]) + " but there are only " +
             std::to_string(vertices) + " vertices, numbered from 0";
  }
  const std::size_t colors = tokens.size() - 1 - std::size_t(count);
  if (colors == 2 || colors > 4)
    return where + " has " + std::to_string(colors) + " values after its indices; a colour has 1, 3 or 4";
  if (colors == 0 && colored_faces)
    return where + " has no colour, but an earlier face has one: in a file with colours, either every face "
           "has a colour or none";
  colored_faces = colored_faces || colors > 0;
  return off_face_color_problem(where, std::vector<std::string_view>(tokens.begin() + 1 + long(count), tokens.end()));
}

/// An OFF header line without an edge count: CGAL's reader then reads the next word of the file
/// (`in >> int`, blanks and line ends skipped, comments not) as the edge count and doubles it, and
/// its scanner goes on from the byte after that number. Moves `in` as CGAL's reader does when
/// the word is a count, and refuses a number that is not one from 0 to 2^30 - 1 (an int overflow
/// when doubled, a negative count, or a number whose fraction CGAL would read as a vertex). A
/// word that is no number is left: CGAL's reader fails on it.
inline std::string off_missing_edge_count_problem(Byte_cursor& in)
{
  Byte_cursor ahead = in;
  const std::string word = ahead.token(false);
  const std::size_t sign = (!word.empty() && (word[0] == '-' || word[0] == '+')) ? 1 : 0;
  if (word.size() <= sign || !std::isdigit(static_cast<unsigned char>(word[sign])))
    return std::string();
  std::uint64_t edges = 0;
  if (sign == 0 && parse_count(word, edges) && edges < (std::uint64_t(1) << 30)) {
    in = ahead;
    return std::string();
  }
  return "the OFF header has no edge count after its vertex and face counts, so CGAL's reader takes the next "
         "number, '" + word + "', as the edge count, which is not an integer from 0 to 2^30 - 1; write the edge "
         "count (0 will do) on the header line";
}

/// The first problem of the counts of the ASCII or binary OFF file in `bytes`, or "" (`kind` is
/// set to `invalid_polygon` for a face that is not a polygon of the file's vertices). The header
/// is read as CGAL reads it; the body must have one vertex or face per line. Anything this
/// reading does not understand is left to CGAL's reader and its diagnosis.
inline std::string off_count_problem(const std::string& bytes, Error_kind& kind)
{
  Byte_cursor in(bytes);
  std::string first = in.first_word();
  std::size_t alnum = 0; // CGAL's keyword is the run of letters and digits
  while (alnum < first.size() && std::isalnum(static_cast<unsigned char>(first[alnum])))
    ++alnum;
  const Off_keyword k = parse_off_keyword(first.substr(0, alnum));
  if (!k.valid)
    return first.find("OFF") == std::string::npos && first.find("SKEL") == std::string::npos
               ? std::string() // not an OFF header: diagnose_off() says so
               : "unknown OFF keyword '" + first + "' (known: [ST][C][N][4][n]OFF)";
  if (alnum != first.size())
    return "the OFF keyword '" + first.substr(0, alnum) + "' is followed by '" + first.substr(alnum) + "'";
  if (k.textures && !k.colors) // File_scanner_OFF::scan_texture indexes with its colour count
    return "files with texture coordinates but no colours (" + k.text + ") are not supported: CGAL's reader "
           "reads their texture coordinates at an undefined position; remove the ST of the keyword and the two "
           "texture coordinates of each vertex";
  std::string next = in.token(true);
  if (next == "BINARY") {
    if (k.text != "OFF")
      return "binary " + k.text + " files (with colours, normals, textures or dimensions) are not supported: "
             "convert the file to ASCII OFF or PLY";
    in.skip_line();
    return binary_off_problem(in);
  }
  if (k.dimensional) {
    if (next != "3")
      return "the " + k.text + " file's dimension is '" + next + "'; only 3 is supported";
    next = in.token(true);
  }
  if (const std::size_t control = first_control_byte(bytes, 0); control != std::string::npos)
    return "the ASCII OFF file has a control byte (" + std::to_string(int(static_cast<unsigned char>(bytes[control]))) +
           ") at byte " + std::to_string(control);
  std::uint64_t vertices = 0, faces = 0, edges = 0;
  std::string face_text = in.token(true);
  if (!parse_count(next, vertices) || !parse_count(face_text, faces))
    return "the vertex and face counts of the OFF header ('" + next + " " + face_text +
           "') are not two non-negative integers";
  // The edge count, ignored by readers but read by CGAL's as an int and doubled (File_header_OFF):
  // from 2^30 on, that is an int overflow.
  std::string rest = in.line();
  if (strip_comment(rest)) {
    std::vector<std::string_view> tokens;
    split_tokens(rest, tokens);
    if (tokens.size() != 1 || !parse_count(tokens[0], edges) || edges >= (std::uint64_t(1) << 30))
      return "the OFF header's edge count '" + rest + "' is not one integer from 0 to 2^30 - 1";
  } else if (const std::string problem = off_missing_edge_count_problem(in); !problem.empty()) {
    return problem;
  }
  if (vertices > (std::uint64_t(1) << 31) || faces > (std::uint64_t(1) << 31))
    return "the OFF header announces " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
           " faces; CGAL's reader counts them with 32-bit integers";
  const long double needed = 6.0L * vertices + 8.0L * faces - 1;
  if (needed > in.remaining())
    return off_truncation(in, vertices, faces,
                          too_few_bytes("the OFF header announces " + std::to_string(vertices) + " vertices and " +
                                            std::to_string(faces) + " faces",
                                        needed, in.remaining()));
  std::string line;
  std::vector<std::string_view> tokens;
  std::vector<double> numbers;
  std::uint64_t v = 0;
  for (; v < vertices && in.next_meaningful_line(line); ++v) {
    split_tokens(line, tokens);
    const std::string problem = off_vertex_problem(k, v, tokens.size());
    if (!problem.empty())
      return problem;
    if (!k.colors && !k.textures)
      continue;
    if (const std::size_t bad = read_whole_numbers(tokens, numbers); bad != std::string::npos)
      return off_vertex_token_problem(v, tokens[bad], kind);
    const long h = k.homogeneous ? 1 : 0, first = 3 + h + (k.normals ? 3 + h : 0);
    const long after = k.textures ? 2 + h : 0; // CGAL's order: point, normal, colour, texture
    if (k.colors && long(numbers.size()) >= first + after)
      if (std::string color = off_color_problem("vertex " + std::to_string(v),
                                                std::vector<double>(numbers.begin() + first, numbers.end() - after));
          !color.empty())
        return color;
  }
  if (v < vertices)
    return "the file ends after " + std::to_string(v) + " of its " + std::to_string(vertices) + " vertices";
  bool colored_faces = false;
  for (std::uint64_t f = 0; f < faces && in.next_meaningful_line(line); ++f) {
    split_tokens(line, tokens);
    const std::string problem = off_face_problem(tokens, f, vertices, in.remaining(), colored_faces);
    colored_faces = colored_faces && k.colors; // CGAL's scanner reads face colours only with keyword C
    if (!problem.empty()) {
      kind = Error_kind::invalid_polygon;
      return problem;
    }
  }
  return std::string();
}

/// One property of a PLY element: the byte size of a scalar, or of a list's count and items.
struct Ply_property
{
  bool list = false;
  std::size_t size = 0, count_size = 0; // item size; count size of a list
};

/// One element of a PLY header.
struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<Ply_property> properties;
};

/// The byte size of a PLY scalar type name, or 0 when the name is not one.
inline std::size_t ply_type_size(const std::string& type)
{
  for (const char* t : {"char", "int8", "uchar", "uint8"})
    if (type == t)
      return 1;
  for (const char* t : {"short", "int16", "ushort", "uint16"})
    if (type == t)
      return 2;
  for (const char* t : {"int", "int32", "uint", "uint32", "float", "float32"})
    if (type == t)
      return 4;
  for (const char* t : {"double", "float64"}) // no int64: CGAL's reader skips such a property
    if (type == t)
      return 8;
  return 0;
}

/// Reads a PLY header into `elements` and `format` (ascii, binary_little_endian,
/// binary_big_endian); false when it is not a header this check understands, with `problem`
/// set when it can say what is wrong.
inline bool read_ply_header(Byte_cursor& in, std::string& format, std::vector<Ply_element>& elements,
                            std::string& problem)
{
  if (in.line().compare(0, 3, "ply") != 0)
    return false;
  // As CGAL's reader (PLY_reader::init): the second line gives the format whatever its first
  // word, and a header that the file's end cuts before 'end_header' is taken as a whole header.
  for (std::size_t number = 2; !in.at_end(); ++number) {
    std::istringstream words(in.line());
    std::string word;
    words >> word;
    if (number == 2) {
      std::string version;
      if (!(words >> format >> version) ||
          (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian"))
        return false; // CGAL's reader refuses it
      continue;
    }
    if (word == "end_header")
      return !format.empty();
    if (word == "format") {
      // not the second line: CGAL's reader ignores it
    } else if (word == "element") {
      Ply_element element;
      std::string count;
      words >> element.name >> count;
      if (!parse_count(count, element.count)) {
        problem = "the PLY header's line 'element " + element.name + " " + count +
                  "' does not give a non-negative integer count";
        return false;
      }
      elements.push_back(element);
    } else if (word == "property" && elements.empty()) {
      problem = "the PLY header has a 'property' line before any 'element' line";
      return false;
    } else if (word == "property") {
      std::string type, count_type, item_type;
      words >> type;
      Ply_property property;
      // A type that is not one of PLY's leaves the size of an instance unknown: CGAL's reader
      // then still loops over the announced instances, reading nothing (2e9 of them take minutes).
      const std::string types = " is not a PLY type (char, uchar, short, ushort, int, uint, float, double, "
                                "int8, uint8, int16, uint16, int32, uint32, float32, float64)";
      if (type == "list") {
        words >> count_type >> item_type;
        property.list = true;
        property.count_size = ply_type_size(count_type);
        property.size = ply_type_size(item_type);
        if (property.count_size == 0 || property.size == 0) {
          problem = "in the PLY header's line 'property list " + count_type + " " + item_type + " ...', '" +
                    (property.count_size == 0 ? count_type : item_type) + "'" + types;
          return false;
        }
      } else if ((property.size = ply_type_size(type)) == 0) {
        problem = "in the PLY header's line 'property " + type + " ...', '" + type + "'" + types;
        return false;
      }
      elements.back().properties.push_back(property);
    }
  }
  problem = "the PLY header has no 'end_header' line (CGAL's reader would take the whole file as its header "
            "and read its elements from nothing)";
  return false;
}

/// The smallest number of bytes one instance of `element` can take (at least 1, so that an
/// element without properties cannot announce an endless loop).
inline std::size_t ply_min_instance_size(const Ply_element& element, bool ascii)
{
  std::size_t size = 0;
  for (const Ply_property& p : element.properties)
    size += ascii ? 2 : (p.list ? p.count_size : p.size);
  return size == 0 ? 1 : size;
}

/// A binary PLY list count of `size` bytes at `data`, in the file's byte order.
inline std::uint64_t ply_binary_count(const char* data, std::size_t size, bool big_endian)
{
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const auto byte = std::uint64_t(static_cast<unsigned char>(data[big_endian ? i : size - 1 - i]));
    value = (value << 8) | byte;
  }
  return value; // a signed count read as unsigned is huge, hence refused below
}

/// Walks the instances of one element, checking each list's count against what remains.
inline std::string ply_element_problem(Byte_cursor& in, const Ply_element& element, bool ascii, bool big_endian)
{
  bool has_list = false;
  std::size_t fixed_size = 0;
  for (const Ply_property& p : element.properties) {
    has_list = has_list || p.list;
    fixed_size += p.size;
  }
  if (!has_list && !ascii) {
    in.skip(std::size_t(element.count) * fixed_size); // the counts were checked against the size
    return std::string();
  }
  std::string line;
  std::vector<std::string_view> tokens;
  for (std::uint64_t i = 0; i < element.count && !in.at_end(); ++i) {
    if (ascii) {
      if (!in.next_meaningful_line(line))
        return std::string();
      if (!has_list)
        continue;
      split_tokens(line, tokens);
      std::size_t used = 0;
      for (const Ply_property& p : element.properties) {
        if (used >= tokens.size())
          break;
        const std::string_view value = tokens[used++];
        std::uint64_t count = 0;
        if (!p.list || !parse_count(value, count))
          continue;
        const std::string problem =
            ascii_list_problem(element.name, i, count, tokens.size() - used, in.remaining());
        if (!problem.empty())
          return problem;
        used += std::size_t((std::min)(count, std::uint64_t(tokens.size() - used)));
      }
      continue;
    }
    for (const Ply_property& p : element.properties) {
      if (!p.list) {
        in.skip(p.size);
        continue;
      }
      if (in.remaining() < p.count_size)
        return std::string();
      const std::uint64_t count = ply_binary_count(in.data(), p.count_size, big_endian);
      in.skip(p.count_size);
      if ((long double)(count) * p.size > in.remaining())
        return too_few_bytes(element.name + " " + std::to_string(i) + " announces " + std::to_string(count) +
                                 " list items",
                             (long double)(count) * p.size, in.remaining());
      in.skip(std::size_t(count) * p.size);
    }
  }
  return std::string();
}

/// The first problem of the counts of the PLY file in `bytes`, or "".
inline std::string ply_count_problem(const std::string& bytes)
{
  Byte_cursor in(bytes);
  std::string format;
  std::vector<Ply_element> elements;
  std::string problem;
  if (!read_ply_header(in, format, elements, problem))
    return problem; // when empty, CGAL's reader finds the problem
  const bool ascii = format == "ascii";
  long double needed = 0;
  std::string announced;
  for (const Ply_element& element : elements) {
    needed += (long double)(element.count) * ply_min_instance_size(element, ascii);
    announced += (announced.empty() ? "" : ", ") + std::to_string(element.count) + " " + element.name;
  }
  if (needed > in.remaining() + 1)
    return too_few_bytes("the PLY header announces " + announced, needed, in.remaining());
  for (const Ply_element& element : elements) {
    const std::string problem = ply_element_problem(in, element, ascii, format == "binary_big_endian");
    if (!problem.empty())
      return problem;
  }
  return std::string();
}

/// Whether `bytes` start with the UTF-8 byte-order mark, which no mesh reader skips.
inline bool has_byte_order_mark(const std::string& bytes)
{
  return bytes.compare(0, 3, "\xEF\xBB\xBF") == 0;
}

/// The problem found before a file in `format` is given to CGAL's reader: a byte-order mark, or
/// for OFF and PLY the first count that the file's size cannot hold or that CGAL's reader would
/// misread; "" when none. `kind` is the problem's kind (`unreadable_file` unless said otherwise).
inline std::string file_problem_before_reading(const std::string& path, const std::string& format,
                                               Error_kind& kind)
{
  kind = Error_kind::unreadable_file;
  std::ifstream file(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (has_byte_order_mark(bytes))
    return "the file starts with a UTF-8 byte-order mark (bytes EF BB BF), which mesh readers do not "
           "accept; remove those three bytes";
  if (format == "off")
    return off_count_problem(bytes, kind);
  if (format == "ply")
    return ply_count_problem(bytes);
  return std::string();
}

/// Whether the mesh file `path` in `format` is text: OFF and OBJ are read as text, a PLY file
/// whose header says "format ascii", an STL file that starts with "solid".
inline bool is_text_mesh_file(const std::string& path, const std::string& format)
{
  if (format == "off" || format == "obj")
    return true;
  std::ifstream file(path, std::ios::binary);
  std::string start(512, '\0');
  file.read(&start[0], std::streamsize(start.size()));
  start.resize(std::size_t(file.gcount()));
  if (format == "stl")
    return start.compare(0, 5, "solid") == 0;
  return format == "ply" && start.find("format ascii") != std::string::npos;
}

/// The line (from 1) of the first token of the text file `path` that spells a non-finite number
/// ("nan", "inf", "infinity" with an optional sign, in any case), or 0 when none does. CGAL's
/// text readers refuse such a token without saying so.
inline std::size_t first_non_finite_token_line(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::string line;
  for (std::size_t number = 1; std::getline(file, line); ++number) {
    std::istringstream words(line);
    std::string word;
    while (words >> word) {
      if (!word.empty() && (word[0] == '-' || word[0] == '+'))
        word.erase(0, 1);
      for (char& c : word)
        c = char(std::tolower(static_cast<unsigned char>(c)));
      if (word == "nan" || word == "inf" || word == "infinity" || word.compare(0, 4, "nan(") == 0)
        return number;
    }
  }
  return 0;
}

} // namespace internal
} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_INTERNAL_FILE_CHECKS_H
