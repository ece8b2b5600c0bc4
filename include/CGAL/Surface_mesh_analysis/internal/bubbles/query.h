// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_QUERY_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_QUERY_H

// The query language of the thesis, Section 2.5 (and Figure 2.17): a vector of per-scale label
// sets with wild cards, combined by AND or OR; "(T M)" is T or M at that scale.
//
//   query   := ("AND" | "OR") "[" entry ("," entry)* "]"
//   entry   := "*" | letter | "(" letter (","? letter)* ")"
//   letter  := one of T P M D B L W J F S H, or "." (no curve)
//
// Blanks are allowed between tokens; keywords and letters are case-insensitive.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <cctype>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace bubbles {

struct Parsed_query
{
  bool all = true;                         // AND (true) or OR (false)
  std::vector<std::vector<int>> allowed;   // per scale: label codes; empty = wild card
};

class Query_parser
{
public:
  Query_parser(const std::string& text, std::size_t scales) : s_(text), scales_(scales) {}

  Parsed_query parse()
  {
    Parsed_query q;
    skip();
    const std::size_t kw = pos_;
    std::string word;
    while (pos_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[pos_])))
      word += char(std::toupper(static_cast<unsigned char>(s_[pos_++])));
    if (word == "AND")
      q.all = true;
    else if (word == "OR")
      q.all = false;
    else
      fail(kw, "expected AND or OR");
    expect('[');
    for (;;) {
      q.allowed.push_back(entry());
      skip();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == ']') {
        ++pos_;
        break;
      }
      fail(pos_, "expected ',' or ']'");
    }
    skip();
    if (pos_ != s_.size())
      fail(pos_, "unexpected text after ']'");
    if (q.allowed.size() != scales_)
      fail(pos_, "the query has " + std::to_string(q.allowed.size()) + " scales, the classification " +
                     std::to_string(scales_));
    return q;
  }

private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const
  {
    throw_input_error(Error_kind::bad_parameter, "bubble query: ", what, " at position ", at,
                      " of \"", s_, "\"");
  }
  void skip()
  {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_])))
      ++pos_;
  }
  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  void expect(char c)
  {
    skip();
    if (peek() != c)
      fail(pos_, std::string("expected '") + c + "'");
    ++pos_;
  }
  int letter()
  {
    skip();
    const char c = char(std::toupper(static_cast<unsigned char>(peek())));
    static const std::string letters = "TPMDBLWJFSH.";
    const std::size_t k = (c == '\0') ? std::string::npos : letters.find(c);
    if (k == std::string::npos)
      fail(pos_, c == '\0' ? std::string("unexpected end")
                           : std::string("unknown label '") + peek() + "' (labels: T P M D B L W J F S H .)");
    ++pos_;
    return int(k);
  }
  std::vector<int> entry()
  {
    skip();
    if (peek() == '*') {
      ++pos_;
      return {};
    }
    if (peek() == '(') {
      ++pos_;
      std::vector<int> set{letter()};
      for (;;) {
        skip();
        if (peek() == ')') {
          ++pos_;
          return set;
        }
        if (peek() == ',')
          ++pos_;
        set.push_back(letter());
      }
    }
    return {letter()};
  }

  const std::string& s_;
  std::size_t scales_;
  std::size_t pos_ = 0;
};

} // namespace bubbles
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_QUERY_H
