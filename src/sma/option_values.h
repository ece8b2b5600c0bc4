// Numeric options, parsed one way by every command: integers as signed values (so that "-1" is
// refused as -1, not echoed as 2^64 - 1) checked against bounds the help text documents, before
// any work; lists of numbers strictly (no empty item, no hexadecimal, no inf or nan).

#ifndef SMA_OPTION_VALUES_H
#define SMA_OPTION_VALUES_H

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <boost/program_options.hpp>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace sma {

/// The most levels `contours` and `reeb` insert: each is a contour through the whole mesh.
constexpr int max_levels = 10000;
/// The most radii `bubbles` and `query` blow: every vertex is labelled at each.
constexpr int max_scales = 256;

/// The value of the integer option `--option`, to be in [lo, hi]: out of range, it is refused
/// with the bounds when the arguments are parsed (a boost::program_options::error, exit 2).
template <class Int>
boost::program_options::typed_value<Int>* bounded_integer(Int* target, Int lo, Int hi, const std::string& option)
{
  static_assert(std::is_signed<Int>::value, "a signed type, so that a negative value is seen as one");
  return boost::program_options::value(target)->notifier([lo, hi, option](Int value) {
    if (value < lo || value > hi)
      throw boost::program_options::error("--" + option + " " + std::to_string(value) +
                                          " is out of range: it must be from " + std::to_string(lo) +
                                          " to " + std::to_string(hi));
  });
}

/// `text` without its leading and trailing blanks.
inline std::string trimmed(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos)
    return std::string();
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

/// The finite decimal number `item` of the option `--option`.
/// \throws Invalid_input (`bad_parameter`) naming the item otherwise
inline double parse_number(const std::string& item, const std::string& option)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  const std::string text = trimmed(item);
  double value = 0;
  const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
  const auto parsed = std::from_chars(begin, text.data() + text.size(), value);
  if (text.empty() || parsed.ec != std::errc() || parsed.ptr != text.data() + text.size() || !std::isfinite(value))
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--" + option + ": " + (text.empty() ? std::string("an empty item") : "'" + text + "'") +
                                 " is not a finite decimal number");
  return value;
}

/// The comma-separated numbers of `--option`: `count` of them when `count` > 0, otherwise from
/// 1 to `max_count`.
/// \throws Invalid_input (`bad_parameter`) for an empty list, an empty item ("0.1,"), a text
///         that is not a finite decimal number ("0x10", "inf"), or the wrong number of items
inline std::vector<double> parse_number_list(const std::string& text, const std::string& option,
                                             std::size_t count = 0, std::size_t max_count = 4096)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  std::vector<double> values;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    values.push_back(parse_number(text.substr(start, comma - start), option));
    if (comma == std::string::npos)
      break;
    if (values.size() == max_count)
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                               "--" + option + ": more than " + std::to_string(max_count) + " values");
    start = comma + 1;
  }
  if (count > 0 && values.size() != count)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--" + option + " '" + text + "' has " + std::to_string(values.size()) +
                                 " values; it needs " + std::to_string(count));
  return values;
}

/// The value of `--option` among named `choices`; an unknown name is refused with the list.
template <class Enum>
Enum parse_choice(const std::string& option, const std::string& value, const std::map<std::string, Enum>& choices)
{
  const auto it = choices.find(value);
  if (it != choices.end())
    return it->second;
  std::string names;
  for (const auto& c : choices)
    names += (names.empty() ? "" : ", ") + c.first;
  throw CGAL::Surface_mesh_analysis::Invalid_input(CGAL::Surface_mesh_analysis::Error_kind::bad_parameter,
                                                   "--" + option + " " + value + ": expected one of " + names);
}

/// Refuses a `--option` value outside [0, 1] (NaN included).
inline void check_unit_interval(const std::string& option, double value)
{
  if (value >= 0 && value <= 1)
    return;
  std::ostringstream message;
  message << "--" << option << " " << value << " is not in [0, 1]";
  throw CGAL::Surface_mesh_analysis::Invalid_input(CGAL::Surface_mesh_analysis::Error_kind::bad_parameter,
                                                   message.str());
}

} // namespace sma

#endif // SMA_OPTION_VALUES_H
