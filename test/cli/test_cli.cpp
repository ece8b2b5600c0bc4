// Tests of the sma command line: help, `sma info` on real meshes (JSON checked against known
// topology), every class of bad input → one line on stderr and exit status 2, and outputs that
// never lose data (failed writes leave no file, doubles read back bit for bit).

#define BOOST_TEST_MODULE cli
#include <boost/test/unit_test.hpp>

#include "test_data.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Run_result
{
  int status = -1;
  std::string out;
  std::string err;
};

std::string read_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The sma executable under test: $SMA_EXECUTABLE, which CTest sets (no path is compiled in).
std::string sma_executable()
{
  const char* path = std::getenv("SMA_EXECUTABLE");
  if (!path)
    throw std::runtime_error("SMA_EXECUTABLE is not set: run this test through ctest, or set it to "
                             "the path of the sma executable");
  return path;
}

/// Runs `sma <arguments>` through the shell, capturing stdout and stderr. `shell_prefix` runs in
/// the same subshell first (resource limits); `stdout_path` replaces the capture of stdout.
Run_result run_sma(const std::string& arguments, const std::string& shell_prefix = "",
                   const std::string& stdout_path = "cli_stdout.txt")
{
  std::remove("cli_stdout.txt"); // a run that writes no stdout must not read the previous one's
  const std::string command = "(" + shell_prefix + " exec '" + sma_executable() + "' " + arguments +
                              ") > '" + stdout_path + "' 2> cli_stderr.txt < /dev/null";
  const int raw = std::system(command.c_str());
  Run_result result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_file("cli_stdout.txt");
  result.err = read_file("cli_stderr.txt");
  return result;
}

std::size_t line_count(const std::string& text)
{
  std::size_t lines = 0;
  for (char c : text)
    lines += (c == '\n') ? 1 : 0;
  return lines;
}

/// Bad input: exit status 2, nothing on stdout, exactly one line on stderr containing `reason`
/// (and `also`, when not empty). `shell_prefix` as for `run_sma()`.
void check_rejected(const std::string& arguments, const std::string& reason, const std::string& also = "",
                    const std::string& shell_prefix = "")
{
  BOOST_TEST_CONTEXT("sma " << arguments)
  {
    const Run_result r = run_sma(arguments, shell_prefix);
    BOOST_TEST(r.status == 2);
    BOOST_TEST(r.out.empty());
    BOOST_TEST(line_count(r.err) == 1u);
    BOOST_TEST(r.err.find(reason) != std::string::npos, "stderr was: " << r.err);
    BOOST_TEST(r.err.find(also) != std::string::npos, "stderr was: " << r.err);
  }
}

nlohmann::json info_of(const std::string& path)
{
  const Run_result r = run_sma("info '" + path + "'");
  BOOST_REQUIRE_MESSAGE(r.status == 0, "sma info failed: " << r.err);
  return nlohmann::json::parse(r.out);
}

} // namespace

BOOST_AUTO_TEST_CASE(help_lists_every_command)
{
  const Run_result r = run_sma("--help");
  BOOST_TEST(r.status == 0);
  for (const char* command : {"info", "generate", "render"})
    BOOST_TEST(r.out.find(command) != std::string::npos);
  const Run_result info_help = run_sma("info --help");
  BOOST_TEST(info_help.status == 0);
  BOOST_TEST(info_help.out.find("usage: sma info FILE") != std::string::npos);
  BOOST_TEST(run_sma("").status == 2);
  check_rejected("frobnicate", "unknown command 'frobnicate'");
  check_rejected("info", "the option '--input' is required");
  check_rejected("info a.off --bogus", "unrecognised option '--bogus'");
}

BOOST_AUTO_TEST_CASE(info_reports_known_topology)
{
  nlohmann::json cow = info_of(sma_test::data_path("cow.off"));
  BOOST_TEST(cow["vertices"] == 2904);
  BOOST_TEST(cow["faces"] == 5804);
  BOOST_TEST(cow["edges"] == 2904 + 5804 - 2); // Euler: V − E + F = 2
  BOOST_TEST(cow["euler_characteristic"] == 2);
  BOOST_TEST(cow["genus"] == 0);
  BOOST_TEST(cow["closed"] == true);
  BOOST_TEST(cow["manifold"] == true);
  BOOST_TEST(cow["orientable"] == true);
  BOOST_TEST(cow["components"].size() == 1u);
  BOOST_TEST(cow["boundaries"].size() == 0u);
  const double min = cow["edge_length"]["min"], mean = cow["edge_length"]["mean"],
               max = cow["edge_length"]["max"];
  BOOST_TEST((0 < min && min <= mean && mean <= max));
  const auto& box = cow["bbox"];
  double diagonal2 = 0;
  for (int i = 0; i < 3; ++i)
    diagonal2 += std::pow(double(box["max"][i]) - double(box["min"][i]), 2);
  BOOST_TEST(double(box["diagonal"]) == std::sqrt(diagonal2), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(max <= double(box["diagonal"]));

  nlohmann::json shark = info_of(sma_test::data_path("mech-holes-shark.off"));
  BOOST_TEST(shark["genus"] == 0);
  BOOST_TEST(shark["boundaries"].size() == 4u);
  for (const auto& b : shark["boundaries"])
    BOOST_TEST(double(b["length"]) > 0);

  nlohmann::json knot2 = info_of(sma_test::data_path("knot2.off"));
  BOOST_TEST(knot2["components"].size() == 2u);
  for (const auto& c : knot2["components"])
    BOOST_TEST(c["genus"] == 1);
}

BOOST_AUTO_TEST_CASE(info_triangulates_polygons_with_a_note)
{
  sma_test::write_text_file("cli_quads.obj",
                            "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
                            "f 1 2 5 4\nf 2 3 6 5\n");
  nlohmann::json info = info_of("cli_quads.obj");
  BOOST_TEST(info["faces"] == 4);
  BOOST_TEST(info["format"] == "obj");
  BOOST_REQUIRE(info["notes"].size() == 1u);
  BOOST_TEST(std::string(info["notes"][0]).find("triangulated 2") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_input_is_one_line_and_status_2)
{
  const std::string header = "OFF\n3 1 0\n";
  sma_test::write_text_file("cli_empty.off", "");
  sma_test::write_text_file("cli_garbage.off", std::string("\x89\x01garbage\xff\xfe", 11));
  sma_test::write_text_file("cli_garbage.ply", std::string("\x89PNG\x01\x02\x03", 7));
  sma_test::write_text_file("cli_truncated.off", header + "0 0 0\n1 0");
  sma_test::write_text_file("cli_no_faces.off", "OFF\n0 0 0\n");
  sma_test::write_text_file("cli_nan.off", header + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  sma_test::write_text_file("cli_inf.off", header + "0 0 0\n1 0 0\n0 1 inf\n3 0 1 2\n");
  sma_test::write_text_file("cli_nm_edge.off",
                            "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  sma_test::write_text_file("cli_nm_vertex.off",
                            "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n");
  sma_test::write_text_file("cli_orientation.off",
                            "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n");
  check_rejected("info cli_missing.off", "cannot open 'cli_missing.off'");
  check_rejected("info cli_empty.off", "the file is empty");
  check_rejected("info cli_garbage.off", "does not start with an OFF header");
  check_rejected("info cli_garbage.ply", "cannot read 'cli_garbage.ply' as ply");
  check_rejected("info cli_truncated.off", "truncated");
  check_rejected("info cli_no_faces.off", "empty mesh");
  check_rejected("info cli_nan.off", "non-finite coordinates: vertex 1 has y = nan");
  check_rejected("info cli_inf.off", "non-finite coordinates: vertex 2 has z = inf");
  check_rejected("info cli_nm_edge.off", "non-manifold edge: the edge (0, 1) is shared by 3 faces");
  check_rejected("info cli_nm_vertex.off", "non-manifold vertex");
  check_rejected("info cli_orientation.off", "inconsistent orientation");
  check_rejected("info .", "cannot read '.'");
}

BOOST_AUTO_TEST_CASE(generate_writes_surfaces_of_the_asked_topology)
{
  struct Case
  {
    std::string arguments;
    long genus;
    std::size_t boundaries;
  };
  for (const Case& c : {Case{"genus --genus 3", 3, 0}, Case{"pants", 0, 3}, Case{"torus-holes --holes 2", 1, 2},
                        Case{"cone --angle 20", 0, 1}, Case{"sphere -n 4", 0, 0}, Case{"cylinder", 0, 2},
                        Case{"genus-holes --genus 2 --holes 2", 2, 2}}) {
    BOOST_TEST_CONTEXT(c.arguments)
    {
      const Run_result r = run_sma("generate " + c.arguments + " --out cli_generated.off");
      BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
      const nlohmann::json printed = nlohmann::json::parse(r.out);
      // What is read back from the file must be what was generated.
      const nlohmann::json read = info_of("cli_generated.off");
      BOOST_TEST(read["genus"] == c.genus);
      BOOST_TEST(read["boundaries"].size() == c.boundaries);
      BOOST_TEST(read["components"].size() == 1u);
      BOOST_TEST(read["faces"] == printed["faces"]);
      BOOST_TEST(read["degenerate_faces"]["count"] == 0);
    }
  }
  check_rejected("generate klein --out x.off", "unknown surface 'klein'");
  check_rejected("generate genus --genus 0 --out x.off", "--genus 0 is out of range: it must be from 1 to 1000");
  check_rejected("generate cone --angle 95 --out x.off", "cone");
  check_rejected("generate sphere", "the option '--out' is required");
}

BOOST_AUTO_TEST_CASE(render_writes_a_png)
{
  BOOST_REQUIRE(run_sma("generate pants --out cli_pants.off").status == 0);
  const Run_result r = run_sma("render cli_pants.off --out cli_pants.png --boundaries --width 200 --height 150");
  BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  const std::string png = read_file("cli_pants.png");
  BOOST_REQUIRE(png.size() > 8u);
  BOOST_TEST(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  const nlohmann::json printed = nlohmann::json::parse(r.out);
  BOOST_TEST(printed["width"] == 200);
  check_rejected("render cli_pants.off --out x.png --width 0", "width");
  check_rejected("render cli_missing.off --out x.png", "cannot open 'cli_missing.off'");
}

BOOST_AUTO_TEST_CASE(dual_then_exact_reconstruction_gives_the_mesh_back)
{
  const std::string cow = sma_test::data_path("cow.off");
  const Run_result dual = run_sma("dual '" + cow + "' cli_cow_dual.off --exact");
  BOOST_REQUIRE_MESSAGE(dual.status == 0, dual.err);
  const nlohmann::json d = nlohmann::json::parse(dual.out);
  BOOST_TEST(d["dual"]["vertices"] == 5804); // one dual vertex per primal face
  BOOST_TEST(d["dual"]["faces"] == 2904);    // one dual face per (interior) primal vertex
  BOOST_TEST(d["dual"]["euler_characteristic"] == 2);
  const Run_result back =
      run_sma("reconstruct cli_cow_dual.off cli_cow_back.off --exact --reference '" + cow + "'");
  BOOST_REQUIRE_MESSAGE(back.status == 0, back.err);
  const nlohmann::json b = nlohmann::json::parse(back.out);
  BOOST_TEST(b["max_vertex_error"] == 0.0);
  BOOST_TEST(b["steps"] == 5804);
  const nlohmann::json info = info_of("cli_cow_back.off");
  BOOST_TEST(info["vertices"] == 2904);
  BOOST_TEST(info["genus"] == 0);
}

BOOST_AUTO_TEST_CASE(smooth_reports_and_rejects_bad_parameters)
{
  const std::string cow = sma_test::data_path("cow.off");
  for (const char* method : {"dual", "taubin", "laplacian"}) {
    BOOST_TEST_CONTEXT(method)
    {
      const Run_result r = run_sma("smooth '" + cow + "' cli_smooth.off --method " + method + " --iterations 3");
      BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
      const nlohmann::json s = nlohmann::json::parse(r.out);
      BOOST_TEST(s["vertices"] == 2904);
      BOOST_TEST(double(s["max_displacement"]) > 0);
      // Smoothing a closed convex-ish surface shrinks it.
      BOOST_TEST(double(s["volume_after"]) < double(s["volume_before"]));
    }
  }
  check_rejected("smooth '" + cow + "' x.off --method dual --lambda 1.5", "lambda = 1.5 is out of range");
  check_rejected("smooth '" + cow + "' x.off --method taubin --mu 0.5", "mu");
  check_rejected("smooth '" + cow + "' x.off --method dual --iterations 0", "iterations");
  check_rejected("smooth '" + cow + "' x.off --method bogus", "bogus");
}

BOOST_AUTO_TEST_CASE(param_writes_uvs_of_disks_and_of_surfaces_of_any_genus)
{
  const Run_result r = run_sma("param '" + sma_test::data_path("mushroom.off") +
                               "' cli_mushroom.obj --weights uniform --json cli_mushroom.json");
  BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  const std::string obj = read_file("cli_mushroom.obj");
  std::size_t texture_coordinates = 0;
  for (std::size_t at = obj.find("\nvt "); at != std::string::npos; at = obj.find("\nvt ", at + 1))
    ++texture_coordinates;
  BOOST_TEST(texture_coordinates == 2337u); // one UV per vertex of the disk
  const nlohmann::json mushroom = nlohmann::json::parse(read_file("cli_mushroom.json"));
  BOOST_TEST(double(mushroom["seconds"]) >= 0); // the time of the cut and map, a number
  const Run_result knot = run_sma("param '" + sma_test::data_path("knot1.off") + "' cli_knot.obj");
  BOOST_REQUIRE_MESSAGE(knot.status == 0, knot.err);
  BOOST_TEST(knot.out.find("\"genus\": 1") != std::string::npos);
  BOOST_TEST(knot.out.find("\"bijective\": true") != std::string::npos);
  check_rejected("param '" + sma_test::data_path("knot1.off") + "' x.obj --cut bogus", "bogus");
  check_rejected("param '" + sma_test::data_path("knot1.off") + "' x.obj --link dijkstra", "--link dijkstra");
  check_rejected("cut '" + sma_test::data_path("knot1.off") + "' --cut bogus", "bogus");
  check_rejected("cut '" + sma_test::data_path("knot1.off") + "' --roots 0", "--roots 0");
  check_rejected("cut '" + sma_test::data_path("knot1.off") + "' --cut reeb --link bogus", "bogus");
  check_rejected("param '" + sma_test::data_path("mushroom.off") + "' x.obj --weights bogus", "bogus");
}

// ---------------------------------------------------------------------------------------------
// Outputs never lose data (doc/pages/developer.md: Outputs): every file written by sma is complete or
// absent, and its doubles read back bit for bit.

namespace {

namespace fs = std::filesystem;
using Point = std::array<double, 3>;

/// A polygon mesh as an OFF file holds it, read and written here without sma or CGAL.
struct Off_mesh
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
};

/// Reads an OFF file without comments (CGAL's data set).
Off_mesh read_off(const std::string& path)
{
  std::ifstream in(path);
  std::string header;
  std::size_t vertices = 0, faces = 0, edges = 0;
  BOOST_REQUIRE_MESSAGE(in >> header >> vertices >> faces >> edges && header == "OFF", path);
  Off_mesh mesh;
  mesh.points.resize(vertices);
  for (Point& p : mesh.points)
    BOOST_REQUIRE(in >> p[0] >> p[1] >> p[2]);
  mesh.faces.resize(faces);
  for (auto& face : mesh.faces) {
    std::size_t degree = 0;
    BOOST_REQUIRE(in >> degree);
    face.resize(degree);
    for (std::size_t& v : face)
      BOOST_REQUIRE(in >> v);
  }
  return mesh;
}

/// Writes `mesh` as OFF with 17 significant digits (which read back exactly).
void write_off(const std::string& path, const Off_mesh& mesh)
{
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << mesh.points.size() << " " << mesh.faces.size() << " 0\n";
  for (const Point& p : mesh.points)
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& face : mesh.faces) {
    out << face.size();
    for (std::size_t v : face)
      out << " " << v;
    out << "\n";
  }
}

/// CGAL's `name` scaled by 1/7, written to `path`: its coordinates use all 53 bits (those of
/// CGAL's files have 6 digits, which a 6-digit writer would give back unchanged; 1/3 keeps
/// eight.off's extreme heights ±0.499314 at 6 digits).
Off_mesh full_precision_copy(const std::string& name, const std::string& path)
{
  Off_mesh mesh = read_off(sma_test::data_path(name));
  for (Point& p : mesh.points)
    for (double& x : p)
      x /= 7;
  write_off(path, mesh);
  return mesh;
}

bool same_bits(double a, double b)
{
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

/// One element of an ASCII PLY file: its property names and, per row, every number of the line.
struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<std::string> properties;
  std::vector<std::vector<double>> rows;

  std::size_t column(const std::string& property) const
  {
    const auto it = std::find(properties.begin(), properties.end(), property);
    BOOST_REQUIRE_MESSAGE(it != properties.end(), "no property " << property << " in " << name);
    return std::size_t(it - properties.begin());
  }
};

/// Reads an ASCII PLY file (its numbers with strtod, correctly rounded).
std::vector<Ply_element> read_ascii_ply(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  BOOST_REQUIRE_MESSAGE(std::getline(in, line) && line == "ply", path << " is not a PLY file");
  std::vector<Ply_element> elements;
  bool ascii = false;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string keyword, type, name;
    words >> keyword;
    if (keyword == "format") {
      words >> type;
      ascii = type == "ascii";
    } else if (keyword == "element") {
      elements.emplace_back();
      words >> elements.back().name >> elements.back().count;
    } else if (keyword == "property" && !elements.empty()) {
      words >> type;
      if (type == "list")
        words >> type >> type; // the count's and the items' types
      words >> name;
      elements.back().properties.push_back(name);
    }
  }
  BOOST_REQUIRE_MESSAGE(ascii, path << " is not ASCII PLY");
  for (Ply_element& element : elements)
    for (std::size_t i = 0; i < element.count; ++i) {
      BOOST_REQUIRE_MESSAGE(std::getline(in, line), path << " is truncated");
      std::istringstream numbers(line);
      std::vector<double> row;
      for (std::string token; numbers >> token;)
        row.push_back(std::strtod(token.c_str(), nullptr));
      element.rows.push_back(row);
    }
  return elements;
}

const Ply_element& ply_element(const std::vector<Ply_element>& elements, const std::string& name)
{
  for (const Ply_element& element : elements)
    if (element.name == name)
      return element;
  BOOST_FAIL("no element " << name);
  return elements.front();
}

/// The points of the PLY element "vertex".
std::vector<Point> ply_points(const std::vector<Ply_element>& elements)
{
  const Ply_element& vertex = ply_element(elements, "vertex");
  const std::size_t x = vertex.column("x"), y = vertex.column("y"), z = vertex.column("z");
  std::vector<Point> points;
  for (const auto& row : vertex.rows)
    points.push_back({row.at(x), row.at(y), row.at(z)});
  return points;
}

/// The points of the "v" lines of an OBJ file, in order.
std::vector<Point> obj_points(const std::string& path)
{
  std::ifstream in(path);
  std::vector<Point> points;
  for (std::string line; std::getline(in, line);)
    if (line.compare(0, 2, "v ") == 0) {
      std::istringstream numbers(line.substr(2));
      std::string x, y, z;
      numbers >> x >> y >> z;
      points.push_back({std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
                        std::strtod(z.c_str(), nullptr)});
    }
  return points;
}

/// Checks that the first `expected.size()` points of `written` are `expected`, bit for bit.
void check_same_points(const std::vector<Point>& written, const std::vector<Point>& expected)
{
  BOOST_REQUIRE(written.size() >= expected.size());
  std::size_t different = 0;
  for (std::size_t i = 0; i < expected.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k)
      different += !same_bits(written[i][k], expected[i][k]);
  BOOST_TEST(different == 0u, different << " coordinates of " << 3 * expected.size() << " differ");
}

/// The number of triangles of a PLY file whose three points are collinear (CGAL's exact predicate
/// on the doubles read back).
std::size_t flat_triangles(const std::vector<Ply_element>& ply)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const std::vector<Point> points = ply_points(ply);
  std::size_t flat = 0;
  for (const auto& face : ply_element(ply, "face").rows) {
    BOOST_REQUIRE(face.size() >= 4u);
    BOOST_REQUIRE(face[0] == 3);
    K::Point_3 corner[3];
    for (std::size_t c = 0; c < 3; ++c) {
      const Point& p = points.at(std::size_t(face[c + 1]));
      corner[c] = K::Point_3(p[0], p[1], p[2]);
    }
    flat += CGAL::collinear(corner[0], corner[1], corner[2]);
  }
  return flat;
}

/// The names in `directory`, sorted.
std::vector<std::string> entries_of(const std::string& directory)
{
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// `directory`, created empty.
void fresh_directory(const std::string& directory)
{
  fs::remove_all(directory);
  fs::create_directory(directory);
}

/// The inputs of the tests below: eight.off at full precision ("cli_fine.off", genus 2), a
/// generated disk ("cli_disk.off") and the dual of a generated sphere ("cli_sphere_dual.off").
struct Output_inputs
{
  Off_mesh fine;
  Output_inputs() : fine(full_precision_copy("eight.off", "cli_fine.off"))
  {
    BOOST_REQUIRE(run_sma("generate disk --out cli_disk.off").status == 0);
    BOOST_REQUIRE(run_sma("generate sphere -n 4 --out cli_sphere.off").status == 0);
    BOOST_REQUIRE(run_sma("dual cli_sphere.off cli_sphere_dual.off").status == 0);
  }
};

// Every command that writes files, with OUT standing for the path of one of its outputs (the
// others, if any, are not given or go to OUT_DIR, a folder that exists).
const std::vector<std::string>& writing_commands()
{
  static const std::vector<std::string> all = {
      "field cli_fine.off --out OUT.ply",
      "contours cli_fine.off --levels 3 --out OUT.ply",
      "bubbles cli_fine.off --fractions 0.05 --out OUT.ply",
      "bubbles cli_fine.off --fractions 0.05 --out OUT_DIR/labels.ply --json OUT.json",
      "query cli_fine.off 'AND [*]' --fractions 0.05 --out OUT.ply",
      "reeb cli_fine.off --field height --json OUT.json",
      "reeb cli_fine.off --field height --out OUT.obj",
      "reeb cli_fine.off --field height --out OUT_DIR/graph.obj --svg OUT.svg",
      "reeb cli_fine.off --field height --out OUT_DIR/graph.obj --png OUT.png",
      "param cli_disk.off OUT.obj",
      "param cli_disk.off OUT_DIR/uv.obj --svg OUT.svg",
      "param cli_disk.off OUT_DIR/uv.obj --json OUT.json",
      "param cli_fine.off OUT.obj",
      "param cli_fine.off OUT_DIR/uv.obj --png OUT.png",
      "cut cli_fine.off --out OUT.obj",
      "cut cli_fine.off --out OUT_DIR/cut.obj --json OUT.json",
      "cut cli_fine.off --cut reeb --png OUT.png",
      "render cli_fine.off --out OUT.png",
      "generate sphere --out OUT.off",
      "dual cli_fine.off OUT.off",
      "dual cli_fine.off OUT.off --exact",
      "smooth cli_fine.off OUT.off",
      "reconstruct cli_sphere_dual.off OUT.off",
  };
  return all;
}

/// `command` with OUT replaced by `out` and OUT_DIR by `out_dir`.
std::string with_outputs(std::string command, const std::string& out, const std::string& out_dir)
{
  const auto replace = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = command.find(from); at != std::string::npos; at = command.find(from, at + to.size()))
      command.replace(at, from.size(), to);
  };
  replace("OUT_DIR", out_dir);
  replace("OUT", out);
  return command;
}

/// The extension of the OUT of `command` (".ply" of "OUT.ply").
std::string out_extension(const std::string& command)
{
  const std::size_t at = command.find("OUT.");
  return command.substr(at + 3, command.find(' ', at) - at - 3);
}

} // namespace

BOOST_AUTO_TEST_CASE(a_full_disk_is_exit_2_with_the_reason_and_no_file, *boost::unit_test::label("write_failures"))
{
  const Output_inputs inputs;
  fresh_directory("cli_full");
  for (const std::string& command : writing_commands()) {
    // /dev/full itself for the formats chosen by option, else a link to it with the extension.
    const std::string extension = out_extension(command);
    const std::string out = "cli_full/full" + extension;
    if (!fs::exists(fs::symlink_status(out)))
      fs::create_symlink("/dev/full", out);
    const std::string run = with_outputs(command, "cli_full/full", "cli_full");
    check_rejected(run, "No space left on device", "cannot write 'cli_full/full" + extension + "'");
    // Nothing left beside the links: neither the other outputs nor a temporary file.
    BOOST_TEST_CONTEXT(run)
    {
      for (const std::string& name : entries_of("cli_full"))
        BOOST_TEST(fs::is_symlink("cli_full/" + name), name << " was left in cli_full");
    }
  }
  // The device is written to, never replaced.
  BOOST_TEST(fs::is_character_file("/dev/full"));
  check_rejected("field cli_fine.off --out /dev/full", "cannot write '/dev/full': No space left on device");
}

BOOST_AUTO_TEST_CASE(a_report_on_a_full_stdout_is_exit_2_with_the_reason)
{
  const Output_inputs inputs;
  for (const char* command : {"info cli_fine.off", "field cli_fine.off --out cli_report.ply",
                                    "reeb cli_fine.off --field height --json cli_report.json", "--help",
                                    "smooth --help"}) {
    BOOST_TEST_CONTEXT(command)
    {
      const Run_result r = run_sma(command, "", "/dev/full");
      BOOST_TEST(r.status == 2);
      BOOST_TEST(line_count(r.err) == 1u);
      BOOST_TEST(r.err == "sma: cannot write to standard output: No space left on device\n");
    }
  }
}

BOOST_AUTO_TEST_CASE(a_missing_folder_is_exit_2_and_no_file, *boost::unit_test::label("write_failures"))
{
  const Output_inputs inputs;
  fresh_directory("cli_other");
  fs::remove_all("cli_no_such_folder");
  for (const std::string& command : writing_commands()) {
    const std::string run = with_outputs(command, "cli_no_such_folder/x", "cli_other");
    check_rejected(run, "No such file or directory",
                   "cannot write 'cli_no_such_folder/x" + out_extension(command) + "'");
    BOOST_TEST(!fs::exists("cli_no_such_folder"));
    BOOST_TEST(entries_of("cli_other").empty(), "sma " << run << " left a file in cli_other");
  }
}

BOOST_AUTO_TEST_CASE(a_write_failing_midway_leaves_no_temporary_file, *boost::unit_test::label("write_failures"))
{
  // A file size limit of 512 bytes (SIGXFSZ ignored: write(2) fails with EFBIG) makes every
  // output fail after its temporary file was created and partly written.
  const Output_inputs inputs;
  const std::string limit = "trap '' XFSZ; ulimit -f 1;";
  for (const std::string& command : writing_commands()) {
    fresh_directory("cli_limited");
    const std::string run = with_outputs(command, "cli_limited/x", "cli_limited");
    check_rejected(run, "File too large", "cannot write 'cli_limited/", limit);
    BOOST_TEST(entries_of("cli_limited").empty(), "sma " << run << " left a file in cli_limited");
  }
}

BOOST_AUTO_TEST_CASE(an_output_over_an_input_is_refused_and_the_input_kept)
{
  const Output_inputs inputs;
  fs::copy_file("cli_fine.off", "cli_same.off", fs::copy_options::overwrite_existing);
  fs::remove("cli_same_link.off");
  fs::create_symlink("cli_same.off", "cli_same_link.off");
  const std::string original = read_file("cli_same.off");
  fresh_directory("cli_same_dir");
  std::vector<std::string> runs;
  for (const std::string& command : writing_commands())
    if (command.find("cli_fine.off") != std::string::npos || command.find("cli_disk.off") != std::string::npos) {
      std::string run = command;
      for (const std::string& input : {std::string("cli_fine.off"), std::string("cli_disk.off")})
        if (run.find(input) != std::string::npos)
          run.replace(run.find(input), input.size(), "cli_same.off");
      const std::string out = "OUT" + out_extension(command);
      runs.push_back(with_outputs(run.replace(run.find(out), out.size(), "cli_same.off"), "", "cli_same_dir"));
    }
  // The same file under other names, and an input that is not the first argument.
  runs.push_back("smooth cli_same.off ./cli_same.off");
  runs.push_back("dual cli_same.off cli_same_link.off");
  runs.push_back("render cli_same_link.off --out cli_same.off");
  runs.push_back("reconstruct cli_sphere_dual.off cli_same.off --reference cli_same.off");
  BOOST_TEST(runs.size() == 25u); // every writing command but generate and reconstruct, and the 4 above
  for (const std::string& run : runs) {
    check_rejected(run, "is the input file", "cli_same");
    BOOST_TEST(read_file("cli_same.off") == original, "sma " << run << " changed its input");
    BOOST_TEST(entries_of("cli_same_dir").empty(), "sma " << run << " left a file in cli_same_dir");
  }
}

BOOST_AUTO_TEST_CASE(field_and_contours_read_back_bit_for_bit)
{
  const Output_inputs inputs;
  const std::vector<Point>& points = inputs.fine.points;

  const Run_result field = run_sma("field cli_fine.off --kind height --out cli_rt_field.ply");
  BOOST_REQUIRE_MESSAGE(field.status == 0, field.err);
  const auto field_ply = read_ascii_ply("cli_rt_field.ply");
  const auto written = ply_points(field_ply);
  BOOST_TEST(written.size() == points.size()); // the field's mesh is the input's
  check_same_points(written, points);
  // The extremes printed in the JSON report are values of the file, bit for bit.
  const Ply_element& vertex = ply_element(field_ply, "vertex");
  std::vector<double> values;
  for (const auto& row : vertex.rows)
    values.push_back(row.at(vertex.column("field")));
  const nlohmann::json report = nlohmann::json::parse(field.out);
  BOOST_TEST(same_bits(*std::min_element(values.begin(), values.end()), report["min"].get<double>()));
  BOOST_TEST(same_bits(*std::max_element(values.begin(), values.end()), report["max"].get<double>()));

  // Contours at levels of 17 digits: the new vertices carry the levels exactly, the old ones
  // are the input's, and no reloaded triangle is flat (the symptom of issue 17, item 2).
  const std::array<std::string, 2> level_text = {"-0.051234567890123456", "0.038765432109876543"};
  const std::array<double, 2> levels = {std::strtod(level_text[0].c_str(), nullptr),
                                        std::strtod(level_text[1].c_str(), nullptr)};
  const Run_result contours = run_sma("contours cli_fine.off --field height --values " + level_text[0] + "," +
                                      level_text[1] + " --out cli_rt_contours.ply");
  BOOST_REQUIRE_MESSAGE(contours.status == 0, contours.err);
  const nlohmann::json printed = nlohmann::json::parse(contours.out);
  BOOST_REQUIRE(printed["contours"].size() == 2u);
  for (std::size_t k = 0; k < 2; ++k)
    BOOST_TEST(same_bits(printed["contours"][k]["value"].get<double>(), levels[k]));
  const auto ply = read_ascii_ply("cli_rt_contours.ply");
  const auto refined = ply_points(ply);
  check_same_points(refined, points);
  const Ply_element& refined_vertex = ply_element(ply, "vertex");
  const std::size_t f = refined_vertex.column("field");
  std::size_t new_vertices = 0, off_level = 0;
  for (std::size_t i = points.size(); i < refined_vertex.rows.size(); ++i) {
    ++new_vertices;
    const double value = refined_vertex.rows[i].at(f);
    off_level += !same_bits(value, levels[0]) && !same_bits(value, levels[1]);
  }
  BOOST_TEST(new_vertices == printed["new_vertices"].get<std::size_t>());
  BOOST_TEST(new_vertices > 0u);
  BOOST_TEST(off_level == 0u);
  BOOST_TEST(flat_triangles(ply) == 0u);

  // The reproduction of issue 17, item 2: with 6 digits, one reloaded triangle is flat.
  const Run_result holes = run_sma("contours '" + sma_test::data_path("holes.off") +
                                   "' --field harmonic --levels 32 --out cli_rt_holes.ply");
  BOOST_REQUIRE_MESSAGE(holes.status == 0, holes.err);
  BOOST_TEST(flat_triangles(read_ascii_ply("cli_rt_holes.ply")) == 0u);
}

BOOST_AUTO_TEST_CASE(bubbles_query_param_and_reeb_read_back_bit_for_bit)
{
  const Output_inputs inputs;
  const std::vector<Point>& points = inputs.fine.points;

  const Run_result bubbles =
      run_sma("bubbles cli_fine.off --fractions 0.05 --out cli_rt_bubbles.ply --json cli_rt_bubbles.json");
  BOOST_REQUIRE_MESSAGE(bubbles.status == 0, bubbles.err);
  BOOST_TEST(bubbles.out.empty()); // the report went to the file
  check_same_points(ply_points(read_ascii_ply("cli_rt_bubbles.ply")), points);
  BOOST_TEST(nlohmann::json::parse(read_file("cli_rt_bubbles.json"))["vertices"] == points.size());

  const Run_result query = run_sma("query cli_fine.off 'AND [*]' --fractions 0.05 --out cli_rt_query.ply");
  BOOST_REQUIRE_MESSAGE(query.status == 0, query.err);
  BOOST_TEST(nlohmann::json::parse(query.out)["matched"] == points.size()); // '*' matches every vertex
  check_same_points(ply_points(read_ascii_ply("cli_rt_query.ply")), points);

  // A disk's OBJ holds its vertices in the input's order (sma generate writes 17 digits too).
  const Run_result param = run_sma("param cli_disk.off cli_rt_param.obj --weights uniform");
  BOOST_REQUIRE_MESSAGE(param.status == 0, param.err);
  const auto disk = read_off("cli_disk.off").points;
  const auto uv_points = obj_points("cli_rt_param.obj");
  BOOST_TEST(uv_points.size() == disk.size());
  check_same_points(uv_points, disk);

  // The graph's OBJ: first the nodes, then the inner points of each arc, as in the JSON.
  const Run_result reeb = run_sma(
      "reeb cli_fine.off --field height --out cli_rt_reeb.obj --json cli_rt_reeb.json --svg cli_rt_reeb.svg");
  BOOST_REQUIRE_MESSAGE(reeb.status == 0, reeb.err);
  BOOST_TEST(fs::exists("cli_rt_reeb.mtl"));
  const nlohmann::json graph = nlohmann::json::parse(read_file("cli_rt_reeb.json"));
  std::vector<Point> expected;
  for (const auto& node : graph["nodes"])
    expected.push_back(node["position"].get<Point>());
  for (const auto& arc : graph["arcs"]) {
    const auto polyline = arc["polyline"].get<std::vector<Point>>();
    for (std::size_t k = 1; k + 1 < polyline.size(); ++k)
      expected.push_back(polyline[k]);
  }
  BOOST_TEST(expected.size() > graph["nodes"].size()); // the arcs have inner points
  const auto obj = obj_points("cli_rt_reeb.obj");
  BOOST_TEST(obj.size() == expected.size());
  check_same_points(obj, expected);
  // The SVG's pixels are a picture, but the field value in each node's title is data.
  const std::string svg = read_file("cli_rt_reeb.svg");
  std::vector<double> titled;
  for (std::size_t at = svg.find(" f="); at != std::string::npos; at = svg.find(" f=", at + 1))
    titled.push_back(std::strtod(svg.c_str() + at + 3, nullptr));
  BOOST_REQUIRE(titled.size() == graph["nodes"].size());
  std::size_t different = 0;
  for (std::size_t i = 0; i < titled.size(); ++i)
    different += !same_bits(titled[i], graph["nodes"][i]["value"].get<double>());
  BOOST_TEST(different == 0u);
}

namespace {

/// A shell prefix that limits sma's address space to 1 GB, so that a reader allocating what a
/// file announces fails instead of taking gigabytes. AddressSanitizer reserves terabytes of
/// address space for its shadow memory, so there no limit is set: its allocator refuses such an
/// allocation itself (and aborts, which fails the test as well).
std::string memory_limit()
{
#if defined(__SANITIZE_ADDRESS__)
  return "";
#else
  return "ulimit -v 1000000;";
#endif
}

/// A file of the bad-input matrix: its name, its bytes, and a fragment of the reason every
/// command that reads it must give.
struct Bad_file
{
  std::string name, bytes, reason;
};

std::string ascii_ply(const std::string& counts_and_body)
{
  return "ply\nformat ascii 1.0\n" + counts_and_body;
}

std::string little_endian_32(std::uint32_t value)
{
  std::string bytes(4, '\0');
  for (int i = 0; i < 4; ++i)
    bytes[std::size_t(i)] = char((value >> (8 * i)) & 0xff);
  return bytes;
}

/// eight.off (genus 2) with every coordinate multiplied by `scale`, as OFF text.
std::string scaled_eight(double scale)
{
  const Off_mesh eight = read_off(sma_test::data_path("eight.off"));
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << eight.points.size() << " " << eight.faces.size() << " 0\n";
  for (const Point& p : eight.points)
    off << p[0] * scale << " " << p[1] * scale << " " << p[2] * scale << "\n";
  for (const auto& f : eight.faces)
    off << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  return off.str();
}

/// A Moebius strip of 12 triangles, as OFF text: a one-sided surface no orientation fits.
std::string moebius_strip_off()
{
  const int steps = 6;
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << 2 * steps << " " << 2 * steps << " 0\n";
  for (int i = 0; i < steps; ++i) {
    const double a = 2 * M_PI * i / steps;
    for (const double w : {-0.3, 0.3})
      off << std::cos(a) * (1 + w * std::cos(a / 2)) << " " << std::sin(a) * (1 + w * std::cos(a / 2)) << " "
          << w * std::sin(a / 2) << "\n";
  }
  for (int i = 0; i < steps; ++i) {
    const int a0 = 2 * i, a1 = 2 * i + 1, j = (i + 1) % steps;
    // the last band joins the first with its two sides swapped: the half twist
    const int b0 = j != 0 ? 2 * j : 1, b1 = j != 0 ? 2 * j + 1 : 0;
    off << "3 " << a0 << " " << b0 << " " << a1 << "\n3 " << a1 << " " << b0 << " " << b1 << "\n";
  }
  return off.str();
}

/// The bad-input matrix: every class of file a reader can be given, each with its reason.
std::vector<Bad_file> bad_files()
{
  const std::string vertices3 = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face_list = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string binary_list = "element face 1\nproperty list uint int vertex_indices\nend_header\n";
  const std::string triangle = "0 0 0\n1 0 0\n0 1 0\n";
  const std::string huge = "announces";
  const std::string binary_points(36, '\0');
  return {
      {"empty.off", "", "the file is empty"},
      {"header_only.off", "OFF\n3 1 0\n", "truncated"},
      {"garbage.obj", std::string("\x89\x01garbage\xff\xfe", 11), "cannot read"},
      {"truncated.off", "OFF\n3 1 0\n0 0 0\n1 0", "truncated"},
      {"truncated.ply", ascii_ply(vertices3 + face_list + "0 0 0\n1 0 0\n"), "truncated"},
      {"truncated.stl", std::string(80, '\0') + little_endian_32(5) + std::string(60, '\0'), "announces 5 triangles"},
      {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "non-finite coordinates"},
      {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "non-finite coordinates: line 2"},
      {"inf.ply", ascii_ply(vertices3 + face_list + "0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n"), "non-finite coordinates: line 11"},
      {"nan.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 -nan 0\nvertex 0 1 0\n"
                  "endloop\nendfacet\nendsolid t\n", "non-finite coordinates: line 5"},
      {"bom.off", "\xEF\xBB\xBFOFF\n3 1 0\n" + triangle + "3 0 1 2\n", "byte-order mark"},
      {"negative.off", "OFF\n-3 1 0\n" + triangle, "are not two non-negative integers"},
      {"nan_count.off", "OFF\nnan 1 0\n" + triangle, "are not two non-negative integers"},
      {"negative.ply", ascii_ply("element vertex -1\nproperty float x\nend_header\n"), "does not give a non-negative"},
      {"huge_counts.off", "OFF\n1000000000 4000000000 0\n" + triangle + "3 0 1 2\n", huge},
      {"huge_counts.ply", ascii_ply(vertices3 + "element face 4000000000\nproperty list uchar int "
                                    "vertex_indices\nend_header\n" + triangle + "3 0 1 2\n"), huge},
      {"huge_face.off", "OFF\n3 1 0\n" + triangle + "4000000000 0 1 2\n", "face 0 announces 4000000000"},
      {"huge_face.ply", ascii_ply(vertices3 + binary_list + triangle + "4000000000 0 1 2\n"),
       "face 0 announces 4000000000"},
      {"huge_face_binary.ply", "ply\nformat binary_little_endian 1.0\n" + vertices3 + binary_list + binary_points +
                                   little_endian_32(4000000000u) + std::string(12, '\0'),
       "face 0 announces 4000000000"},
      {"non_manifold.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n",
       "non-manifold edge"},
      {"moebius.off", moebius_strip_off(), "not orientable"},
      {"tiny.off", scaled_eight(1e-300), "bounding-box diagonal"},
      {"huge.off", scaled_eight(1e300), "bounding-box diagonal"},
  };
}

// Every command that reads a mesh, with IN for its input and OUT_DIR for where it writes.
const std::vector<std::string>& reading_commands()
{
  static const std::vector<std::string> all = {
      "info IN",
      "field IN --out OUT_DIR/f.ply",
      "contours IN --levels 3 --out OUT_DIR/c.ply",
      "bubbles IN --fractions 0.05 --out OUT_DIR/b.ply --json OUT_DIR/b.json",
      "query IN 'AND [*]' --fractions 0.05 --out OUT_DIR/q.ply",
      "reeb IN --field height --json OUT_DIR/r.json --svg OUT_DIR/r.svg",
      "param IN OUT_DIR/p.obj --json OUT_DIR/p.json",
      "cut IN --out OUT_DIR/c.obj --png OUT_DIR/c.png",
      "render IN --out OUT_DIR/r.png",
      "dual IN OUT_DIR/d.off",
      "smooth IN OUT_DIR/s.off",
      "analyze IN --out OUT_DIR/report",
  };
  return all;
}

} // namespace

BOOST_AUTO_TEST_CASE(every_command_refuses_every_bad_input_in_one_line_and_writes_nothing, *boost::unit_test::label("bad_input_matrix"))
{
  fresh_directory("cli_bad");
  fresh_directory("cli_bad_out");
  fs::create_directory("cli_bad/a_directory.off");
  std::vector<Bad_file> files = bad_files();
  for (const Bad_file& file : files)
    sma_test::write_text_file("cli_bad/" + file.name, file.bytes);
  files.push_back({"missing.off", "", "cannot open 'cli_bad/missing.off': No such file or directory"});
  files.push_back({"a_directory.off", "", "it is a directory"});
  // A reader that allocates what a header announces fails under this limit instead of taking
  // gigabytes: the refusal must come from checking the counts first.
  const std::string one_gigabyte = memory_limit();
  for (const std::string& command : reading_commands())
    for (const Bad_file& file : files) {
      const bool any_size = command.rfind("info", 0) == 0; // info reports any size
      if (any_size && file.reason == "bounding-box diagonal")
        continue;
      std::string with_input = with_outputs(command, "", "cli_bad_out");
      with_input.replace(with_input.find("IN"), 2, "cli_bad/" + file.name);
      check_rejected(with_input, file.reason, "", one_gigabyte);
      BOOST_TEST(entries_of("cli_bad_out").empty(), "sma " << with_input << " left a file");
    }
}

BOOST_AUTO_TEST_CASE(info_reports_the_lengths_of_meshes_at_extreme_scales)
{
  fresh_directory("cli_scaled");
  const Off_mesh eight = read_off(sma_test::data_path("eight.off"));
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& f : eight.faces)
    for (int c = 0; c < 3; ++c) {
      const Point& p = eight.points[f[std::size_t(c)]];
      const Point& q = eight.points[f[std::size_t((c + 1) % 3)]];
      shortest = std::min(shortest, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
    }
  for (const double scale : {1e-300, 1e300}) {
    BOOST_TEST_CONTEXT("scale " << scale)
    {
      sma_test::write_text_file("cli_scaled/eight.off", scaled_eight(scale));
      const nlohmann::json info = info_of("cli_scaled/eight.off");
      BOOST_TEST(info["genus"] == 2);
      // hypot of the scaled differences: the unscaled shortest edge times the scale, to rounding
      BOOST_TEST(double(info["edge_length"]["min"]) == shortest * scale, boost::test_tools::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(options_out_of_bounds_or_malformed_are_refused_before_any_work)
{
  const Output_inputs inputs;
  const std::string in = "cli_fine.off";
  check_rejected("contours " + in + " --levels 100000", "--levels 100000 is out of range: it must be from 1 to 10000");
  check_rejected("contours " + in + " --levels 1e9", "('1e9') for option '--levels' is invalid");
  check_rejected("reeb " + in + " --levels 0", "--levels 0 is out of range");
  check_rejected("bubbles " + in + " --auto 1000", "--auto 1000 is out of range: it must be from 2 to 256");
  check_rejected("bubbles " + in + " --auto 3 --scale -1", "--scale -1 is out of range");
  check_rejected("smooth " + in + " cli_s.off --iterations -1", "--iterations -1 is out of range");
  check_rejected("smooth " + in + " cli_s.off --iterations 1000000", "it must be from 1 to 100000");
  check_rejected("generate sphere --resolution -1 --out cli_g.off", "--resolution -1 is out of range");
  check_rejected("field " + in + " --samples 0 --kind integral-geodesic", "--samples 0 is out of range");
  check_rejected("field " + in + " --kind height --direction 1,2,3,4", "--direction '1,2,3,4' has 4 values; it needs 3");
  check_rejected("field " + in + " --kind height --direction 1,,3", "--direction: an empty item");
  check_rejected("contours " + in + " --values ''", "--values: an empty item");
  check_rejected("contours " + in + " --values 0.2,inf", "'inf' is not a finite decimal number");
  check_rejected("bubbles " + in + " --radii 0.1,", "--radii: an empty item");
  check_rejected("bubbles " + in + " --radii 0x10", "'0x10' is not a finite decimal number");
  // Outputs whose extension names another format than the one written.
  check_rejected("field " + in + " --out cli_f.off", "--out 'cli_f.off': this file is written as ply");
  check_rejected("contours " + in + " --out cli_c.obj", "so its name must end in .ply (not .obj)");
  check_rejected("bubbles " + in + " --fractions 0.05 --out cli_b.off", "must end in .ply");
  check_rejected("query " + in + " 'AND [*]' --fractions 0.05 --out cli_q.stl", "must end in .ply");
  check_rejected("render " + in + " --out cli_r.jpg", "this file is written as png");
  check_rejected("cut " + in + " --out cli_c.off", "this file is written as obj");
  check_rejected("reeb " + in + " --field height --svg cli_r.png", "this file is written as svg");
  check_rejected("param cli_disk.off cli_p.off", "OUT 'cli_p.off': this file is written as obj");
  check_rejected("cut " + in + " --roots -1", "--roots -1 is out of range: it must be from 1 to 64");
  check_rejected("dual " + in + " cli_d.stl", ".stl holds only triangles and this mesh has polygonal faces");
  check_rejected("dual " + in + " cli_d.xyz", "unknown mesh file extension '.xyz'");
  for (const char* name : {"cli_s.off", "cli_g.off", "cli_f.off", "cli_c.obj", "cli_b.off", "cli_q.stl", "cli_r.jpg",
                           "cli_c.off", "cli_r.png", "cli_d.stl", "cli_d.xyz", "cli_p.off"})
    BOOST_TEST(!fs::exists(name), name << " was written");
  // No command: one line on stderr, nothing on stdout.
  check_rejected("", "no command given (see sma --help)");
}

BOOST_AUTO_TEST_CASE(every_file_the_fuzzers_broke_the_reader_with_is_refused_in_one_line)
{
  // test/fuzz/regressions: inputs on which the readers once crashed, overran a buffer, hung or
  // allocated gigabytes (doc/pages/developer.md, Fuzzing). Beside data/ in the source tree.
  const fs::path regressions = fs::path(sma_test::data_dir()).parent_path() / "test" / "fuzz" / "regressions";
  BOOST_REQUIRE_MESSAGE(fs::is_directory(regressions), regressions);
  std::size_t files = 0;
  for (const auto& folder : fs::directory_iterator(regressions))
    for (const auto& file : fs::directory_iterator(folder.path())) {
      ++files;
      check_rejected("info '" + file.path().string() + "'", "sma info: ", "", memory_limit() + " ulimit -t 20;");
    }
  BOOST_TEST(files >= 13u);
}
