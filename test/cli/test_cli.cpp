// Tests of the sma command line: help, `sma info` on real meshes (JSON checked against known
// topology), and every class of bad input → one line on stderr and exit status 2.

#define BOOST_TEST_MODULE cli
#include <boost/test/unit_test.hpp>

#include "test_data.h"

#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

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

/// Runs `sma <arguments>` through the shell, capturing stdout and stderr.
Run_result run_sma(const std::string& arguments)
{
  const std::string command = "'" + sma_executable() + "' " + arguments +
                              " > cli_stdout.txt 2> cli_stderr.txt < /dev/null";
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

/// Bad input: exit status 2, nothing on stdout, exactly one line on stderr containing `reason`.
void check_rejected(const std::string& arguments, const std::string& reason)
{
  BOOST_TEST_CONTEXT("sma " << arguments)
  {
    const Run_result r = run_sma(arguments);
    BOOST_TEST(r.status == 2);
    BOOST_TEST(r.out.empty());
    BOOST_TEST(line_count(r.err) == 1u);
    BOOST_TEST(r.err.find(reason) != std::string::npos, "stderr was: " << r.err);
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
                        Case{"cone --angle 20", 0, 1}, Case{"sphere -n 4", 0, 0}, Case{"cylinder", 0, 2}}) {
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
  check_rejected("generate genus --genus 0 --out x.off", "genus must be at least 1");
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

BOOST_AUTO_TEST_CASE(param_writes_uvs_and_refuses_the_wrong_topology)
{
  const Run_result r = run_sma("param '" + sma_test::data_path("mushroom.off") +
                               "' cli_mushroom.obj --weights uniform --json cli_mushroom.json");
  BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  const std::string obj = read_file("cli_mushroom.obj");
  std::size_t texture_coordinates = 0;
  for (std::size_t at = obj.find("\nvt "); at != std::string::npos; at = obj.find("\nvt ", at + 1))
    ++texture_coordinates;
  BOOST_TEST(texture_coordinates == 2337u); // one UV per vertex of the disk
  check_rejected("param '" + sma_test::data_path("knot1.off") + "' x.obj", "genus 1 and 0 boundaries");
  check_rejected("param '" + sma_test::data_path("mushroom.off") + "' x.obj --weights bogus", "bogus");
}
