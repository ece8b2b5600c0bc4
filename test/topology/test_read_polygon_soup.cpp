// The public soup readers of IO/read_polygon_soup.h: the extension, the readability check, the
// soup as it is in the file, and the exact (rational) OFF that `sma dual --exact` writes.

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/IO/read_polygon_soup.h>

#include <CGAL/Simple_cartesian.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

BOOST_AUTO_TEST_SUITE(read_polygon_soup)

namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using Polygons = std::vector<std::vector<std::size_t>>;

// A scratch directory of this test and process, emptied first.
std::filesystem::path scratch()
{
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sma_test_read_polygon_soup_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write(const std::filesystem::path& dir, const std::string& name, const std::string& text)
{
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// The kind and message of what `f` throws.
template <class F>
std::string refusal(const F& f)
{
  try {
    f();
  } catch (const SMA::Invalid_input& e) {
    BOOST_CHECK(e.kind() == SMA::Error_kind::unreadable_file);
    return e.what();
  }
  return "accepted";
}

} // namespace

BOOST_AUTO_TEST_CASE(extension_and_readability)
{
  BOOST_CHECK_EQUAL(SMA::IO::lower_case_extension("a/b.OFF"), "off");
  BOOST_CHECK_EQUAL(SMA::IO::lower_case_extension("dir.d/mesh"), "");
  BOOST_CHECK_EQUAL(SMA::IO::lower_case_extension("mesh.tar.Ply"), "ply");
  const auto dir = scratch();
  BOOST_CHECK(refusal([&] { SMA::IO::check_readable(dir.string()); }).find("it is a directory") !=
              std::string::npos);
  BOOST_CHECK(refusal([&] { SMA::IO::check_readable((dir / "missing.off").string()); }).find("cannot open") == 0);
  const std::string empty = write(dir, "empty.off", "");
  BOOST_CHECK(refusal([&] { SMA::IO::check_readable(empty); }).find("the file is empty") != std::string::npos);
  BOOST_CHECK_NO_THROW(SMA::IO::check_readable(write(dir, "one.off", "OFF\n")));
}

BOOST_AUTO_TEST_CASE(soup_as_in_the_file)
{
  // a quad and a triangle sharing an edge: kept as they are (no triangulation, no check)
  const auto dir = scratch();
  const std::string path =
      write(dir, "quad.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n4 0 1 2 3\n3 1 4 2\n");
  std::vector<CGAL::Epick::Point_3> points(7);
  Polygons polygons(3);
  BOOST_CHECK_EQUAL(SMA::IO::read_polygon_soup(path, points, polygons), "off");
  BOOST_REQUIRE_EQUAL(points.size(), 5u);
  BOOST_CHECK(points[4] == CGAL::Epick::Point_3(2, 0, 0));
  BOOST_REQUIRE_EQUAL(polygons.size(), 2u);
  BOOST_CHECK((polygons[0] == std::vector<std::size_t>{0, 1, 2, 3}));
  BOOST_CHECK((polygons[1] == std::vector<std::size_t>{1, 4, 2}));
  BOOST_CHECK(refusal([&] { SMA::IO::read_polygon_soup(write(dir, "bad.xyz", "1 2 3\n"), points, polygons); }) !=
              "accepted");
}

BOOST_AUTO_TEST_CASE(rational_off_is_exact)
{
  using Q = CGAL::Simple_cartesian<CGAL::Gmpq>;
  const auto dir = scratch();
  const std::string path = write(dir, "exact.off",
                                 "OFF # a comment\n3 1 0\n1/3 0 0\n0 -2/7 0.5\n0 0 +4\n3 0 1 2 255 0 0\n");
  std::vector<Q::Point_3> points;
  Polygons polygons;
  SMA::IO::read_rational_off(path, points, polygons);
  BOOST_REQUIRE_EQUAL(points.size(), 3u);
  BOOST_CHECK(points[0].x() == CGAL::Gmpq(1, 3));
  BOOST_CHECK(points[1].y() == CGAL::Gmpq(-2, 7));
  BOOST_CHECK(points[1].z() == CGAL::Gmpq(1, 2));
  BOOST_CHECK(points[2].z() == CGAL::Gmpq(4));
  BOOST_REQUIRE_EQUAL(polygons.size(), 1u);
  BOOST_CHECK((polygons[0] == std::vector<std::size_t>{0, 1, 2}));

  const auto message = [&](const std::string& text) {
    return refusal([&] { SMA::IO::read_rational_off(write(dir, "bad.off", text), points, polygons); });
  };
  BOOST_CHECK(message("PLY\n").find("must start with 'OFF'") != std::string::npos);
  BOOST_CHECK(message("OFF\n-1 0 0\n").find("bad OFF header") != std::string::npos);
  BOOST_CHECK(message("OFF\n2 0 0\n0 0 0\n").find("truncated: 1 of 2 points") != std::string::npos);
  BOOST_CHECK(message("OFF\n1 0 0\n1/x 0 0\n").find("bad coordinate '1/x'") != std::string::npos);
  BOOST_CHECK(message("OFF\n1 1 0\n0 0 0\n3 0 -1 2\n").find("bad polygon 0") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
