// sma deform IN OUT [--segment M --patch ID | --patch-at V] [--sub K] [--small-body F] [--nodes N]
// [--range A:B] [--scale S] [--bend DEG] [--rotate DEG] [--translate X,Y,Z] [--axis X,Y,Z]
// [--pivot X,Y,Z] [--json J] [--png P] [--allow-self-intersection]: skeleton-driven deformation
// of a cone or cylinder patch, or of a sub-patch of a body split by nearest boundary (thesis
// Section 5.1), with the envelope and exact self-intersection verdicts.

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "mesh_output.h"
#include "option_values.h"
#include "output_files.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>
#include <CGAL/Surface_mesh_analysis/skeleton_deformation.h>

#include <cmath>
#include <optional>
#include <tuple>
#include <string>
#include <vector>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using nlohmann::json;
using Operation = SMA::Skeleton_operation<Kernel>;

const double degree = 3.14159265358979323846 / 180;

json point_json(const Kernel::Point_3& p) { return json::array({p.x(), p.y(), p.z()}); }

json points_json(const std::vector<Kernel::Point_3>& points)
{
  json out = json::array();
  for (const auto& p : points)
    out.push_back(point_json(p));
  return out;
}

/// The mesh the patch lives on and the patch of every face: IN itself (one patch) or the
/// refined copy of a segmentation.
struct Patches
{
  Mesh mesh;
  std::vector<std::size_t> face_patch;
  std::vector<SMA::Patch_kind> kinds;
  std::string method = "none";
};

Patches segment(const Mesh& input, const std::string& method, const std::string& direction)
{
  Patches p;
  p.method = method;
  if (method == "none") {
    p.mesh = input;
    p.face_patch.assign(input.number_of_faces(), 0);
    return p;
  }
  SMA::Segmentation_options o;
  o.method = parse_choice<SMA::Segmentation_method>("segment", method,
                                                    {{"reeb", SMA::Segmentation_method::reeb},
                                                     {"adaptive", SMA::Segmentation_method::adaptive},
                                                     {"plumber", SMA::Segmentation_method::plumber},
                                                     {"persistence", SMA::Segmentation_method::persistence},
                                                     {"curvature", SMA::Segmentation_method::curvature}});
  if (!direction.empty()) {
    if (o.method != SMA::Segmentation_method::reeb && o.method != SMA::Segmentation_method::adaptive)
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--direction: only --segment reeb and adaptive use a field");
    const auto d = parse_number_list(direction, "direction", 3);
    o.field = SMA::Segmentation_field::height;
    o.direction = {{d[0], d[1], d[2]}};
  }
  if (o.method != SMA::Segmentation_method::reeb && o.method != SMA::Segmentation_method::adaptive)
    o.radii = SMA::automatic_radii(input, 8);
  auto s = SMA::segment_into_zero_genus_patches(input, o);
  p.mesh = std::move(s.mesh);
  p.face_patch = std::move(s.face_patch);
  p.kinds = std::move(s.patch_kind);
  return p;
}

/// The vertex of the segmented mesh at the point of input vertex `v`, and a face around it.
std::pair<Mesh::Vertex_index, Mesh::Face_index> patch_at_vertex(const Mesh& input, const Patches& p, std::size_t v)
{
  if (v >= input.number_of_vertices())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--patch-at " + std::to_string(v) + ": IN has " +
                                                                 std::to_string(input.number_of_vertices()) + " vertices");
  const auto& point = input.point(Mesh::Vertex_index(Mesh::size_type(v)));
  for (auto w : p.mesh.vertices())
    if (p.mesh.point(w) == point)
      for (auto h : CGAL::halfedges_around_target(p.mesh.halfedge(w), p.mesh))
        if (!p.mesh.is_border(h))
          return {w, p.mesh.face(h)};
  throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--patch-at " + std::to_string(v) + ": the vertex has no face");
}

/// True when `w` is an inner vertex of patch `id` of `face_patch` (all its faces in the patch,
/// not on a border).
bool inner_vertex_of(const Mesh& mesh, const std::vector<std::size_t>& face_patch, Mesh::Vertex_index w, std::size_t id)
{
  for (auto h : CGAL::halfedges_around_target(mesh.halfedge(w), mesh))
    if (mesh.is_border(h) || face_patch[std::size_t(mesh.face(h))] != id)
      return false;
  return true;
}

/// The kind of patch `id`, counted on the whole mesh when unsegmented (a mesh that is no body,
/// cone or cylinder counts as a cone: the skeleton then says what it is).
SMA::Patch_kind kind_of(const Patches& p, std::size_t id)
{
  if (!p.kinds.empty())
    return p.kinds[id];
  const auto summary = SMA::topology_summary(p.mesh);
  const std::size_t b = summary.boundaries.size();
  return b >= 3 && summary.genus == 0 ? SMA::Patch_kind::body : b == 2 ? SMA::Patch_kind::cylinder : SMA::Patch_kind::cone;
}

/// The sub-patches of a split, by kind, for the messages and the report.
std::string deform_sub_patch_list(const SMA::Body_split<Kernel>& split)
{
  std::string list[3];
  for (std::size_t k = 0; k < split.kinds.size(); ++k) {
    std::string& l = list[int(split.kinds[k])];
    l += (l.empty() ? "" : ", ") + std::to_string(k);
  }
  return std::to_string(split.kinds.size()) + " sub-patches; cones: " + (list[0].empty() ? "none" : list[0]) +
         "; cylinders: " + (list[1].empty() ? "none" : list[1]) + "; small bodies: " + (list[2].empty() ? "none" : list[2]);
}

json deform_split_json(const SMA::Body_split<Kernel>& split, std::size_t sub)
{
  json kinds = json::array(), originals = json::array(), levels = json::array(), nodes = json::array();
  for (std::size_t k = 0; k < split.kinds.size(); ++k) {
    kinds.push_back(SMA::patch_kind_name(split.kinds[k]));
    originals.push_back(split.original_boundaries[k]);
    levels.push_back(split.body_nodes[split.sub_patch_node[k]].level);
  }
  for (const auto& n : split.body_nodes)
    nodes.push_back({{"point", point_json(n.point)}, {"level", n.level}, {"faces", n.faces},
                     {"parent", n.parent == SMA::no_sub_patch ? json(nullptr) : json(n.parent)}});
  return {{"body_boundaries", split.boundaries.size()},
          {"sub_patches", split.kinds.size()},
          {"sub", sub},
          {"kinds", kinds},
          {"faces", split.sub_patch_faces},
          {"boundaries", split.sub_patch_boundaries},
          {"original_boundaries", originals},
          {"levels", levels},
          {"body_nodes", nodes},
          {"split_curves", split.split_curves.size()},
          {"pinch_repairs", split.pinch_repairs}};
}

/// The patches by kind, for the message that asks for --patch.
std::string patch_list(const Patches& p)
{
  std::string list[3];
  for (std::size_t i = 0; i < p.kinds.size(); ++i) {
    std::string& l = list[int(p.kinds[i])];
    l += (l.empty() ? "" : ", ") + std::to_string(i);
  }
  return std::to_string(p.kinds.size()) + " patches; cones: " + (list[0].empty() ? "none" : list[0]) +
         "; cylinders: " + (list[1].empty() ? "none" : list[1]) + "; bodies (with --sub): " +
         (list[2].empty() ? "none" : list[2]);
}

Kernel::Vector_3 vector_option(const std::string& text, const std::string& option)
{
  const auto v = parse_number_list(text, option, 3);
  return Kernel::Vector_3(v[0], v[1], v[2]);
}

/// The node range "A:B" (inclusive) of a skeleton of `nodes` nodes; empty: all of them.
std::pair<std::size_t, std::size_t> parse_range(const std::string& text, std::size_t nodes)
{
  if (text.empty())
    return {0, nodes - 1};
  const auto colon = text.find(':');
  const auto bad = [&] {
    return SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--range " + text + ": expected A:B, two node indices with 0 <= A <= B <= " +
                                                                  std::to_string(nodes - 1) + " (--nodes " + std::to_string(nodes) + ")");
  };
  if (colon == std::string::npos)
    throw bad();
  const double a = parse_number(text.substr(0, colon), "range"), b = parse_number(text.substr(colon + 1), "range");
  if (!(a >= 0 && a <= b && b <= double(nodes - 1)) || a != std::floor(a) || b != std::floor(b))
    throw bad();
  return {std::size_t(a), std::size_t(b)};
}

/// The operations of the options, in the order scale, bend, rotate, translate.
struct Edit_options
{
  std::string range, translate, axis, pivot;
  double scale = 1, bend = 0, rotate = 0;
};

SMA::Skeleton_edit<Kernel> make_edit(const Edit_options& e, std::size_t nodes, json& report)
{
  const auto [first, last] = parse_range(e.range, nodes);
  const Kernel::Vector_3 axis = e.axis.empty() ? Kernel::Vector_3(0, 0, 0) : vector_option(e.axis, "axis");
  if (!(e.scale > 0) || !std::isfinite(e.scale))
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--scale: expected a finite positive factor");
  for (const auto& [name, value] : {std::pair<const char*, double>{"bend", e.bend}, {"rotate", e.rotate}})
    if (!(std::abs(value) <= 3600))
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, std::string("--") + name + ": expected degrees in [-3600, 3600]");
  if (e.bend != 0 && first == last)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--bend: the --range " + std::to_string(first) + ":" +
                                                                 std::to_string(last) + " has one node; a bend needs two or more");
  SMA::Skeleton_edit<Kernel> edit;
  auto add = [&](SMA::Skeleton_operation_kind kind) -> Operation& {
    Operation op;
    op.kind = kind;
    op.first = first;
    op.last = last;
    op.vector = axis;
    edit.push_back(op);
    return edit.back();
  };
  if (e.scale != 1)
    add(SMA::Skeleton_operation_kind::scale).factor = e.scale;
  if (e.bend != 0)
    add(SMA::Skeleton_operation_kind::bend).angle = e.bend * degree;
  if (e.rotate != 0) {
    Operation& op = add(SMA::Skeleton_operation_kind::rotate);
    op.angle = e.rotate * degree;
    if (!e.pivot.empty())
      op.pivot = CGAL::ORIGIN + vector_option(e.pivot, "pivot");
  } else if (!e.pivot.empty()) {
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--pivot: only with --rotate");
  }
  if (!e.translate.empty())
    add(SMA::Skeleton_operation_kind::translate).vector = vector_option(e.translate, "translate");
  report = {{"range", {first, last}},
            {"scale", e.scale},
            {"bend_degrees", e.bend},
            {"rotate_degrees", e.rotate},
            {"axis", e.axis.empty() ? json("node frame normal at the hinge") : json::array({axis.x(), axis.y(), axis.z()})},
            {"operations", edit.size()}};
  if (!e.translate.empty())
    report["translate"] = json::array({edit.back().vector.x(), edit.back().vector.y(), edit.back().vector.z()});
  return edit;
}

/// `e` (from the library, its reason starting with the C++ function's name and the patch) with
/// the reason in the terms of the command's options.
[[noreturn]] void rethrow_for_cli(const SMA::Invalid_input& e, const std::string& function, bool whole_mesh, std::size_t id,
                                  const std::string& option_label = std::string())
{
  std::string reason = e.reason();
  for (const std::string& prefix : {function + ": ", "patch " + std::to_string(id) + ": "})
    if (reason.compare(0, prefix.size(), prefix) == 0)
      reason = reason.substr(prefix.size());
  const std::string option = reason.compare(0, 17, "the centre vertex") == 0 ? "--center-vertex: "
                             : !option_label.empty()                          ? option_label
                             : whole_mesh                                     ? "IN: "
                                                                              : "--patch " + std::to_string(id) + ": ";
  const bool wrong_kind = reason.find("a skeleton needs") != std::string::npos;
  throw SMA::Invalid_input(e.kind(), option + reason +
                                         (wrong_kind && whole_mesh ? "; segment it (--segment reeb) and choose a patch (--patch)"
                                          : wrong_kind            ? "; choose a cone or cylinder patch"
                                                                  : ""));
}

/// The split of patch `id` when it is a body (three or more boundaries), else nothing; `--sub`
/// on a patch that is not a body is refused.
std::optional<SMA::Body_split<Kernel>> deform_split_if_body(const Patches& p, std::size_t id, bool whole_mesh,
                                                            double small_body, bool sub_given)
{
  if (kind_of(p, id) != SMA::Patch_kind::body) {
    if (sub_given)
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, std::string("--sub: only for a body patch (three or more boundaries); ") +
                                                                   (whole_mesh ? "IN" : "patch " + std::to_string(id)) + " is a " +
                                                                   SMA::patch_kind_name(kind_of(p, id)));
    return std::nullopt;
  }
  if (!(small_body >= 0 && small_body <= 1))
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--small-body: expected a fraction in [0, 1]");
  SMA::Body_split_options options;
  options.small_body_fraction = small_body;
  try {
    return SMA::split_body_patch(p.mesh, CGAL::make_property_map(p.face_patch), id, options);
  } catch (const SMA::Invalid_input& x) {
    rethrow_for_cli(x, "split_body_patch", whole_mesh, id);
  }
}

/// The deformed mesh, the patch tinted (and, when `face_patch` is the split of a body, its other
/// sub-patches in pale categorical colours), the edited skeleton drawn.
SMA::IO::Image picture(const Mesh& mesh, const std::vector<std::size_t>& face_patch, std::size_t patch,
                       const std::vector<Kernel::Point_3>& nodes, bool sub_patches)
{
  SMA::IO::Render_options<Mesh> options;
  options.width = 800;
  options.height = 600;
  options.face_color = [&](Mesh::Face_index f) {
    if (face_patch[std::size_t(f)] == patch)
      return SMA::IO::Rgb{235, 170, 90};
    if (sub_patches && face_patch[std::size_t(f)] != SMA::no_sub_patch) { // pale: the deformed one stands out
      const auto c = SMA::IO::categorical_color(face_patch[std::size_t(f)]);
      return SMA::IO::Rgb{std::uint8_t((c.r + 255) / 2), std::uint8_t((c.g + 255) / 2), std::uint8_t((c.b + 255) / 2)};
    }
    return SMA::IO::Rgb{200, 200, 205};
  };
  SMA::IO::Highlighted_polyline line;
  for (const auto& p : nodes)
    line.points.push_back({{p.x(), p.y(), p.z()}});
  line.width = 3;
  line.color = {30, 60, 220};
  options.polylines.push_back(line);
  options.polyline_depth_tolerance = std::numeric_limits<double>::infinity();
  return SMA::IO::render_mesh(mesh, options);
}

/// The command line of `sma deform`.
struct Deform_request
{
  std::string input, output;
  std::string method = "none", direction, json_path, png;
  long long patch = -1, patch_at = -1, center = -1, sub = -1;
  double small_body = SMA::Body_split_options().small_body_fraction;
  long long nodes = 16;
  Edit_options edit;
  bool allow_self_intersection = false;
};

// Parses and checks the command line; false when only the help was asked for.
bool parse_deform_request(const Arguments& args, Deform_request& r)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  In_out_files files_in_out("mesh file (OFF, OBJ, PLY, STL)",
                            "the deformed mesh (OFF, OBJ, PLY, STL; 17 digits or binary: doubles read back bit for bit)");
  Edit_options& e = r.edit;
  options.add_options()(
      "segment", po::value(&r.method),
      "none | reeb | adaptive | plumber | persistence | curvature: how the patch is found (default none: "
      "IN itself must be a cone, one boundary, or a cylinder, two boundaries); OUT is then the segmented "
      "mesh (IN refined along the patch boundaries) deformed")(
      "direction", po::value(&r.direction), "reeb, adaptive: segment by the height along X,Y,Z (default: the harmonic field)")(
      "patch", bounded_integer<long long>(&r.patch, 0, 1000000000, "patch"), "the patch to deform (a cone or cylinder of the segmentation)")(
      "patch-at", bounded_integer<long long>(&r.patch_at, 0, 1000000000, "patch-at"),
      "the patch containing vertex V of IN (instead of --patch); for a cone, also the centre of the circles "
      "(unless --center-vertex, or V is on the patch's boundary)")(
      "sub", bounded_integer<long long>(&r.sub, 0, 1000000000, "sub"),
      "a body patch (three or more boundaries) is split into sub-patches by nearest boundary: deform "
      "sub-patch K of the split (a cone or cylinder; numbered as the report's \"split\" lists them). With "
      "--patch-at V, default the sub-patch of V")(
      "small-body", po::value(&r.small_body)->default_value(r.small_body),
      "the split of a body: a sub-patch with three or more boundaries and less than this fraction of the "
      "body's area, in [0, 1], is a small body, kept; a larger one is split again")(
      "nodes", bounded_integer<long long>(&r.nodes, 2, 100000, "nodes")->default_value(r.nodes),
      "nodes of the skeleton, 2 to 100000, whatever the mesh's size")(
      "center-vertex", bounded_integer<long long>(&r.center, 0, 1000000000, "center-vertex"),
      "cone: centre the circles at this inner vertex (index in OUT's mesh); default the disk's centre")(
      "range", po::value(&e.range), "the skeleton nodes A:B the edit acts on (inclusive; default all). Node 0 is a cone's "
                                    "centre (its tip) and a cylinder's shorter boundary")(
      "scale", po::value(&e.scale), "multiply the sections' distances to the skeleton by S > 0")(
      "bend", po::value(&e.bend), "bend the range into an arc turning by DEG degrees about --axis, from its hinge")(
      "rotate", po::value(&e.rotate), "turn the range rigidly by DEG degrees about --axis through --pivot")(
      "translate", po::value(&e.translate), "move the range by X,Y,Z")(
      "axis", po::value(&e.axis), "the axis X,Y,Z of --bend and --rotate (default: the normal of the skeleton's frame at the hinge)")(
      "pivot", po::value(&e.pivot), "--rotate: a point X,Y,Z of the axis (default: the hinge node)")(
      "allow-self-intersection", po::bool_switch(&r.allow_self_intersection),
      "write OUT even when the deformed mesh self-intersects")(
      "json", po::value(&r.json_path), "write the report (skeleton, edit, verdicts) here")(
      "png", po::value(&r.png), "write a picture of the deformed mesh, the patch tinted, the edited skeleton in blue");
  if (!files_in_out.parse("deform", "IN OUT [--segment M --patch ID | --patch-at V] [edit options]\n\n"
                          "Skeleton-driven deformation (thesis Section 5.1). The skeleton of a cone patch joins the\n"
                          "barycenters of the images of concentric circles of its disk map; that of a cylinder the\n"
                          "barycenters of the sections t = const of its annulus map. Every vertex of the patch is\n"
                          "coded relative to the skeleton (R = Sigma + D N) and decoded after the edit: --scale,\n"
                          "--bend, --rotate, --translate, applied in that order to the nodes of --range. The hinge\n"
                          "of the range is its node next to the nodes that stay (B when A is 0 and B is not the\n"
                          "last node, A otherwise). Vertices outside the patch do not move; without an edit OUT\n"
                          "has IN's points bit for bit.\n\n"
                          "A body patch (three or more boundaries) is split into Voronoi-like sub-patches: every face goes\n"
                          "to the boundary nearest to it on the surface (borders along mesh edges), recursively until only\n"
                          "cones, cylinders and small bodies (--small-body) remain; --sub K deforms sub-patch K, and the\n"
                          "report's \"split\" lists the sub-patches (kinds, faces, the body's boundary each one holds).\n\n"
                          "Self-intersection: the thesis's envelope test (sections as spheres about the skeleton)\n"
                          "and the exact test of the deformed triangles are both reported. When the exact test finds\n"
                          "a new self-intersection, no file is written and the exit status is 2, unless\n"
                          "--allow-self-intersection. Prints the report as JSON.",
                          args, options))
    return false;
  r.input = files_in_out.input;
  r.output = files_in_out.output;
  check_outputs({{"OUT", r.output}, {"--json", r.json_path}, {"--png", r.png, "png"}}, {r.input});
  if (r.patch >= 0 && r.patch_at >= 0)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--patch and --patch-at: give one of them");
  if (r.method == "none" && (r.patch > 0 || !r.direction.empty()))
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--patch, --direction: only with --segment (without it IN is patch 0)");
  return true;
}

/// The patch to deform: patch `id` of the segmentation, or sub-patch `sub_id` of the body's split.
struct Deform_target
{
  std::size_t id = 0;
  Mesh::Vertex_index at = Mesh::null_vertex(); ///< the vertex of --patch-at
  Mesh::Face_index at_face;
  std::optional<SMA::Body_split<Kernel>> split;
  std::size_t sub_id = SMA::no_sub_patch;

  const std::vector<std::size_t>& face_map(const Patches& p) const { return split ? split->face_sub_patch : p.face_patch; }
  std::size_t skeleton_id() const { return split ? sub_id : id; }
};

// The patch of --patch or --patch-at, checked against the segmentation.
void choose_deform_patch(const Mesh& input, const Patches& patches, const Deform_request& r, Deform_target& t)
{
  if (r.patch_at >= 0) {
    std::tie(t.at, t.at_face) = patch_at_vertex(input, patches, std::size_t(r.patch_at));
    t.id = patches.face_patch[std::size_t(t.at_face)];
  } else if (r.method != "none" && r.patch < 0)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--patch or --patch-at: needed with --segment " + r.method +
                                                                 "; the segmentation has " + patch_list(patches));
  else if (r.patch >= 0)
    t.id = std::size_t(r.patch);
  if (r.method != "none" && t.id >= patches.kinds.size())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--patch " + std::to_string(t.id) +
                                                                 ": the segmentation has " + patch_list(patches));
}

// A body patch is split by nearest boundary: the sub-patch of --sub (or of --patch-at's vertex).
void choose_deform_sub_patch(const Patches& patches, const Deform_request& r, Deform_target& t)
{
  t.split = deform_split_if_body(patches, t.id, r.method == "none", r.small_body, r.sub >= 0);
  if (!t.split)
    return;
  const auto& split = *t.split;
  const std::string where = (r.method == "none" ? std::string("IN") : "--patch " + std::to_string(t.id)) + " is a body (" +
                            std::to_string(split.boundaries.size()) + " boundaries), split by nearest boundary into " +
                            deform_sub_patch_list(split);
  t.sub_id = r.sub >= 0 ? std::size_t(r.sub)
             : t.at != Mesh::null_vertex() ? split.face_sub_patch[std::size_t(t.at_face)]
                                           : SMA::no_sub_patch;
  if (t.sub_id == SMA::no_sub_patch)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--sub: needed: " + where + "; choose one with --sub K");
  if (t.sub_id >= split.kinds.size())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--sub " + std::to_string(t.sub_id) + ": " + where);
  if (split.kinds[t.sub_id] == SMA::Patch_kind::body)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--sub " + std::to_string(t.sub_id) +
                                                                 ": a small body has no skeletal line; " + where);
}

SMA::Patch_skeleton<Kernel> deform_skeleton(const Patches& patches, const Deform_target& t, const Deform_request& r)
{
  const auto& face_map = t.face_map(patches);
  SMA::Skeleton_options options;
  options.nodes = std::size_t(r.nodes);
  const SMA::Patch_kind kind = t.split ? t.split->kinds[t.sub_id] : kind_of(patches, t.id);
  if (r.center >= 0)
    options.center_vertex = std::size_t(r.center);
  else if (t.at != Mesh::null_vertex() && kind == SMA::Patch_kind::cone &&
           inner_vertex_of(patches.mesh, face_map, t.at, t.skeleton_id()))
    options.center_vertex = std::size_t(t.at); // the circles around the vertex picked
  try {
    return SMA::compute_patch_skeleton(patches.mesh, CGAL::make_property_map(face_map), t.skeleton_id(), options);
  } catch (const SMA::Invalid_input& x) {
    rethrow_for_cli(x, "compute_patch_skeleton", r.method == "none", t.skeleton_id(),
                    t.split ? "--sub " + std::to_string(t.sub_id) + ": " : std::string());
  }
}

json deform_report(const Deform_request& r, const Patches& patches, const Deform_target& t,
                   const SMA::Patch_skeleton<Kernel>& skeleton, const json& edit_report,
                   const SMA::Skeleton_deformation<Kernel>& deformation,
                   const SMA::Exact_self_intersection_verdict& exact, bool written)
{
  const auto& envelope = deformation.envelope;
  return {{"input", r.input},
          {"output", r.output},
          {"segment", r.method},
          {"patch", t.id},
          {"split", t.split ? deform_split_json(*t.split, t.sub_id) : json(nullptr)},
          {"kind", SMA::patch_kind_name(skeleton.kind)},
          {"patch_faces", skeleton.patch_faces},
          {"patch_vertices", skeleton.codes.size()},
          {"vertices", patches.mesh.number_of_vertices()},
          {"faces", patches.mesh.number_of_faces()},
          {"skeleton", {{"nodes", points_json(skeleton.nodes)},
                        {"levels", skeleton.levels},
                        {"min_radius", skeleton.min_radius},
                        {"max_radius", skeleton.max_radius},
                        {"interpolated_nodes", skeleton.interpolated_nodes}}},
          {"edit", edit_report},
          {"edited_nodes", points_json(deformation.nodes)},
          {"moved_vertices", deformation.moved_vertices},
          {"max_displacement", deformation.max_displacement},
          {"envelope", {{"self_intersects", envelope.self_intersects},
                        {"checked_pairs", envelope.checked_pairs},
                        {"colliding_pairs", envelope.colliding_pairs},
                        {"closest_nodes", {envelope.first_node, envelope.second_node}},
                        {"clearance", envelope.clearance}}},
          {"exact", {{"self_intersects", exact.self_intersects},
                     {"input_pairs", exact.input_pairs},
                     {"new_pairs", exact.new_pairs}}},
          {"written", written}};
}

// OUT, --json and --png, committed together: a failure leaves none of them.
void write_deform_outputs(const Deform_request& r, const Patches& patches, const Deform_target& t,
                          const SMA::Skeleton_deformation<Kernel>& deformation, const json& report)
{
  Mesh deformed = patches.mesh;
  for (auto v : deformed.vertices())
    deformed.point(v) = deformation.points[std::size_t(v)];
  Output_files files;
  add_mesh_file(files, r.output, "OUT", deformed);
  if (!r.json_path.empty())
    files.add_json(r.json_path, report);
  if (!r.png.empty()) {
    const auto image = picture(deformed, t.face_map(patches), t.skeleton_id(), deformation.nodes, bool(t.split));
    files.add_bytes(r.png, SMA::IO::encode_png(image));
  }
  files.commit();
}

} // namespace

int run_deform(const Arguments& args)
{
  Deform_request r;
  if (!parse_deform_request(args, r))
    return success;
  Mesh input;
  read_input_mesh(r.input, input);
  const Patches patches = segment(input, r.method, r.direction);
  Deform_target target;
  choose_deform_patch(input, patches, r, target);
  choose_deform_sub_patch(patches, r, target);
  const SMA::Patch_skeleton<Kernel> skeleton = deform_skeleton(patches, target, r);

  json edit_report;
  const auto edit = make_edit(r.edit, std::size_t(r.nodes), edit_report);
  const auto deformation = SMA::deform_patch(patches.mesh, skeleton, edit);
  const auto exact = SMA::exact_self_intersection_test(patches.mesh, deformation.points);
  const bool refused = exact.self_intersects && !r.allow_self_intersection;
  const json report = deform_report(r, patches, target, skeleton, edit_report, deformation, exact, !refused);
  if (refused) {
    print_json(report);
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "the deformed mesh self-intersects (" + std::to_string(exact.new_pairs) +
                                 " new pairs of intersecting faces); no file written (--allow-self-intersection writes it)");
  }
  write_deform_outputs(r, patches, target, deformation, report);
  print_json(report);
  return success;
}

} // namespace sma
