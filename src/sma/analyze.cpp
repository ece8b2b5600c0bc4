// sma analyze IN --out DIR [--fast]: the whole pipeline on one mesh:
// checks and topology, multi-scale bubbles, (segmentation: issue 18), harmonic field and its
// Reeb graph, cut graph, global and patch parameterizations. Each stage is timed and may fail
// on its own; DIR receives index.html (analyze_page.h), report.json, pictures, OBJ and PLYs,
// all written into a temporary directory renamed onto DIR at the end.

#include "analyze_page.h"
#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "output_files.h"
#include "parameterization_output.h"
#include "reeb_picture.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/cut_graph.h>
#include <CGAL/Surface_mesh_analysis/distortion.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>
#include <CGAL/Surface_mesh_analysis/plumber.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
#include <CGAL/Surface_mesh_analysis/shape_graph.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/IO/Color.h>
#include <CGAL/tags.h>

#include <stdio.h> // renameat2 (glibc, _GNU_SOURCE)
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Point_2 = Kernel::Point_2;

/// Exit status when the report was written but some stage failed (0 and 2 keep their meaning).
constexpr int some_stage_failed = 3;

// ------------------------------------------------------------------ settings

/// The choices of a run; --fast lowers the counts that drive the cost.
struct Settings
{
  std::string input, out;
  bool fast = false;
  int radii() const { return fast ? 3 : 5; }
  /// The most bubble centres: each costs up to a traversal of the faces (the largest automatic
  /// radius is half the diagonal), so centres x faces is kept under a budget (about 7 s, or
  /// 0.5 s with --fast, at the 2e7 per second measured on elephant.off).
  std::size_t bubble_centres(std::size_t faces) const
  {
    const double budget = fast ? 1e7 : 1.5e8;
    return std::max<std::size_t>(100, std::size_t(budget / double(std::max<std::size_t>(faces, 1))));
  }
  int reeb_levels() const { return fast ? 8 : 16; }
  /// The largest mesh Plumber runs on: it classifies every vertex at three radii per scale, each
  /// a traversal of a ball, so its cost grows as vertices x faces (1.3 s on cow.off, 5804 faces).
  std::size_t plumber_faces() const { return fast ? 8000 : 20000; }
};

/// `text` quoted for a POSIX shell when it needs it, so that the commands on the page run as shown.
std::string shell_quoted(const std::string& text)
{
  const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("/._-+,=:@%", c) != nullptr;
  });
  if (plain)
    return text;
  std::string quoted = "'";
  for (char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// ------------------------------------------------------------------ stages

/// A file of the report, kept in memory until the stage is over (a failed stage writes nothing).
struct Output
{
  std::string name, contents;
};

/// What one stage produced: its status, time, reproducing commands, pictures and numbers.
struct Stage
{
  std::string id, title;
  std::string status = "ok"; ///< ok | failed | not_available | not_applicable
  std::string reason;        ///< why it failed, is not available or does not apply
  double seconds = 0;
  std::vector<std::string> commands;
  Json images = Json::array(); ///< {"file", "caption"}
  Json results = Json::object();
  std::vector<Output> outputs;

  void add_png(const std::string& name, const SMA::IO::Image& image, const std::string& caption)
  {
    const auto bytes = SMA::IO::encode_png(image);
    outputs.push_back({name, std::string(bytes.begin(), bytes.end())});
    images.push_back({{"file", name}, {"caption", caption}});
  }

  Json to_json() const
  {
    Json files = Json::array();
    for (const auto& o : outputs)
      files.push_back(o.name);
    return {{"id", id},           {"title", title},     {"status", status},   {"reason", reason},
            {"seconds", seconds}, {"commands", commands}, {"images", images}, {"files", files},
            {"results", results}};
  }
};

/// One progress bar over all stages, on stderr when it is a terminal (as progress_bar.h): each
/// stage reports into its share of the bar, with its name after the percentage.
class Overall_progress
{
public:
  Overall_progress() : enabled_(isatty(fileno(stderr)) != 0) {}

  /// Starts a stage that covers the next `share` of the bar.
  void begin(const std::string& name, double share)
  {
    base_ += share_;
    share_ = share;
    name_ = name;
    draw(0);
  }

  /// The callback a library function of the current stage reports to; it never cancels.
  SMA::Progress_callback callback()
  {
    if (!enabled_)
      return {};
    return [this](double fraction) {
      draw(fraction);
      return true;
    };
  }

  void finish()
  {
    if (!enabled_)
      return;
    base_ = 1;
    share_ = 0;
    name_ = "done";
    draw(0);
    std::fputc('\n', stderr);
  }

private:
  void draw(double fraction)
  {
    if (!enabled_)
      return;
    const double total = std::clamp(base_ + share_ * std::clamp(fraction, 0.0, 1.0), 0.0, 1.0);
    const int percent = int(total * 100), width = 40, filled = percent * width / 100;
    std::fprintf(stderr, "\ranalyze [%s%s] %3d%% %-28s", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), percent, name_.c_str());
    std::fflush(stderr);
  }

  bool enabled_;
  double base_ = 0, share_ = 0;
  std::string name_;
};

/// Runs `body` as stage `s`, timed; an `Invalid_input` (or any other error) marks the stage
/// failed with its reason and drops what it produced, so that the other stages still run.
template <class Body>
void run_stage(Stage& s, Overall_progress& progress, double share, Body body)
{
  progress.begin(s.title, share);
  const auto start = std::chrono::steady_clock::now();
  try {
    body(s);
  } catch (const SMA::Invalid_input& e) {
    s.status = "failed";
    s.reason = e.reason();
  } catch (const std::exception& e) {
    s.status = "failed";
    s.reason = std::string("internal error: ") + e.what();
  }
  if (s.status == "failed") {
    s.outputs.clear();
    s.images = Json::array();
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// ------------------------------------------------------------------ pictures and files

SMA::IO::Render_options<Mesh> picture_options(int width = 640, int height = 480)
{
  SMA::IO::Render_options<Mesh> options;
  options.width = width;
  options.height = height;
  return options;
}

/// ASCII PLY with per-vertex colours (and a "field" value when `field` is not empty).
std::string colored_ply(Mesh mesh, const std::vector<SMA::IO::Rgb>& colors, const std::vector<double>& field)
{
  auto color = mesh.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
  for (auto v : mesh.vertices())
    color[v] = CGAL::IO::Color(colors[std::size_t(v)].r, colors[std::size_t(v)].g, colors[std::size_t(v)].b);
  if (!field.empty()) {
    auto value = mesh.add_property_map<Mesh::Vertex_index, double>("v:field").first;
    for (auto v : mesh.vertices())
      value[v] = field[std::size_t(v)];
  }
  std::ostringstream out;
  write_ascii_ply(out, mesh);
  if (!out)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "the PLY writer failed");
  return out.str();
}

/// OBJ with one texture coordinate per vertex of the cut-open `disk` (as `sma param` writes it;
/// duplicated from param.cpp's write_obj, which is local to that file).
std::string uv_obj(const Mesh& positions, const Mesh& disk, const std::vector<Point_2>& uv,
                   const std::vector<Mesh::Vertex_index>& position_of)
{
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "# sma analyze: positions, then one texture coordinate per vertex of the cut-open surface\n";
  for (auto v : positions.vertices())
    out << "v " << positions.point(v) << "\n";
  for (const auto& p : uv)
    out << "vt " << p.x() << " " << p.y() << "\n";
  for (auto f : disk.faces()) {
    out << "f";
    for (auto v : CGAL::vertices_around_face(disk.halfedge(f), disk))
      out << " " << std::size_t(position_of[std::size_t(v)]) + 1 << "/" << std::size_t(v) + 1;
    out << "\n";
  }
  return out.str();
}

/// A mapped disk (or union of disks): what the global and the patch parameterizations share.
struct Uv_map
{
  Mesh positions, disk;                   ///< the parameterized surface; it cut open
  std::vector<Point_2> uv;                ///< per vertex of `disk`
  std::vector<Mesh::Vertex_index> position_of; ///< vertex of `disk` -> vertex of `positions`
  SMA::Distortion_summary distortion;
  bool bijective = false;
};

/// The UV layout as a picture: the disk flattened at z = 0 seen from +z, faces coloured by their
/// normalised L2 stretch (viridis from 1 to 3), unlit so that colours read as the legend says.
SMA::IO::Image layout_picture(const Uv_map& m)
{
  Mesh flat = m.disk;
  for (auto v : flat.vertices())
    flat.point(v) = Kernel::Point_3(m.uv[std::size_t(v)].x(), m.uv[std::size_t(v)].y(), 0);
  const double scale = m.distortion.area_3d > 0 ? std::sqrt(std::abs(m.distortion.area_uv) / m.distortion.area_3d) : 1;
  std::vector<double> stretch(m.disk.number_of_faces(), 1);
  for (auto f : m.disk.faces()) {
    const auto h = m.disk.halfedge(f);
    const auto a = m.disk.source(h), b = m.disk.target(h), c = m.disk.target(m.disk.next(h));
    const auto d = SMA::face_distortion(m.disk.point(a), m.disk.point(b), m.disk.point(c), m.uv[std::size_t(a)],
                                        m.uv[std::size_t(b)], m.uv[std::size_t(c)]);
    stretch[std::size_t(f)] = std::isfinite(d.stretch_L2) ? d.stretch_L2 * scale : 3;
  }
  auto options = picture_options(600, 720); // room below the square layout for the colour scale
  options.camera.azimuth_degrees = 0;
  options.camera.elevation_degrees = 0;
  options.ambient = 1;
  options.color_scale.color_map = SMA::IO::viridis; // the map of scalar_color()
  options.color_scale.min_value = 1;
  options.color_scale.max_value = 3;
  options.color_scale.title = "normalised L2 stretch (3 and more: yellow)";
  options.wireframe = m.disk.number_of_faces() < 20000;
  options.wireframe_color = {90, 90, 90};
  options.wireframe_width = 0.5;
  options.face_color = [&](Mesh::Face_index f) { return SMA::IO::scalar_color(stretch[std::size_t(f)], 1, 3); };
  options.polylines = SMA::IO::boundary_polylines(flat, 1.5);
  for (auto& line : options.polylines)
    line.color = {0, 0, 0};
  return SMA::IO::render_mesh(flat, options);
}

/// The surface textured with a checkerboard through the vertex UVs of the disk.
SMA::IO::Image checkerboard_picture(const Uv_map& m, const std::vector<SMA::IO::Highlighted_polyline>& cut)
{
  std::vector<Point_2> corner(m.disk.number_of_halfedges(), Point_2(0, 0));
  for (auto h : m.disk.halfedges())
    corner[std::size_t(h)] = m.uv[std::size_t(m.disk.target(h))];
  auto options = picture_options();
  options.surface_texture = SMA::IO::checkerboard_texture(m.disk, CGAL::make_property_map(corner), 24);
  options.polylines = cut;
  return SMA::IO::render_mesh(m.disk, options); // the texture keeps `corner` by reference: used here only
}

/// Writes the files, pictures and numbers of a parameterization into stage `s`.
void add_uv_outputs(Stage& s, Uv_map& m, const std::string& prefix,
                    const std::vector<SMA::IO::Highlighted_polyline>& cut)
{
  m.distortion = SMA::distortion_summary(m.disk, CGAL::make_property_map(m.uv));
  s.results["bijective"] = m.bijective;
  s.results["vertices"] = m.disk.number_of_vertices();
  s.results["faces"] = m.disk.number_of_faces();
  s.results["distortion"] = distortion_json(m.distortion);
  if (!m.bijective)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "the map is not a bijection (" + std::to_string(m.distortion.flipped_faces) +
                                 " flipped and " + std::to_string(m.distortion.degenerate_uv_faces) +
                                 " degenerate UV faces)");
  s.outputs.push_back({prefix + ".obj", uv_obj(m.positions, m.disk, m.uv, m.position_of)});
  s.add_png(prefix + "_layout.png", layout_picture(m),
            "UV layout, faces coloured by normalised L2 stretch (viridis: 1 dark blue to 3 and more yellow)");
  s.add_png(prefix + "_checkerboard.png", checkerboard_picture(m, cut),
            "the surface textured with a checkerboard through its UVs");
}

/// The boundaries of `mesh` in black: drawn over the checkerboards so that the holes show.
std::vector<SMA::IO::Highlighted_polyline> black_boundaries(const Mesh& mesh)
{
  auto lines = SMA::IO::boundary_polylines(mesh, 2);
  for (auto& line : lines)
    line.color = {0, 0, 0};
  return lines;
}

std::vector<SMA::IO::Highlighted_polyline> cut_polylines(const SMA::Cut_graph<Kernel>& cut)
{
  auto lines = black_boundaries(cut.mesh);
  for (auto& line : cut_curve_polylines(cut.curves))
    lines.push_back(std::move(line));
  return lines;
}

// ------------------------------------------------------------------ the stages

struct Analysis
{
  Settings settings;
  Mesh mesh;
  SMA::IO::Read_report read;
  SMA::Topology_summary<Mesh> topology;
  double read_seconds = 0; ///< reading the file, counted in the checks stage
  Overall_progress progress;
  std::deque<Stage> stages; // a deque: add() keeps the references to earlier stages valid

  std::string in() const { return shell_quoted(settings.input); }

  Stage& add(const std::string& id, const std::string& title)
  {
    stages.push_back(Stage());
    stages.back().id = id;
    stages.back().title = title;
    return stages.back();
  }
};

void checks_stage(Analysis& a, Stage& s)
{
  const auto& t = a.topology;
  const auto lengths = SMA::edge_length_statistics(a.mesh);
  s.results = {{"vertices", t.vertices},
               {"edges", t.edges},
               {"faces", t.faces},
               {"components", t.components.size()},
               {"boundaries", t.boundaries.size()},
               {"euler_characteristic", t.euler_characteristic},
               {"genus", t.genus},
               {"closed", t.is_closed()},
               {"degenerate_faces", t.degenerate_faces.size()},
               {"edge_length", {{"min", lengths.min}, {"mean", lengths.mean}, {"max", lengths.max}}},
               {"notes", a.read.notes}};
  auto options = picture_options();
  options.polylines = SMA::IO::boundary_polylines(a.mesh);
  options.wireframe = t.faces < 20000;
  options.wireframe_color = {120, 120, 125};
  options.wireframe_width = 0.5;
  s.add_png("mesh.png", SMA::IO::render_mesh(a.mesh, options), "the input, each boundary in its own colour");
  s.commands = {"sma info " + a.in(), "sma render " + a.in() + " --out mesh.png --boundaries --wireframe"};
}

/// Every `step`-th vertex, at most `count` of them: a deterministic, evenly spread sample.
std::vector<Mesh::Vertex_index> sample_centres(const Mesh& mesh, std::size_t count)
{
  std::vector<Mesh::Vertex_index> centres;
  const std::size_t n = mesh.number_of_vertices(), step = (n + count - 1) / count;
  for (std::size_t i = 0; i < n; i += step)
    centres.push_back(Mesh::Vertex_index(Mesh::size_type(i)));
  return centres;
}

/// For each vertex, the nearest centre in edges (breadth-first from all centres at once): the
/// label a vertex that was not a centre is drawn with.
std::vector<std::size_t> nearest_centre(const Mesh& mesh, const std::vector<Mesh::Vertex_index>& centres)
{
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> nearest(mesh.number_of_vertices(), none);
  std::deque<Mesh::Vertex_index> queue;
  for (auto c : centres) {
    nearest[std::size_t(c)] = std::size_t(c);
    queue.push_back(c);
  }
  while (!queue.empty()) {
    const auto v = queue.front();
    queue.pop_front();
    if (mesh.halfedge(v) == Mesh::null_halfedge())
      continue;
    for (auto w : CGAL::vertices_around_target(v, mesh))
      if (nearest[std::size_t(w)] == none) {
        nearest[std::size_t(w)] = nearest[std::size_t(v)];
        queue.push_back(w);
      }
  }
  for (std::size_t v = 0; v < nearest.size(); ++v)
    if (nearest[v] == none)
      nearest[v] = centres.front(); // a component without a centre: drawn with some label
  return nearest;
}

/// Per radius, how many centres got each label of Table 2.1.
Json scales_json(const SMA::Bubble_classification& c, const std::vector<Mesh::Vertex_index>& centres)
{
  Json scales = Json::array();
  for (std::size_t i = 0; i < c.radii.size(); ++i) {
    Json counts = Json::object();
    for (auto v : centres) {
      const std::string letter(1, SMA::label_letter(c.at(std::size_t(v), i).label));
      counts[letter] = counts.value(letter, 0) + 1;
    }
    scales.push_back({{"radius", c.radii[i]}, {"labels", counts}});
  }
  return scales;
}

/// The labels of Table 2.1 with their colours, as "#rrggbb" (the page shows them as swatches).
Json label_legend()
{
  Json legend = Json::array();
  for (int k = 0; k <= int(SMA::Bubble_label::none); ++k) {
    const auto label = static_cast<SMA::Bubble_label>(k);
    const auto rgb = SMA::label_color(label);
    char colour[8];
    std::snprintf(colour, sizeof colour, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
    legend.push_back({{"letter", std::string(1, SMA::label_letter(label))}, {"name", SMA::label_name(label)},
                      {"colour", colour}});
  }
  return legend;
}

void bubbles_stage(Analysis& a, Stage& s)
{
  const int n = a.settings.radii();
  const auto radii = SMA::automatic_radii(a.mesh, n);
  const std::size_t vertices = a.mesh.number_of_vertices();
  const std::size_t most = a.settings.bubble_centres(a.mesh.number_of_faces());
  const bool sampled = vertices > most;
  const auto centres = sampled ? sample_centres(a.mesh, most)
                               : std::vector<Mesh::Vertex_index>(a.mesh.vertices().begin(), a.mesh.vertices().end());
  const auto c = SMA::classify_centers<CGAL::Parallel_if_available_tag>(
      a.mesh, radii, centres, SMA::Bubble_options(), CGAL::parameters::callback(a.progress.callback()));
  const auto nearest = nearest_centre(a.mesh, centres);

  s.results = {{"radii", radii},
               {"centres", centres.size()},
               {"sampled", sampled},
               {"sampling", sampled ? "every k-th vertex is a centre, k = " +
                                          std::to_string((vertices + centres.size() - 1) / centres.size()) +
                                          "; the others are drawn with the label of the nearest centre"
                                    : std::string("every vertex is a centre")},
               {"scales", scales_json(c, centres)}};
  const std::size_t shown = radii.size() / 2;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    std::vector<SMA::IO::Rgb> colors(vertices);
    for (std::size_t v = 0; v < vertices; ++v) {
      const auto rgb = SMA::label_color(c.at(nearest[v], i).label);
      colors[v] = {rgb[0], rgb[1], rgb[2]};
    }
    auto picture = picture_options(320, 240);
    picture.vertex_color = [&](Mesh::Vertex_index v) { return colors[std::size_t(v)]; };
    std::ostringstream caption;
    caption << "labels at radius " << radii[i] << " (scale " << i << ")";
    s.add_png("labels_" + std::to_string(i) + ".png", SMA::IO::render_mesh(a.mesh, picture), caption.str());
    if (i == shown)
      s.outputs.push_back({"labels.ply", colored_ply(a.mesh, colors, {})});
  }
  s.results["ply_scale"] = shown;
  s.results["legend"] = label_legend();
  s.commands = {"sma bubbles " + a.in() + " --auto " + std::to_string(n) + " --scale " + std::to_string(shown) +
                " --out labels.ply --json bubbles.json"};
  if (sampled)
    s.commands.push_back("# sma bubbles labels every vertex; this report blew bubbles from " +
                         std::to_string(centres.size()) + " centres of " + std::to_string(vertices));
}

/// The radii of Plumber in the report: fractions of the bounding-box diagonal around the size
/// of limbs (the automatic radii start at the shortest edge, where every wrinkle is a tube).
std::vector<double> plumber_fractions(const Settings& settings)
{
  return settings.fast ? std::vector<double>{0.03, 0.06, 0.1} : std::vector<double>{0.02, 0.04, 0.06, 0.08, 0.1, 0.12};
}

std::string joined(const std::vector<double>& values)
{
  std::ostringstream out;
  for (std::size_t i = 0; i < values.size(); ++i)
    out << (i ? "," : "") << values[i];
  return out.str();
}

/// Plumber's tubes, caps and bodies and their shape graph (Sections 2.7-2.8).
void segmentation_stage(Analysis& a, Stage& s)
{
  const auto fractions = plumber_fractions(a.settings);
  const auto radii = SMA::diagonal_fraction_radii(a.mesh, fractions);
  const auto plumber = SMA::plumber_segmentation<CGAL::Parallel_if_available_tag>(
      a.mesh, radii, SMA::Plumber_options(), CGAL::parameters::callback(a.progress.callback()));
  const auto graph = SMA::shape_graph(a.mesh, plumber);
  using Kind = SMA::Plumber_segment_kind;
  s.results = {{"radii", radii},
               {"tubes", graph.count(Kind::tube)},
               {"caps", graph.count(Kind::cap)},
               {"bodies", graph.count(Kind::body)},
               {"arcs", graph.arcs.size()},
               {"h_junctions", graph.count(SMA::Shape_graph_junction::h_junction)},
               {"t_junctions", graph.count(SMA::Shape_graph_junction::t_junction)},
               {"graph_cycles", graph.cycle_count()}};
  std::ostringstream json_text, dot_text;
  SMA::write_shape_graph_json(json_text, graph);
  SMA::write_shape_graph_dot(dot_text, graph);
  s.outputs.push_back({"shape_graph.json", json_text.str()});
  s.outputs.push_back({"shape_graph.dot", dot_text.str()});
  s.add_png("plumber.png", SMA::render_shape_graph(a.mesh, plumber, graph, picture_options()),
            "Plumber's segments (tubes, caps in dark, bodies in light grey), tube skeletons and the shape graph");
  s.commands = {"sma plumber " + a.in() + " --fractions " + joined(fractions) +
                " --json shape_graph.json --dot shape_graph.dot --png plumber.png"};
}

/// The Reeb graph over the field-coloured mesh, as `sma reeb --png` draws it.
SMA::IO::Image field_reeb_picture(const Mesh& mesh, const std::vector<double>& f, const SMA::Extended_reeb_graph<Mesh>& er)
{
  const double lo = *std::min_element(f.begin(), f.end()), hi = *std::max_element(f.begin(), f.end());
  auto options = picture_options();
  options.vertex_color = [&](Mesh::Vertex_index v) { return SMA::IO::scalar_color(f[std::size_t(v)], lo, hi); };
  return reeb_picture(mesh, options, contour_polylines(mesh, er.contours), er.graph);
}

void reeb_stage(Analysis& a, Stage& s)
{
  Mesh sliced = a.mesh; // the extended Reeb graph inserts its contours into the mesh
  auto field = sliced.add_property_map<Mesh::Vertex_index, double>("v:sma_field", 0).first;
  const auto ends = SMA::harmonic_field_between_far_vertices(sliced, field);
  std::vector<double> values(a.mesh.number_of_vertices());
  for (auto v : a.mesh.vertices())
    values[std::size_t(v)] = field[v];

  SMA::Extended_reeb_options options;
  options.level_count = a.settings.reeb_levels();
  const auto er = SMA::extended_reeb_graph(sliced, field, options, CGAL::parameters::callback(a.progress.callback()));
  const auto& g = er.graph;
  const long genus = a.topology.genus, b = long(a.topology.boundaries.size());
  s.results = {{"field", "harmonic"},
               {"minimum_vertex", std::size_t(ends.first)},
               {"maximum_vertex", std::size_t(ends.second)},
               {"method", "extended Reeb graph (slicing, Section 3.2.1)"},
               {"levels", er.levels.size()},
               {"refinement_rounds", er.refinement_rounds},
               {"regions_with_genus", er.regions_with_genus},
               {"nodes", g.nodes.size()},
               {"arcs", g.arcs.size()},
               {"minima", g.count(SMA::Reeb_node_kind::minimum)},
               {"maxima", g.count(SMA::Reeb_node_kind::maximum)},
               {"saddles", g.count(SMA::Reeb_node_kind::saddle)},
               {"cycles", g.cycle_count()},
               {"genus", genus},
               {"boundaries", b},
               // Proposition 6: g loops on a closed surface; g to 2g + b - 1 with b >= 1 boundaries
               {"expected_cycles", b == 0 ? Json::array({genus, genus}) : Json::array({genus, 2 * genus + b - 1})}};
  const long cycles = g.cycle_count();
  s.results["cycles_as_expected"] = b == 0 ? cycles == genus : (cycles >= genus && cycles <= 2 * genus + b - 1);
  std::vector<double> sliced_values(sliced.number_of_vertices());
  for (auto v : sliced.vertices())
    sliced_values[std::size_t(v)] = field[v];
  s.add_png("reeb.png", field_reeb_picture(sliced, sliced_values, er),
            "harmonic field (viridis), its level sets (white) and its Reeb graph: minima blue, maxima red, "
            "saddles green");
  std::vector<SMA::IO::Rgb> colors(values.size());
  const double lo = *std::min_element(values.begin(), values.end()), hi = *std::max_element(values.begin(), values.end());
  for (std::size_t v = 0; v < values.size(); ++v)
    colors[v] = SMA::IO::scalar_color(values[v], lo, hi);
  s.outputs.push_back({"harmonic.ply", colored_ply(a.mesh, colors, values)});
  const std::string levels = std::to_string(a.settings.reeb_levels());
  s.commands = {"sma field " + a.in() + " --kind harmonic --out harmonic.ply",
                "sma reeb " + a.in() + " --field harmonic --levels " + levels + " --png reeb.png --json reeb.json"};
}

void cut_stage(Analysis& a, Stage& s)
{
  const auto cut = SMA::compute_cut_graph(a.mesh);
  Json components = Json::array();
  for (const auto& c : cut.components)
    components.push_back({{"genus", c.genus},
                          {"boundaries", c.boundaries},
                          {"method", SMA::to_string(c.method)},
                          {"length", c.length}});
  s.results = {{"method", "loops (greedy shortest system of loops)"},
               {"cut_edges", cut.cut_edges.size()},
               {"curves", cut.curves.size()},
               {"length", cut.length},
               {"components", components}};
  auto options = picture_options();
  options.polylines = cut_polylines(cut);
  s.add_png("cut.png", SMA::IO::render_mesh(cut.mesh, options), "the cut graph on the surface, one colour per curve");
  s.commands = {"sma cut " + a.in() + " --png cut.png --json cut.json"};
}

void global_stage(Analysis& a, Stage& s)
{
  const auto r = SMA::parameterize_surface(a.mesh, SMA::Global_parameterization_options(),
                                           CGAL::parameters::callback(a.progress.callback()));
  Uv_map m;
  m.positions = r.cut.mesh;
  m.disk = r.disks;
  m.uv = r.disk_uv;
  for (std::size_t i : r.disk_to_mesh)
    m.position_of.push_back(Mesh::Vertex_index(Mesh::size_type(i)));
  m.bijective = r.bijective;
  Json charts = Json::array();
  for (std::size_t k = 0; k < r.charts.size(); ++k)
    charts.push_back({{"genus", r.cut.components[k].genus},
                      {"boundaries", r.cut.components[k].boundaries},
                      {"faces", r.charts[k].faces},
                      {"bijective", r.charts[k].bijective},
                      {"schema", r.charts[k].schema.word()},
                      {"normalized_stretch_L2", r.charts[k].distortion.normalized_stretch_L2}});
  s.results = {{"weights", "shape-preserving"}, {"border", "circle"}, {"cut_length", r.cut.length}, {"charts", charts}};
  add_uv_outputs(s, m, "surface", cut_polylines(r.cut));
  s.commands = {"sma param " + a.in() + " surface.obj --cut loops --png surface_checkerboard.png "
                "--svg surface_layout.svg --json param.json"};
}

bool is_patch(const SMA::Topology_summary<Mesh>& t)
{
  return t.genus == 0 && t.components.size() == 1 && !t.boundaries.empty();
}

void patch_stage(Analysis& a, Stage& s)
{
  Uv_map m;
  auto seams = black_boundaries(a.mesh);
  if (a.topology.boundaries.size() == 1) {
    auto uv = a.mesh.add_property_map<Mesh::Vertex_index, Point_2>("v:sma_analyze_uv").first;
    const auto r = SMA::parameterize_disk(a.mesh, uv, SMA::Convex_combination_options(),
                                          CGAL::parameters::callback(a.progress.callback()));
    m.positions = a.mesh;
    m.disk = a.mesh;
    for (auto v : a.mesh.vertices()) {
      m.uv.push_back(uv[v]);
      m.position_of.push_back(v);
    }
    a.mesh.remove_property_map(uv);
    m.bijective = r.certification.bijective;
    s.results = {{"kind", "disk"}, {"solver", r.solver}};
  } else {
    const auto r = SMA::parameterize_patch(a.mesh, SMA::Patch_options(), CGAL::parameters::callback(a.progress.callback()));
    m.positions = r.refined;
    m.disk = r.disk;
    m.uv = r.uv;
    m.position_of = r.disk_to_refined;
    m.bijective = r.bijective;
    for (std::size_t i = 0; i < r.links.size(); ++i) {
      SMA::IO::Highlighted_polyline line;
      for (const auto& p : r.links[i].polyline)
        line.points.push_back({{p.x(), p.y(), p.z()}});
      line.color = SMA::IO::categorical_color(i + 2);
      seams.push_back(std::move(line));
    }
    s.results = {{"kind", "patch (" + std::to_string(a.topology.boundaries.size()) + " boundaries joined by links)"},
                 {"links", r.links.size()},
                 {"fallback_links", r.fallback_links},
                 {"cut_length", r.cut_length},
                 {"inserted_vertices", r.inserted_vertices}};
  }
  s.results["weights"] = "shape-preserving";
  add_uv_outputs(s, m, "patch", seams);
  s.commands = {"sma param " + a.in() + " patch.obj --svg patch_layout.svg --json patch.json"};
}

// ------------------------------------------------------------------ the report directory

/// DIR, written as a whole: the files go into a fresh temporary directory beside DIR, which
/// `commit()` renames onto DIR (exchanging it atomically with a previous report); destroyed
/// without `commit()`, it removes the temporary directory, so a failure leaves DIR as it was.
class Report_directory
{
public:
  explicit Report_directory(const std::string& target) : target_(without_trailing_slashes(target))
  {
    refuse_unsafe_target();
    const fs::path parent = fs::path(target_).parent_path();
    std::string pattern = (parent.empty() ? fs::path(".") : parent) / ("." + fs::path(target_).filename().string() + ".tmp-XXXXXX");
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr)
      fail(errno == ENOENT ? "its parent directory does not exist" : std::strerror(errno));
    temporary_ = name.data();
    const mode_t mask = ::umask(0); // mkdtemp makes it private; a report is as readable as a file
    ::umask(mask);
    ::chmod(temporary_.c_str(), 0777 & ~mask);
  }

  Report_directory(const Report_directory&) = delete;
  Report_directory& operator=(const Report_directory&) = delete;

  ~Report_directory()
  {
    std::error_code ignored;
    if (!temporary_.empty())
      fs::remove_all(temporary_, ignored);
  }

  /// `text` with the temporary directory's name replaced by DIR's, for messages about its files.
  std::string as_target(std::string text) const
  {
    for (std::size_t at = text.find(temporary_); !temporary_.empty() && at != std::string::npos;
         at = text.find(temporary_, at + target_.size()))
      text.replace(at, temporary_.size(), target_);
    return text;
  }

  /// The path of the file `name` in the directory being written.
  std::string path(const std::string& name) const { return (fs::path(temporary_) / name).string(); }
  const std::string& target() const { return target_; }

  /// Puts the written directory in place of DIR; a previous report there is removed.
  void commit()
  {
    std::error_code error;
    if (fs::exists(target_, error)) {
      if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0)
        fail(std::strerror(errno));
      fs::remove_all(temporary_, error); // now the previous report
    } else if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
      fail(std::strerror(errno));
    }
    temporary_.clear();
  }

private:
  static std::string without_trailing_slashes(std::string path)
  {
    while (path.size() > 1 && path.back() == '/')
      path.pop_back();
    return path;
  }

  [[noreturn]] void fail(const std::string& reason) const
  {
    throw SMA::Invalid_input(SMA::Error_kind::unreadable_file, "cannot write '" + target_ + "': " + reason);
  }

  // Replacing DIR deletes it: only an empty directory or a previous report may be replaced.
  void refuse_unsafe_target() const
  {
    if (target_.empty())
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--out: an empty directory name");
    std::error_code error;
    const auto status = fs::symlink_status(target_, error);
    if (!fs::exists(status))
      return;
    if (!fs::is_directory(status))
      fail("it exists and is not a directory");
    const bool empty = fs::is_empty(target_, error);
    if (!empty && !fs::exists(fs::path(target_) / "report.json", error))
      fail("the directory exists and holds no report.json of an earlier 'sma analyze'; choose a new or empty "
           "directory (it would be replaced)");
  }

  std::string target_, temporary_;
};

/// Refuses an input that lies inside DIR: replacing DIR would delete it.
void refuse_input_inside(const std::string& input, const std::string& dir)
{
  std::error_code error;
  const fs::path in = fs::weakly_canonical(input, error), out = fs::weakly_canonical(dir, error);
  if (error)
    return;
  for (fs::path p = in.parent_path(); !p.empty(); p = p.parent_path()) {
    if (p == out)
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                               "--out '" + dir + "' holds the input '" + input +
                                   "': the report replaces the whole directory, choose another one");
    if (p == p.parent_path())
      break;
  }
}

std::string command_line(const Settings& s)
{
  return "sma analyze " + shell_quoted(s.input) + " --out " + shell_quoted(s.out) + (s.fast ? " --fast" : "");
}

void run_stages(Analysis& a)
{
  auto& checks = a.add("checks", "checks and topology");
  auto& bubbles = a.add("bubbles", "multi-scale bubbles");
  auto& segmentation = a.add("segmentation", "segmentation and shape graph");
  auto& reeb = a.add("reeb", "harmonic field and Reeb graph");
  auto& cut = a.add("cut", "cut graph");
  auto& global = a.add("global", "global parameterization");
  auto& patch = a.add("patch", "patch parameterization");
  run_stage(checks, a.progress, 0.05, [&](Stage& s) { checks_stage(a, s); });
  checks.seconds += a.read_seconds;
  run_stage(bubbles, a.progress, 0.25, [&](Stage& s) { bubbles_stage(a, s); });
  if (a.mesh.number_of_faces() <= a.settings.plumber_faces()) {
    run_stage(segmentation, a.progress, 0.15, [&](Stage& s) { segmentation_stage(a, s); });
  } else {
    segmentation.status = "not_applicable";
    segmentation.reason = "the mesh has " + std::to_string(a.mesh.number_of_faces()) + " faces; this report runs "
                          "Plumber (whose cost grows as vertices x faces) on meshes of at most " +
                          std::to_string(a.settings.plumber_faces()) + ": run the command below";
    segmentation.commands = {"sma plumber " + a.in() + " --fractions " + joined(plumber_fractions(a.settings)) +
                             " --json shape_graph.json --png plumber.png"};
  }
  run_stage(reeb, a.progress, 0.15, [&](Stage& s) { reeb_stage(a, s); });
  run_stage(cut, a.progress, 0.1, [&](Stage& s) { cut_stage(a, s); });
  run_stage(global, a.progress, 0.15, [&](Stage& s) { global_stage(a, s); });
  if (is_patch(a.topology)) {
    run_stage(patch, a.progress, 0.15, [&](Stage& s) { patch_stage(a, s); });
  } else {
    patch.status = "not_applicable";
    patch.reason = "the patch parameterization needs one connected surface of genus 0 with boundaries; this mesh "
                   "has genus " + std::to_string(a.topology.genus) + ", " +
                   std::to_string(a.topology.boundaries.size()) + " boundaries and " +
                   std::to_string(a.topology.components.size()) + " components";
  }
  a.progress.finish();
}

Json report_json(const Analysis& a, double seconds)
{
  Json stages = Json::array(), failed = Json::array();
  for (const auto& s : a.stages) {
    stages.push_back(s.to_json());
    if (s.status == "failed")
      failed.push_back(s.id);
  }
  return {{"format", "sma analyze report"},
          {"version", 1},
          {"input", a.settings.input},
          {"command", command_line(a.settings)},
          {"fast", a.settings.fast},
          {"mesh", Json::parse(mesh_info_json(a.settings.input, a.mesh, a.read).dump())},
          {"stages", stages},
          {"all_succeeded", failed.empty()},
          {"failed_stages", failed},
          {"seconds", seconds}};
}

const char* const analyze_usage =
    "IN --out DIR [--fast]\n\n"
    "Runs the whole analysis on the mesh IN, each stage timed: checks and topology; multi-scale\n"
    "bubbles at automatic radii (from a sample of centres when vertices x faces exceeds 1.5e8, or\n"
    "1e7 with --fast); Plumber's tubes, caps and bodies and their shape graph (meshes of at most\n"
    "20000 faces, 8000 with --fast); the harmonic field and its\n"
    "Reeb graph; the cut graph; the global parameterization; the patch parameterization of a\n"
    "genus-0 surface with boundaries. Writes DIR/index.html (one page, no network), report.json,\n"
    "the pictures, OBJs with UVs and coloured PLYs, all at once: DIR is written beside itself and\n"
    "renamed into place, replacing an earlier report (a non-empty DIR without report.json is\n"
    "refused). Prints the paths and the status of each stage as JSON.\n\n"
    "A stage that fails is reported with its reason and the others still run. Exit status: 0 no\n"
    "stage failed, 3 the report was written but some stage failed, 2 bad input or DIR not\n"
    "writable (nothing written).";

} // namespace

int run_analyze(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  Analysis a;
  options.add_options()("input", po::value(&a.settings.input)->required(), "mesh file (OFF, OBJ, PLY, STL)")(
      "out,o", po::value(&a.settings.out)->required(), "directory of the report (created or replaced)")(
      "fast", po::bool_switch(&a.settings.fast), "3 radii instead of 5, 8 Reeb levels instead of 16, bubble centres sampled above 1e7 vertices x faces");
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map values;
  if (!parse_arguments("analyze", analyze_usage, args, options, positional, values))
    return success;
  const auto start = std::chrono::steady_clock::now();
  refuse_input_inside(a.settings.input, a.settings.out);
  Report_directory dir(a.settings.out); // before the work: an unwritable DIR fails at once
  a.read = read_input_mesh(a.settings.input, a.mesh);
  a.read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  a.topology = SMA::topology_summary(a.mesh);
  run_stages(a);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Json report = report_json(a, seconds);
  try {
    Output_files files;
    for (const auto& s : a.stages)
      for (const auto& o : s.outputs)
        files.add(dir.path(o.name)) << o.contents;
    files.add(dir.path("report.json")) << report.dump(2) << "\n";
    files.add(dir.path("index.html")) << analysis_page(report);
    files.commit();
  } catch (const SMA::Invalid_input& e) { // "cannot write 'DIR/x.png': ...", not the temporary name
    throw SMA::Invalid_input(e.kind(), dir.as_target(e.reason()), e.api_hint());
  }
  dir.commit();

  Json summary = {{"index", (fs::path(dir.target()) / "index.html").string()},
                  {"report", (fs::path(dir.target()) / "report.json").string()},
                  {"all_succeeded", report["all_succeeded"]},
                  {"seconds", seconds}};
  for (const auto& s : a.stages)
    summary["stages"][s.id] = s.status;
  errno = 0;
  std::cout << summary.dump(2) << "\n";
  flush_stdout();
  return report["all_succeeded"].get<bool>() ? success : some_stage_failed;
}

} // namespace sma
