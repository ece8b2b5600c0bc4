// The page of `sma analyze`: DIR/index.html written from report.json alone, so that the page and
// the JSON cannot disagree. One self-contained file: inline style, no script, no network; the
// pictures are PNG files beside it.

#ifndef SMA_ANALYZE_PAGE_H
#define SMA_ANALYZE_PAGE_H

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>
#include <string>

namespace sma {
namespace analyze_page {

using Json = nlohmann::ordered_json;

/// `text` with the characters HTML gives a meaning to replaced by entities.
inline std::string escaped(const std::string& text)
{
  std::string out;
  for (char c : text)
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  return out;
}

/// A value as a person reads it: doubles with 6 significant digits (report.json has them all).
inline std::string shown(const Json& value)
{
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    const bool colour = text.size() == 7 && text[0] == '#' &&
                        text.find_first_not_of("0123456789abcdef", 1) == std::string::npos;
    if (colour) // a colour of a legend: shown as a swatch too
      return "<span class=\"swatch\" style=\"background:" + text + "\"></span> " + text;
    return escaped(text);
  }
  if (value.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value.get<double>());
    return text;
  }
  if (value.is_array()) {
    std::string list;
    std::size_t count = 0;
    for (const auto& item : value) {
      if (count++ == 12) {
        list += ", … (" + std::to_string(value.size()) + " in all)";
        break;
      }
      list += (list.empty() ? "" : ", ") + shown(item);
    }
    return list;
  }
  if (value.is_object()) {
    std::string pairs;
    for (const auto& item : value.items())
      pairs += (pairs.empty() ? "" : ", ") + escaped(item.key()) + ": " + shown(item.value());
    return pairs;
  }
  return escaped(value.dump());
}

inline bool is_table(const Json& value)
{
  return value.is_array() && !value.empty() && value.front().is_object();
}

/// An array of objects as a table, one row per object, the columns of the first one.
inline void write_rows(std::ostream& out, const std::string& name, const Json& rows)
{
  out << "<tr><th>" << escaped(name) << "</th><td><table class=\"inner\"><tr>";
  for (const auto& column : rows.front().items())
    out << "<th>" << escaped(column.key()) << "</th>";
  out << "</tr>\n";
  for (const auto& row : rows) {
    out << "<tr>";
    for (const auto& column : rows.front().items())
      out << "<td>" << (row.contains(column.key()) ? shown(row[column.key()]) : "") << "</td>";
    out << "</tr>\n";
  }
  out << "</table></td></tr>\n";
}

/// The numbers of a stage: one row per result, nested objects flattened as "a.b".
inline void write_results(std::ostream& out, const Json& results, const std::string& prefix = "")
{
  for (const auto& item : results.items()) {
    const std::string name = prefix + item.key();
    if (is_table(item.value()))
      write_rows(out, name, item.value());
    else if (item.value().is_object() && !item.value().empty())
      write_results(out, item.value(), name + ".");
    else
      out << "<tr><th>" << escaped(name) << "</th><td>" << shown(item.value()) << "</td></tr>\n";
  }
}

inline std::string status_text(const std::string& status)
{
  if (status == "ok") return "done";
  if (status == "failed") return "failed";
  if (status == "not_available") return "not available yet";
  if (status == "not_applicable") return "does not apply";
  return status;
}

inline void write_stage(std::ostream& out, const Json& stage)
{
  const std::string status = stage["status"].get<std::string>();
  out << "<section id=\"stage-" << escaped(stage["id"].get<std::string>()) << "\">\n<h2>"
      << escaped(stage["title"].get<std::string>()) << " <span class=\"status " << escaped(status) << "\">"
      << status_text(status) << "</span></h2>\n";
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.3f", stage["seconds"].get<double>());
  out << "<p class=\"time\">" << seconds << " s</p>\n";
  if (!stage["reason"].get<std::string>().empty())
    out << "<p class=\"reason\">" << escaped(stage["reason"].get<std::string>()) << "</p>\n";
  out << "<div class=\"body\">\n";
  if (!stage["images"].empty()) {
    out << "<div class=\"pictures\">\n";
    for (const auto& image : stage["images"])
      out << "<figure><img src=\"" << escaped(image["file"].get<std::string>()) << "\" alt=\""
          << escaped(image["caption"].get<std::string>()) << "\"><figcaption>"
          << escaped(image["caption"].get<std::string>()) << "</figcaption></figure>\n";
    out << "</div>\n";
  }
  if (!stage["results"].empty()) {
    out << "<table>\n";
    write_results(out, stage["results"]);
    out << "</table>\n";
  }
  out << "</div>\n";
  if (!stage["files"].empty()) {
    out << "<p class=\"files\">files:";
    for (const auto& file : stage["files"])
      out << " <a href=\"" << escaped(file.get<std::string>()) << "\">" << escaped(file.get<std::string>()) << "</a>";
    out << "</p>\n";
  }
  if (!stage["commands"].empty()) {
    out << "<p>to reproduce:</p><pre>";
    for (const auto& command : stage["commands"])
      out << escaped(command.get<std::string>()) << "\n";
    out << "</pre>\n";
  }
  out << "</section>\n";
}

inline void write_summary(std::ostream& out, const Json& report)
{
  const Json& mesh = report["mesh"];
  out << "<section id=\"summary\">\n<h2>summary</h2>\n<table>\n"
      << "<tr><th>input</th><td>" << escaped(report["input"].get<std::string>()) << "</td></tr>\n"
      << "<tr><th>vertices, edges, faces</th><td>" << shown(mesh["vertices"]) << ", " << shown(mesh["edges"])
      << ", " << shown(mesh["faces"]) << "</td></tr>\n"
      << "<tr><th>components, boundaries, genus</th><td>" << mesh["components"].size() << ", "
      << mesh["boundaries"].size() << ", " << shown(mesh["genus"]) << "</td></tr>\n"
      << "<tr><th>all stages succeeded</th><td>" << (report["all_succeeded"].get<bool>() ? "yes" : "no")
      << "</td></tr>\n</table>\n<table>\n<tr><th>stage</th><th>status</th><th>seconds</th></tr>\n";
  for (const auto& stage : report["stages"]) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3f", stage["seconds"].get<double>());
    out << "<tr><td><a href=\"#stage-" << escaped(stage["id"].get<std::string>()) << "\">"
        << escaped(stage["title"].get<std::string>()) << "</a></td><td class=\"status "
        << escaped(stage["status"].get<std::string>()) << "\">" << status_text(stage["status"].get<std::string>())
        << "</td><td>" << seconds << "</td></tr>\n";
  }
  out << "</table>\n<p>the whole report:</p><pre>" << escaped(report["command"].get<std::string>())
      << "</pre>\n</section>\n";
}

const char* const style = R"(body{font-family:sans-serif;max-width:1100px;margin:1em auto;padding:0 1em;color:#222}
h2{border-bottom:1px solid #ccc;padding-bottom:.2em}
table{border-collapse:collapse;margin:.5em 0}
th,td{border:1px solid #ddd;padding:.2em .6em;text-align:left;vertical-align:top;font-size:90%}
table.inner th,table.inner td{font-size:100%}
.body,.pictures{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}
.swatch{display:inline-block;width:.9em;height:.9em;border:1px solid #888;vertical-align:middle}
figure{margin:0}figcaption{font-size:85%;color:#555;max-width:640px}
pre{background:#f4f4f4;padding:.5em;overflow-x:auto}
.status{font-size:70%;padding:.1em .5em;border-radius:.3em}
.ok{background:#d4f4d4}.failed{background:#f8d0d0}.not_available,.not_applicable{background:#e8e8e8}
.reason{color:#a00}.time{color:#555;margin:0})";

} // namespace analyze_page

/// The page of the report `report` (see report_json() in analyze.cpp and doc/pages/analyze.md).
inline std::string analysis_page(const nlohmann::ordered_json& report)
{
  namespace P = analyze_page;
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>sma analyze: "
      << P::escaped(report["input"].get<std::string>()) << "</title>\n<style>\n" << P::style
      << "\n</style>\n</head>\n<body>\n<h1>sma analyze: " << P::escaped(report["input"].get<std::string>())
      << "</h1>\n";
  P::write_summary(out, report);
  for (const auto& stage : report["stages"])
    P::write_stage(out, stage);
  out << "<p class=\"time\">written by sma analyze; the numbers are in <a href=\"report.json\">report.json</a></p>\n"
      << "</body>\n</html>\n";
  return out.str();
}

} // namespace sma

#endif // SMA_ANALYZE_PAGE_H
