#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/IO/svg_layout.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(svg_layout)

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

/// An n × n grid of squares split into 2n² triangles, its UVs the grid's (x, y).
Mesh grid(int n = 3)
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      v.push_back(mesh.add_vertex(Kernel::Point_3(i, j, 0)));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto at = [&](int di, int dj) { return v[std::size_t((n + 1) * (j + dj) + i + di)]; };
      const auto a = at(0, 0), b = at(1, 0), c = at(1, 1), d = at(0, 1);
      mesh.add_face(a, b, c);
      mesh.add_face(a, c, d);
    }
  return mesh;
}

std::string layout(const Mesh& mesh, const std::vector<double>& values, const SMA::IO::Svg_layout_options& options)
{
  std::map<Mesh::Vertex_index, Kernel::Point_2> uv;
  for (auto v : mesh.vertices())
    uv[v] = Kernel::Point_2(mesh.point(v).x(), mesh.point(v).y());
  std::ostringstream out;
  SMA::IO::write_svg_layout(out, mesh, boost::make_assoc_property_map(uv), values, {}, options);
  return out.str();
}

std::size_t count(const std::string& text, const std::string& pattern)
{
  const std::regex re(pattern);
  return std::size_t(std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

/// The text of the element `<text class="CLASS" ...>TEXT</text>`, or "" when absent.
std::string scale_label(const std::string& svg, const std::string& cls)
{
  std::smatch m;
  return std::regex_search(svg, m, std::regex("<text class=\"" + cls + "\"[^>]*>([^<]*)</text>")) ? m[1].str() : "";
}

} // namespace

BOOST_AUTO_TEST_CASE(scale_shows_the_range_of_the_values)
{
  const Mesh mesh = grid();
  std::vector<double> values;
  for (std::size_t f = 0; f < mesh.number_of_faces(); ++f)
    values.push_back(1 + 0.125 * double(f));
  SMA::IO::Svg_layout_options options;
  options.value_min = 1;
  options.value_max = 3;
  options.value_name = "L2 stretch <normalised> & clamped";
  options.title = "\"quoted\" & <tagged>";
  const std::string svg = layout(mesh, values, options);

  BOOST_TEST(count(svg, "<g class=\"color-scale\"") == 1u);
  BOOST_TEST(scale_label(svg, "color-scale-min") == "1");
  BOOST_TEST(scale_label(svg, "color-scale-mid") == "2");
  // 18 faces: values up to 3.125, beyond the top of the scale.
  BOOST_TEST(scale_label(svg, "color-scale-max") == "\u2265 3");
  BOOST_TEST(svg.find(">L2 stretch &lt;normalised&gt; &amp; clamped</text>") != std::string::npos);
  BOOST_TEST(svg.find(">&quot;quoted&quot; &amp; &lt;tagged&gt;</text>") != std::string::npos);
  // The picture grows by the band of the scale; 64 steps of the colour map plus the frame.
  BOOST_TEST(svg.find("height=\"856\" viewBox=\"0 0 800 856\"") != std::string::npos);
  BOOST_TEST(count(svg, "<rect x=[^>]*fill=\"#[0-9a-f]{6}\"/>") == 64u);
  // The steps run from the low colour (blue) to the high one (red).
  std::smatch first;
  BOOST_TEST(std::regex_search(svg, first, std::regex("<rect x=[^>]*fill=\"(#[0-9a-f]{6})\"/>")));
  BOOST_TEST(first[1].str() == SMA::IO::internal::diverging_colour(0.5 / 64));
  BOOST_TEST(svg.find(SMA::IO::internal::diverging_colour(63.5 / 64)) != std::string::npos);
}

BOOST_AUTO_TEST_CASE(automatic_range_marks_the_clamped_ends)
{
  const Mesh mesh = grid(8); // 128 faces: the 2nd and 98th percentiles are the values of rank 2 and 124
  std::vector<double> values(mesh.number_of_faces(), 2.0);
  for (std::size_t f : {0, 1, 2})
    values[f] = -100 + 50.75 * double(f); // -100, -49.25, 1.5
  for (std::size_t f : {3, 4, 5, 6})
    values[f] = f < 5 ? 100.0 / double(f - 2) : 2.5; // 100, 50, 2.5, 2.5
  const std::string svg = layout(mesh, values, SMA::IO::Svg_layout_options());
  BOOST_TEST(scale_label(svg, "color-scale-min") == "\u2264 1.5");
  BOOST_TEST(scale_label(svg, "color-scale-max") == "\u2265 2.5");
  BOOST_TEST(svg.find(">value</text>") != std::string::npos); // no value_name: "value"
}

BOOST_AUTO_TEST_CASE(no_scale_when_disabled_or_uncoloured)
{
  const Mesh mesh = grid();
  const std::vector<double> values(mesh.number_of_faces(), 1.0);
  SMA::IO::Svg_layout_options options;
  options.color_scale = false;
  for (const std::string& svg : {layout(mesh, values, options), layout(mesh, {}, SMA::IO::Svg_layout_options())}) {
    BOOST_TEST(svg.find("color-scale") == std::string::npos);
    BOOST_TEST(count(svg, "<rect") == 1u); // the white background only
    BOOST_TEST(svg.find("height=\"800\" viewBox=\"0 0 800 800\"") != std::string::npos);
  }
  // The faces are drawn the same way with and without the scale.
  SMA::IO::Svg_layout_options with;
  const std::string a = layout(mesh, values, options), b = layout(mesh, values, with);
  BOOST_TEST(count(a, "<polygon") == 18u);
  BOOST_TEST(a.substr(a.find("<polygon"), a.find("</g>") - a.find("<polygon")) ==
             b.substr(b.find("<polygon"), b.find("</g>") - b.find("<polygon")));
}

BOOST_AUTO_TEST_SUITE_END()
