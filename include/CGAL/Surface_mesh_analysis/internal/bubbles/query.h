// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_QUERY_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_QUERY_H

// The query language of the thesis, Section 2.5 and Figure 2.17: a vector of per-scale label
// sets with wild cards, its scales combined by AND or OR ("the use of AND, OR operators among the
// scales is specified before the label vector"; "(T M)" is T or M at that scale), and, as the
// thesis's "combine them" asks, such vectors combined by AND / OR with parentheses.
//
//   query       = disjunction ;
//   disjunction = conjunction , { "OR" , conjunction } ;
//   conjunction = primary , { "AND" , primary } ;
//   primary     = vector | "(" , query , ")" ;
//   vector      = ( "AND" | "OR" ) , "[" , entry , { "," , entry } , "]" ;
//   entry       = "*" | label | "(" , label , { [ "," ] , label } , ")" ;
//   label       = one of T P M D B L W J F S H, or "." (no curve) ;
//
// Blanks are allowed between tokens; keywords and labels are case-insensitive. A '*' is no
// constraint: a vector is the AND (or OR) of its other entries, and matches every vertex when all
// its entries are '*'. Parentheses nest at most `max_query_depth` deep, so that parsing (the only
// recursion) cannot exhaust the stack; evaluation is a loop over the nodes.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace bubbles {

/// The deepest nesting of parentheses around sub-queries that the parser accepts.
constexpr std::size_t max_query_depth = 64;

enum class Query_node_kind { scale_vector, all_of, any_of };

// One node of a parsed query. Operands come before the nodes that use them (post-order), so
// the last node is the whole query and one forward loop evaluates it.
struct Parsed_node
{
  Query_node_kind kind = Query_node_kind::scale_vector;
  bool all_scales = true;                  // scale_vector: AND (true) or OR (false) over scales
  std::vector<std::vector<int>> allowed;   // scale_vector: per scale, label codes; empty = '*'
  std::vector<std::size_t> operands;       // all_of / any_of: indices of earlier nodes
};

struct Parsed_query
{
  std::vector<Parsed_node> nodes;
};

class Query_parser
{
public:
  Query_parser(const std::string& text, std::size_t scales) : s_(text), scales_(scales) {}

  Parsed_query parse()
  {
    if (scales_ == 0)
      throw_input_error(Error_kind::bad_parameter,
                        "bubble query: the classification has no scale, so no query vector can match it");
    disjunction(0);
    skip();
    if (!at_end())
      fail(pos_, peek() == ')' ? std::string("')' without a matching '('")
                               : "expected AND, OR or the end of the query, found " + describe(peek()));
    return std::move(q_);
  }

private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const
  {
    throw_input_error(Error_kind::bad_parameter, "bubble query: ", what, " at position ", at, " of \"",
                      excerpt(at), "\"");
  }

  // The text around `at`, printable, at most about 60 characters (the text may be hostile).
  std::string excerpt(std::size_t at) const
  {
    const std::size_t width = 60, before = 25;
    std::size_t first = 0, last = s_.size();
    if (s_.size() > width) {
      first = at > before ? at - before : 0;
      last = std::min(s_.size(), first + width);
    }
    std::string out = first > 0 ? "..." : "";
    for (std::size_t k = first; k < last; ++k)
      out += std::isprint(static_cast<unsigned char>(s_[k])) ? s_[k] : '?';
    return last < s_.size() ? out + "..." : out;
  }

  static std::string describe(char c)
  {
    if (std::isprint(static_cast<unsigned char>(c)))
      return std::string("'") + c + "'";
    char hex[16];
    std::snprintf(hex, sizeof hex, "byte 0x%02X", static_cast<unsigned>(static_cast<unsigned char>(c)));
    return hex;
  }

  bool at_end() const { return pos_ >= s_.size(); }
  char peek() const { return at_end() ? '\0' : s_[pos_]; }
  void skip()
  {
    while (!at_end() && std::isspace(static_cast<unsigned char>(s_[pos_])))
      ++pos_;
  }

  // What is found at the current position, for "expected ..., found ..." messages.
  std::string found() const { return at_end() ? std::string("the end of the query") : describe(peek()); }

  // The maximal run of letters at the current position, upper-cased, without consuming it.
  std::string word() const
  {
    std::string w;
    for (std::size_t k = pos_; k < s_.size() && std::isalpha(static_cast<unsigned char>(s_[k])); ++k)
      w += char(std::toupper(static_cast<unsigned char>(s_[k])));
    return w;
  }

  // Consumes the keyword `kw` (upper case) if it is the next word.
  bool accept_keyword(const char* kw)
  {
    skip();
    const std::string w = word();
    if (w != kw)
      return false;
    pos_ += w.size();
    return true;
  }

  std::size_t add(Parsed_node node)
  {
    q_.nodes.push_back(std::move(node));
    return q_.nodes.size() - 1;
  }

  // One node for `terms` combined by `kind` (the term itself when there is one).
  std::size_t combine(Query_node_kind kind, std::vector<std::size_t> terms)
  {
    if (terms.size() == 1)
      return terms.front();
    Parsed_node node;
    node.kind = kind;
    node.operands = std::move(terms);
    return add(std::move(node));
  }

  // OR binds more loosely than AND, as in Boolean algebra and SQL.
  std::size_t disjunction(std::size_t depth)
  {
    std::vector<std::size_t> terms{conjunction(depth)};
    while (accept_keyword("OR"))
      terms.push_back(conjunction(depth));
    return combine(Query_node_kind::any_of, std::move(terms));
  }

  std::size_t conjunction(std::size_t depth)
  {
    std::vector<std::size_t> terms{primary(depth)};
    while (accept_keyword("AND"))
      terms.push_back(primary(depth));
    return combine(Query_node_kind::all_of, std::move(terms));
  }

  std::size_t primary(std::size_t depth)
  {
    skip();
    if (peek() != '(')
      return vector();
    const std::size_t open = pos_;
    if (depth == max_query_depth)
      fail(open, "more than " + std::to_string(max_query_depth) + " nested parentheses");
    ++pos_;
    const std::size_t node = disjunction(depth + 1);
    skip();
    if (peek() != ')')
      fail(pos_, "expected AND, OR or ')' closing the '(' at position " + std::to_string(open) + ", found " +
                     found());
    ++pos_;
    return node;
  }

  std::size_t vector()
  {
    skip();
    const std::size_t kw = pos_;
    const std::string w = word();
    Parsed_node node;
    if (w == "AND" || w == "OR")
      node.all_scales = (w == "AND");
    else if (!w.empty())
      fail(kw, "unknown keyword '" + s_.substr(kw, w.size()) + "': expected AND or OR before a '[' vector");
    else if (peek() == '[')
      fail(kw, "expected AND or OR before '[' (how the scales of the vector combine)");
    else
      fail(kw, "expected a vector (AND [...] or OR [...]) or '(', found " + found());
    pos_ += w.size();
    skip();
    if (peek() != '[')
      fail(pos_, "expected '[' after " + w + ", found " + found());
    ++pos_;
    entries(node);
    return add(std::move(node));
  }

  // The entries of a vector up to its ']': exactly one per scale.
  void entries(Parsed_node& node)
  {
    const std::string scales = std::to_string(scales_) + (scales_ == 1 ? " scale" : " scales");
    for (;;) {
      node.allowed.push_back(entry());
      skip();
      if (peek() == ',') {
        if (node.allowed.size() == scales_)
          fail(pos_, "too many entries: the classification has " + scales + " (one entry per radius)");
        ++pos_;
        continue;
      }
      if (peek() == ']') {
        if (node.allowed.size() < scales_)
          fail(pos_, "too few entries (" + std::to_string(node.allowed.size()) +
                         "): the classification has " + scales + " (one entry per radius)");
        ++pos_;
        return;
      }
      fail(pos_, "expected ',' or ']', found " + found() +
                     (std::isalpha(static_cast<unsigned char>(peek()))
                          ? " (several labels at one scale go between parentheses, as in (T M))"
                          : ""));
    }
  }

  std::vector<int> entry()
  {
    skip();
    if (peek() == '*') {
      ++pos_;
      return {};
    }
    if (peek() != '(')
      return {label("'*', a label or '('")};
    ++pos_;
    std::vector<int> set{label("a label")};
    for (;;) {
      skip();
      if (peek() == ')') {
        ++pos_;
        return set;
      }
      if (peek() == ',')
        ++pos_;
      set.push_back(label("a label or ')'"));
    }
  }

  int label(const char* expected)
  {
    static const std::string letters = "TPMDBLWJFSH.";
    skip();
    const char c = char(std::toupper(static_cast<unsigned char>(peek())));
    const std::size_t k = at_end() ? std::string::npos : letters.find(c);
    if (k == std::string::npos) {
      if (std::isalpha(static_cast<unsigned char>(c)))
        fail(pos_, std::string("unknown label '") + peek() + "' (labels: T P M D B L W J F S H .)");
      fail(pos_, std::string("expected ") + expected + " (labels: T P M D B L W J F S H .), found " + found());
    }
    ++pos_;
    return int(k);
  }

  const std::string& s_;
  std::size_t scales_;
  std::size_t pos_ = 0;
  Parsed_query q_;
};

// Throws unless `query` (a `Bubble_query`, possibly built by hand) can be evaluated on a
// classification with `scales` scales: at least one node, one entry per scale in every vector,
// and every operator node with operands that come before it (no cycle, hence a forward loop).
template <class Query>
void check_query(const Query& query, std::size_t scales, const char* caller)
{
  if (query.nodes.empty())
    throw_input_error(Error_kind::bad_parameter, caller, ": the query has no node");
  for (std::size_t k = 0; k < query.nodes.size(); ++k) {
    const auto& node = query.nodes[k];
    if (node.kind == Query::Node_kind::scale_vector) {
      if (node.allowed.size() != scales)
        throw_input_error(Error_kind::bad_parameter, caller, ": query node ", k, " has ", node.allowed.size(),
                          " entries, the classification ", scales, " scales");
      continue;
    }
    if (node.operands.empty())
      throw_input_error(Error_kind::bad_parameter, caller, ": query node ", k, " combines no operand");
    for (std::size_t j : node.operands)
      if (j >= k)
        throw_input_error(Error_kind::bad_parameter, caller, ": query node ", k, " uses node ", j,
                          ", which does not come before it");
  }
}

// Whether the labels `label_at(i)` (scale i) match `query`, already checked; `value` is scratch
// space (one flag per node), reused across calls.
template <class Query, class LabelAt>
bool evaluate_query(const Query& query, const LabelAt& label_at, std::vector<char>& value)
{
  using Kind = typename Query::Node_kind;
  value.assign(query.nodes.size(), 0);
  for (std::size_t k = 0; k < query.nodes.size(); ++k) {
    const auto& node = query.nodes[k];
    bool result;
    if (node.kind == Kind::scale_vector) {
      // '*' is no constraint; a vector of '*' only is true whatever the operator.
      bool constrained = false, all = true, any = false;
      for (std::size_t i = 0; i < node.allowed.size(); ++i) {
        if (node.allowed[i].empty())
          continue;
        constrained = true;
        bool ok = false;
        for (const auto& a : node.allowed[i])
          ok = ok || (a == label_at(i));
        all = all && ok;
        any = any || ok;
      }
      result = !constrained || (node.all_scales ? all : any);
    } else {
      const bool conjunction = (node.kind == Kind::all_of);
      result = conjunction;
      for (std::size_t j : node.operands)
        result = conjunction ? (result && value[j]) : (result || value[j]);
    }
    value[k] = result;
  }
  return value.back() != 0;
}

} // namespace bubbles
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_QUERY_H
