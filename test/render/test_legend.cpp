#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/internal/render/font.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(legend)

namespace SMA = CGAL::Surface_mesh_analysis;
namespace font = CGAL::Surface_mesh_analysis::internal::render;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Options = SMA::IO::Render_options<Mesh>;
using SMA::IO::Image;
using SMA::IO::Rgb;

namespace {

const Rgb text_color{25, 25, 25};

Rgb rgb_at(const Image& image, int x, int y)
{
  const auto p = image.pixel(x, y);
  return {p[0], p[1], p[2]};
}

Mesh octahedron()
{
  Mesh mesh;
  CGAL::make_icosahedron(mesh, Kernel::Point_3(0, 0, 0), 1.0);
  return mesh;
}

Options small_picture()
{
  Options options;
  options.width = 320;
  options.height = 240;
  options.face_color = [](Mesh::Face_index f) { return SMA::IO::categorical_color(std::size_t(f) % 3); };
  return options;
}

SMA::IO::Legend three_labels()
{
  SMA::IO::Legend legend;
  legend.title = "labels";
  legend.text_scale = 2;
  legend.entries.push_back({SMA::IO::categorical_color(0), "T tip"});
  legend.entries.push_back({SMA::IO::categorical_color(1), "P pit"});
  legend.entries.push_back({{255, 255, 255}, ". none"});
  return legend;
}

/// The glyph of `c` as a set of (column, row).
std::set<std::pair<int, int>> glyph_pixels(unsigned char c)
{
  std::set<std::pair<int, int>> set;
  for (int row = 0; row < font::glyph_rows; ++row)
    for (int column = 0; column < font::glyph_columns; ++column)
      if (font::glyph_pixel(c, column, row))
        set.insert({column, row});
  return set;
}

/// The pixels of `text` drawn at (x, y) with `scale` match `image` exactly inside the text's
/// cells: text colour where the font has a pixel, something else elsewhere.
void check_text_at(const Image& image, int x, int y, const std::string& text, int scale)
{
  Image blank(image.width, image.height, {255, 255, 255, 255});
  const long long width = SMA::IO::draw_text(blank, x, y, text, text_color, scale);
  BOOST_TEST(width == (6 * (long long)text.size() - 1) * scale);
  std::size_t set = 0;
  for (int py = y; py < y + font::glyph_rows * scale; ++py)
    for (int px = x; px < x + width; ++px) {
      const bool expected = rgb_at(blank, px, py) == text_color;
      set += expected;
      BOOST_TEST((rgb_at(image, px, py) == text_color) == expected, "pixel " << px << ", " << py << " of '" << text << "'");
    }
  BOOST_TEST(set > 0u);
}

} // namespace

BOOST_AUTO_TEST_CASE(every_printable_glyph_is_drawn_and_distinct)
{
  BOOST_TEST(glyph_pixels(' ').empty());
  std::set<std::set<std::pair<int, int>>> seen;
  for (int c = 33; c <= 126; ++c) {
    const auto pixels = glyph_pixels((unsigned char)c);
    BOOST_TEST(!pixels.empty(), "glyph '" << char(c) << "' is blank");
    BOOST_TEST(seen.insert(pixels).second, "glyph '" << char(c) << "' looks like another one");
    for (const auto& p : pixels) // capitals and digits stay above the baseline (row 7)
      if ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))
        BOOST_TEST(p.second < font::cap_height);
  }
  // Anything else is the box, distinct from every printable glyph; a UTF-8 sequence is one box.
  BOOST_TEST(glyph_pixels(0x7F) == glyph_pixels('\n'));
  BOOST_TEST(glyph_pixels(200) == glyph_pixels(0x7F));
  BOOST_TEST(!seen.count(glyph_pixels(0x7F)));
  BOOST_TEST(font::drawn_characters("R \xe2\x89\xa5 3") == std::string("R \x7f 3"));
}

BOOST_AUTO_TEST_CASE(draw_text_writes_the_glyphs_scaled)
{
  for (int scale : {1, 3}) {
    Image image(60, 40, {255, 255, 255, 255});
    SMA::IO::draw_text(image, 2, 3, "Ag", {200, 0, 0}, scale);
    for (int row = 0; row < font::glyph_rows; ++row)
      for (int column = 0; column < font::glyph_columns; ++column)
        for (int k = 0; k < scale * scale; ++k) {
          const int x = 2 + column * scale + k % scale, y = 3 + row * scale + k / scale;
          BOOST_TEST((rgb_at(image, x, y) == Rgb{200, 0, 0}) == font::glyph_pixel('A', column, row));
          BOOST_TEST((rgb_at(image, x + 6 * scale, y) == Rgb{200, 0, 0}) == font::glyph_pixel('g', column, row));
        }
  }
}

BOOST_AUTO_TEST_CASE(legend_draws_swatches_and_text_in_its_box_only)
{
  Options options = small_picture();
  const Mesh mesh = octahedron();
  const Image plain = SMA::IO::render_mesh(mesh, options);
  options.legend = three_labels();
  const Image with_legend = SMA::IO::render_mesh(mesh, options);

  // render_mesh draws what draw_legend draws over the same picture.
  Image composed = plain;
  const SMA::IO::Pixel_box box = SMA::IO::draw_legend(composed, options.legend);
  BOOST_TEST(composed.rgba == with_legend.rgba);

  // Top-left corner, 4·s from the sides; 4 lines of 11·s (the last 9·s) plus a padding of 3·s.
  const int s = 2;
  BOOST_TEST(box.x == 4 * s);
  BOOST_TEST(box.y == 4 * s);
  BOOST_TEST(box.height == 3 * 11 * s + 9 * s + 2 * 3 * s);
  BOOST_TEST(box.width == 2 * 3 * s + 10 * s + (6 * 6 - 1) * s); // the widest line: ". none"

  std::size_t changed = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x)
      if (!box.contains(x, y))
        changed += plain.pixel(x, y) != with_legend.pixel(x, y);
  BOOST_TEST(changed == 0u); // outside the box, the picture without legend

  const int left = box.x + 3 * s, top = box.y + 3 * s;
  check_text_at(with_legend, left, top, "labels", s);
  for (std::size_t k = 0; k < options.legend.entries.size(); ++k) {
    const auto& entry = options.legend.entries[k];
    const int y = top + int(k + 1) * 11 * s;
    // The swatch: a 7·s square of the entry's colour inside a ring one pixel wide.
    for (int dy = 1; dy < 7 * s - 1; ++dy)
      for (int dx = 1; dx < 7 * s - 1; ++dx)
        BOOST_TEST((rgb_at(with_legend, left + dx, y + dy) == entry.color));
    BOOST_TEST((rgb_at(with_legend, left, y) != entry.color));
    check_text_at(with_legend, left + 10 * s, y, entry.text, s);
  }
  // Background of the box: light.
  const Rgb panel = rgb_at(with_legend, box.x + 2, box.y + box.height - 2);
  BOOST_TEST((panel.r > 200 && panel.g > 200 && panel.b > 200));
}

BOOST_AUTO_TEST_CASE(legend_goes_to_its_corner_and_is_opaque)
{
  Options options = small_picture();
  options.transparent_background = true;
  const Mesh mesh = octahedron();
  const Image plain = SMA::IO::render_mesh(mesh, options);
  for (auto corner : {SMA::IO::Corner::top_right, SMA::IO::Corner::bottom_left, SMA::IO::Corner::bottom_right}) {
    SMA::IO::Legend legend = three_labels();
    legend.corner = corner;
    legend.text_scale = 1;
    Image image = plain;
    const auto box = SMA::IO::draw_legend(image, legend);
    const bool right = corner != SMA::IO::Corner::bottom_left;
    const bool bottom = corner != SMA::IO::Corner::top_right;
    BOOST_TEST((right ? image.width - (box.x + box.width) : box.x) == 4);
    BOOST_TEST((bottom ? image.height - (box.y + box.height) : box.y) == 4);
    for (int y = box.y; y < box.y + box.height; ++y)
      for (int x = box.x; x < box.x + box.width; ++x)
        BOOST_TEST(int(image.pixel(x, y)[3]) == 255);
    BOOST_TEST(int(image.pixel(0, 0)[3]) == 0); // untouched background stays transparent
  }
}

BOOST_AUTO_TEST_CASE(automatic_text_scale_follows_the_picture_size)
{
  SMA::IO::Legend legend = three_labels();
  legend.text_scale = 0;
  for (const auto& [width, height, s] : {std::array<int, 3>{640, 480, 2}, std::array<int, 3>{320, 240, 1},
                                         std::array<int, 3>{100, 2000, 1}, std::array<int, 3>{1920, 1200, 5},
                                         std::array<int, 3>{4000, 4000, 8}}) {
    Image image(width, height);
    const auto box = SMA::IO::draw_legend(image, legend);
    BOOST_TEST(box.x == 4 * s);
    BOOST_TEST(box.height == 3 * 11 * s + 9 * s + 2 * 3 * s);
  }
}

BOOST_AUTO_TEST_CASE(empty_legend_and_scale_change_nothing)
{
  Options options = small_picture();
  const Mesh mesh = octahedron();
  const auto plain = SMA::IO::encode_png(SMA::IO::render_mesh(mesh, options));
  options.legend.corner = SMA::IO::Corner::bottom_right;
  options.legend.text_scale = 5;
  options.color_scale.title = "a scale without colour map";
  options.color_scale.min_value = -4;
  options.color_scale.corner = SMA::IO::Corner::top_left;
  BOOST_TEST(options.legend.empty());
  BOOST_TEST(options.color_scale.empty());
  BOOST_TEST((SMA::IO::encode_png(SMA::IO::render_mesh(mesh, options)) == plain));

  Image image = SMA::IO::render_mesh(mesh, options);
  const Image before = image;
  const auto box = SMA::IO::draw_legend(image, options.legend);
  const auto scale_box = SMA::IO::draw_color_scale(image, options.color_scale);
  BOOST_TEST(box.width * box.height == 0);
  BOOST_TEST(scale_box.width * scale_box.height == 0);
  BOOST_TEST(image.rgba == before.rgba);
}

BOOST_AUTO_TEST_CASE(color_scale_bar_follows_the_map)
{
  for (int s : {1, 2}) {
    Image image(400, 300, {240, 240, 240, 255});
    SMA::IO::Color_scale scale;
    scale.color_map = SMA::IO::viridis;
    scale.min_value = 1;
    scale.max_value = 3;
    scale.title = "L2 stretch";
    scale.text_scale = s;
    const Image before = image;
    const auto box = SMA::IO::draw_color_scale(image, scale);
    BOOST_TEST(box.x + box.width == image.width - 4 * s); // bottom right by default
    BOOST_TEST(box.y + box.height == image.height - 4 * s);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        if (!box.contains(x, y) && image.pixel(x, y) != before.pixel(x, y))
          BOOST_FAIL("pixel " << x << ", " << y << " outside the box changed");

    // The bar starts after the padding and the frame, below the title line.
    const int bar_x = box.x + 3 * s + 1, bar_y = box.y + 3 * s + 11 * s + 1, bar_height = 8 * s;
    int length = 0;
    while (rgb_at(image, bar_x + length, bar_y + bar_height / 2) != Rgb{60, 60, 60})
      ++length;
    BOOST_TEST(length == 80 * s);
    BOOST_TEST((rgb_at(image, bar_x, bar_y) == SMA::IO::viridis(0)));
    BOOST_TEST((rgb_at(image, bar_x + length - 1, bar_y) == SMA::IO::scalar_color(3, 1, 3)));
    for (int i = 0; i < length; ++i)
      for (int dy = 0; dy < bar_height; ++dy)
        BOOST_TEST((rgb_at(image, bar_x + i, bar_y + dy) == SMA::IO::viridis(double(i) / (length - 1))),
                   "column " << i);
    // The frame around the bar, then the labels 1, 2, 3 below it: left, centred, right.
    BOOST_TEST((rgb_at(image, bar_x - 1, bar_y - 1) == Rgb{60, 60, 60}));
    BOOST_TEST((rgb_at(image, bar_x + length, bar_y + bar_height) == Rgb{60, 60, 60}));
    const int label_y = bar_y + bar_height + 1 + 3 * s, w = 5 * s;
    check_text_at(image, bar_x, label_y, "1", s);
    check_text_at(image, bar_x + (length - w) / 2, label_y, "2", s);
    check_text_at(image, bar_x + length - w, label_y, "3", s);
    check_text_at(image, bar_x - 1, box.y + 3 * s, "L2 stretch", s);
  }
}

BOOST_AUTO_TEST_CASE(color_scale_labels_widen_the_bar_and_keep_three_digits)
{
  Image image(600, 200, {255, 255, 255, 255});
  SMA::IO::Color_scale scale;
  scale.color_map = [](double t) { return SMA::IO::Rgb{std::uint8_t(255 * t), 0, 0}; };
  scale.min_value = -0.000123456;
  scale.max_value = 123456789;
  scale.text_scale = 1;
  scale.corner = SMA::IO::Corner::top_left;
  const auto box = SMA::IO::draw_color_scale(image, scale);
  // Labels "-0.000123", "6.17e+07", "1.23e+08": 9 + 8 + 8 characters and two gaps of two cells.
  const int bar_x = box.x + 3 + 1, bar_y = box.y + 3 + 1; // no title line
  int length = 0;
  while (rgb_at(image, bar_x + length, bar_y) != Rgb{60, 60, 60})
    ++length;
  BOOST_TEST(length == (6 * 9 - 1) + (6 * 8 - 1) + (6 * 8 - 1) + 4 * 6);
  const int label_y = bar_y + 8 + 1 + 3;
  check_text_at(image, bar_x, label_y, "-0.000123", 1);
  check_text_at(image, bar_x + length - (6 * 8 - 1), label_y, "1.23e+08", 1);
  BOOST_TEST((rgb_at(image, bar_x + length - 1, bar_y) == Rgb{255, 0, 0}));
}

BOOST_AUTO_TEST_CASE(scale_labels_show_the_range_with_three_digits)
{
  using Labels = std::array<std::string, 3>;
  BOOST_TEST((font::scale_labels(1, 3) == Labels{"1", "2", "3"}));
  BOOST_TEST((font::scale_labels(-0.4934, 0.4937) == Labels{"-0.493", "0", "0.494"}));
  BOOST_TEST((font::scale_labels(0.98, 1.37) == Labels{"0.98", "1.175", "1.37"}));
  BOOST_TEST((font::scale_labels(0, 250) == Labels{"0", "125", "250"}));
  BOOST_TEST((font::scale_labels(2, 2) == Labels{"2", "2", "2"}));
  BOOST_TEST((font::scale_labels(-5e8, 5e8) == Labels{"-5e+08", "0", "5e+08"}));
}

BOOST_AUTO_TEST_CASE(legend_and_scale_in_one_corner_are_stacked)
{
  Options options = small_picture();
  const Mesh mesh = octahedron();
  const Image plain = SMA::IO::render_mesh(mesh, options);
  options.legend = three_labels();
  options.color_scale.color_map = SMA::IO::viridis;
  options.color_scale.corner = SMA::IO::Corner::top_left;
  options.color_scale.text_scale = 2;
  const Image both = SMA::IO::render_mesh(mesh, options);
  Image legend_only = plain;
  const auto box = SMA::IO::draw_legend(legend_only, options.legend);
  // The legend is intact, and the scale's bar lies below it, 2·s further.
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x)
      BOOST_TEST((both.pixel(x, y) == legend_only.pixel(x, y)));
  const int s = 2, bar_y = box.y + box.height + 2 * s + 3 * s + 1;
  BOOST_TEST((rgb_at(both, box.x + 3 * s + 1, bar_y) == SMA::IO::viridis(0)));
}

BOOST_AUTO_TEST_CASE(what_does_not_fit_is_clipped)
{
  // Texts far larger than the image, and at positions beyond every border: nothing is written
  // outside the image (AddressSanitizer checks every write), the image keeps its size.
  Image image(50, 30, {255, 255, 255, 255});
  const std::string long_text(5000, 'W');
  for (int x : {-1000000, -7, 0, 45, 49, 50, 1000000})
    for (int y : {-1000000, -7, 0, 25, 29, 30, 1000000})
      SMA::IO::draw_text(image, x, y, long_text, {0, 0, 0}, 8);
  BOOST_TEST(image.rgba.size() == std::size_t(4 * 50 * 30));
  BOOST_TEST((rgb_at(image, 49, 29) == Rgb{0, 0, 0})); // 'W' at (45, 25) reaches the corner

  SMA::IO::Legend legend;
  legend.text_scale = 8;
  legend.title = long_text;
  for (int k = 0; k < 200; ++k)
    legend.entries.push_back({{10, 200, 10}, long_text});
  for (auto corner : {SMA::IO::Corner::top_left, SMA::IO::Corner::top_right, SMA::IO::Corner::bottom_left,
                      SMA::IO::Corner::bottom_right}) {
    legend.corner = corner;
    Image picture(50, 30, {255, 255, 255, 0});
    const auto box = SMA::IO::draw_legend(picture, legend);
    BOOST_TEST(box.x >= 0);
    BOOST_TEST(box.y >= 0);
    BOOST_TEST(box.x + box.width <= 50);
    BOOST_TEST(box.y + box.height <= 30);
    BOOST_TEST(picture.rgba.size() == std::size_t(4 * 50 * 30));
  }
  SMA::IO::Color_scale scale;
  scale.color_map = SMA::IO::viridis;
  scale.title = long_text;
  scale.text_scale = 8;
  Image tiny(3, 2);
  SMA::IO::draw_color_scale(tiny, scale);
  BOOST_TEST(tiny.rgba.size() == std::size_t(4 * 3 * 2));

  Options options = small_picture();
  options.width = 40;
  options.height = 20;
  options.legend = legend;
  options.color_scale = scale;
  BOOST_TEST(SMA::IO::render_mesh(octahedron(), options).rgba.size() == std::size_t(4 * 40 * 20));
}

BOOST_AUTO_TEST_CASE(bad_legend_and_scale_options_are_rejected)
{
  const Mesh mesh = octahedron();
  const auto rejected = [&](const Options& options, const std::string& words) {
    try {
      SMA::IO::render_mesh(mesh, options);
      BOOST_ERROR("accepted: " << words);
    } catch (const SMA::Invalid_input& e) {
      BOOST_TEST((e.kind() == SMA::Error_kind::bad_parameter));
      BOOST_TEST(std::string(e.what()).find(words) != std::string::npos, e.what());
    }
  };
  for (int bad : {-1, 9, -30}) {
    Options options = small_picture();
    options.legend.text_scale = bad;
    rejected(options, "legend.text_scale is " + std::to_string(bad));
    options = small_picture();
    options.color_scale.text_scale = bad;
    rejected(options, "color_scale.text_scale is " + std::to_string(bad));
  }
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Options options = small_picture();
    options.color_scale.min_value = bad;
    rejected(options, "color_scale.min_value is");
    options = small_picture();
    options.color_scale.max_value = -bad;
    rejected(options, "color_scale.max_value is");
  }
  Image image(10, 10);
  SMA::IO::Legend legend;
  legend.text_scale = -1;
  BOOST_CHECK_THROW(SMA::IO::draw_legend(image, legend), SMA::Invalid_input);
  BOOST_CHECK_THROW(SMA::IO::draw_text(image, 0, 0, "x", {0, 0, 0}, 9), SMA::Invalid_input);
  BOOST_CHECK_THROW(SMA::IO::draw_text(image, 0, 0, "x", {0, 0, 0}, 0), SMA::Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()
