// Polygonal schema of a cut surface and its reduction to the canonical form (4.31) (thesis,
// Sections 4.8.2 and 4.9.2). Pure combinatorics: boundary cycles are built by hand, from words,
// from cut square grids on a torus, and at random; every topology is recomputed here from the
// edge cycle by an independent count (vertex classes of corners, boundary circles as components
// of the border edges), and canonical words are checked against the pattern of (4.31).
#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/polygonal_schema.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <numeric>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(polygonal_schema)

namespace SMA = CGAL::Surface_mesh_analysis;
using Twins = std::vector<std::size_t>;
constexpr std::size_t border = SMA::Polygonal_schema::npos;

namespace {

// ------------------------------------------------------------------ edge cycles from words
// "a:3 B1:2 a^-1:3": each token a side of k edges (default 1); lowercase first letter = glued
// (its two tokens must have the same k), uppercase = border arc. The copies of a glued side are
// paired edge by edge backwards, as the two sides of a cut path.
Twins twins_of_word(const std::string& text)
{
  std::istringstream in(text);
  std::string token;
  Twins twin;
  std::map<std::string, std::pair<std::size_t, std::size_t>> first_copy; // name -> (start, k)
  while (in >> token) {
    std::size_t k = 1;
    const std::size_t colon = token.find(':');
    if (colon != std::string::npos) {
      k = std::stoul(token.substr(colon + 1));
      token = token.substr(0, colon);
    }
    const std::size_t hat = token.find("^-1");
    const std::string name = token.substr(0, hat);
    if (std::isupper(static_cast<unsigned char>(name[0]))) {
      twin.insert(twin.end(), k, border);
      continue;
    }
    auto it = first_copy.find(name);
    if (it == first_copy.end()) {
      first_copy.emplace(name, std::make_pair(twin.size(), k));
      twin.insert(twin.end(), k, border); // filled by the second copy
      continue;
    }
    BOOST_REQUIRE_EQUAL(it->second.second, k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t other = it->second.first + (k - 1 - j);
      twin[other] = twin.size();
      twin.push_back(other);
    }
    first_copy.erase(it);
  }
  BOOST_REQUIRE_MESSAGE(first_copy.empty(), "a glued side of the test word has no copy");
  return twin;
}

// ------------------------------------------------------------------ independent topology
struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

struct Topology
{
  long chi = 0;
  std::size_t genus = 0, boundaries = 0;
};

// Edge-level gluing of the cycle: vertices = corners modulo the identifications, boundary
// circles = connected components of the graph of border edges on those vertices.
Topology topology_of_edges(const Twins& twin)
{
  const std::size_t n = twin.size();
  Union_find corners(n);
  std::size_t glued = 0, border_edges = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (twin[i] == border) {
      ++border_edges;
      continue;
    }
    ++glued;
    corners.unite(i, (twin[i] + 1) % n);
    corners.unite((i + 1) % n, twin[i]);
  }
  std::size_t vertices = 0;
  for (std::size_t c = 0; c < n; ++c)
    vertices += corners.find(c) == c;
  Union_find circles(n);
  std::set<std::size_t> on_border;
  for (std::size_t i = 0; i < n; ++i)
    if (twin[i] == border) {
      circles.unite(corners.find(i), corners.find((i + 1) % n));
      on_border.insert(corners.find(i));
    }
  std::set<std::size_t> circle_ids;
  for (std::size_t v : on_border)
    circle_ids.insert(circles.find(v));
  Topology t;
  t.chi = static_cast<long>(vertices) - static_cast<long>(glued / 2 + border_edges) + 1;
  t.boundaries = circle_ids.size();
  const long twice_genus = 2 - t.chi - static_cast<long>(t.boundaries);
  BOOST_REQUIRE(twice_genus >= 0 && twice_genus % 2 == 0);
  t.genus = static_cast<std::size_t>(twice_genus / 2);
  return t;
}

// The edge cycle of a schema whose sides are single edges (a canonical schema, a step).
Twins twins_of_sides(const SMA::Polygonal_schema& s)
{
  Twins twin(s.sides.size(), border);
  std::map<std::size_t, std::size_t> seen;
  for (std::size_t k = 0; k < s.sides.size(); ++k) {
    if (s.sides[k].border)
      continue;
    auto [it, inserted] = seen.emplace(s.sides[k].label, k);
    if (!inserted) {
      twin[k] = it->second;
      twin[it->second] = k;
    }
  }
  return twin;
}

void check_topology(const SMA::Polygonal_schema& s, const Topology& t)
{
  BOOST_TEST(s.euler_characteristic == t.chi);
  BOOST_TEST(s.genus == t.genus);
  BOOST_TEST(s.boundaries == t.boundaries);
}

// ------------------------------------------------------------------ properties of a schema
// The sides partition the cycle, glued sides pair edge by edge backwards (so the sides give back
// the input exactly), and no two consecutive sides could be one.
void check_sides_of_cycle(const SMA::Polygonal_schema& s, const Twins& twin)
{
  const std::size_t n = twin.size();
  std::size_t total = 0;
  Twins rebuilt(n, border);
  std::map<std::size_t, std::vector<std::size_t>> sides_of_label;
  for (std::size_t k = 0; k < s.sides.size(); ++k) {
    total += s.sides[k].edge_count;
    sides_of_label[s.sides[k].label].push_back(k);
    if (k + 1 < s.sides.size())
      BOOST_TEST((s.sides[k].first_edge + s.sides[k].edge_count) % n == s.sides[k + 1].first_edge);
  }
  BOOST_TEST(total == n);
  for (const auto& [label, sides] : sides_of_label) {
    const SMA::Schema_side& first = s.sides[sides.front()];
    if (first.border) {
      BOOST_TEST(sides.size() == 1u);
      continue;
    }
    BOOST_REQUIRE(sides.size() == 2u);
    const SMA::Schema_side& second = s.sides[sides.back()];
    BOOST_TEST(!first.inverse);
    BOOST_TEST(second.inverse);
    BOOST_REQUIRE(first.edge_count == second.edge_count);
    for (std::size_t j = 0; j < first.edge_count; ++j) {
      const std::size_t e = (first.first_edge + j) % n;
      const std::size_t f = (second.first_edge + first.edge_count - 1 - j) % n;
      rebuilt[e] = f;
      rebuilt[f] = e;
    }
  }
  BOOST_TEST(rebuilt == twin, "the sides give back the input cycle");
  for (std::size_t k = 0; k < s.sides.size() && s.sides.size() > 1; ++k) {
    const SMA::Schema_side& a = s.sides[k];
    const std::size_t last = (a.first_edge + a.edge_count - 1) % n, next = (last + 1) % n;
    const bool both_border = twin[last] == border && twin[next] == border;
    const bool same_run = twin[last] != border && twin[next] != border &&
                          twin[next] == (twin[last] + n - 1) % n && twin[last] != next;
    BOOST_TEST(!(both_border || same_run), "side " << k << " is not maximal");
  }
}

// The pattern of (4.31): g blocks "p q p^-1 q^-1" then b groups "x B x^-1", labels all distinct,
// first copies direct; the sphere "x x^-1" and the disk "B" as degenerate forms.
void check_canonical_form(const SMA::Polygonal_schema& c, std::size_t g, std::size_t b)
{
  const auto& s = c.sides;
  BOOST_TEST(c.genus == g);
  BOOST_TEST(c.boundaries == b);
  if (g == 0 && b == 0) {
    BOOST_REQUIRE(s.size() == 2u);
    BOOST_TEST((!s[0].border && !s[0].inverse && s[1].label == s[0].label && s[1].inverse));
    return;
  }
  if (g == 0 && b == 1) {
    BOOST_REQUIRE(s.size() == 1u);
    BOOST_TEST(s[0].border);
    return;
  }
  BOOST_REQUIRE(s.size() == 4 * g + 3 * b);
  std::set<std::size_t> labels;
  auto direct = [&](std::size_t k) { return !s[k].border && !s[k].inverse; };
  auto inverse_of = [&](std::size_t k, std::size_t of) {
    return !s[k].border && s[k].inverse && s[k].label == s[of].label;
  };
  for (std::size_t h = 0; h < g; ++h) {
    const std::size_t k = 4 * h;
    BOOST_TEST((direct(k) && direct(k + 1) && inverse_of(k + 2, k) && inverse_of(k + 3, k + 1)),
               "handle " << h << " of " << c.word());
    labels.insert(s[k].label);
    labels.insert(s[k + 1].label);
  }
  for (std::size_t i = 0; i < b; ++i) {
    const std::size_t k = 4 * g + 3 * i;
    BOOST_TEST((direct(k) && s[k + 1].border && inverse_of(k + 2, k)),
               "group " << i << " of " << c.word());
    labels.insert(s[k].label);
    labels.insert(s[k + 1].label);
  }
  BOOST_TEST(labels.size() == 2 * g + 2 * b);
}

// Reduces with the trace: every step glues to the input's surface (its own topology and the
// independent count on its edge cycle), the last is canonical_schema() and has the (4.31) form.
SMA::Polygonal_schema check_reduction(const SMA::Polygonal_schema& s, const Topology& t)
{
  const std::vector<SMA::Schema_reduction_step> steps = SMA::canonical_schema_reduction(s);
  BOOST_REQUIRE(steps.size() >= 2u);
  BOOST_TEST((steps.front().operation == SMA::Schema_operation::initial));
  BOOST_TEST((steps.back().operation == SMA::Schema_operation::relabel));
  BOOST_TEST(steps.front().schema.word() == s.word());
  bool all_same = true;
  for (const SMA::Schema_reduction_step& step : steps) {
    const Topology u = topology_of_edges(twins_of_sides(step.schema));
    const bool same = step.schema.euler_characteristic == t.chi && step.schema.genus == t.genus &&
                      step.schema.boundaries == t.boundaries && u.chi == t.chi &&
                      u.genus == t.genus && u.boundaries == t.boundaries;
    BOOST_TEST(same, "after '" << step.description << "': " << step.schema.word());
    all_same = all_same && same;
  }
  BOOST_TEST(all_same);
  const SMA::Polygonal_schema c = SMA::canonical_schema(s);
  BOOST_TEST(c.word() == steps.back().schema.word());
  check_topology(c, t);
  check_canonical_form(c, t.genus, t.boundaries);
  BOOST_TEST(SMA::canonical_schema(c).word() == c.word(), "the canonical form is a fixed point");
  return c;
}

// The whole chain on one input cycle.
SMA::Polygonal_schema check_cycle(const Twins& twin, SMA::Polygonal_schema* schema_out = nullptr)
{
  const Topology t = topology_of_edges(twin);
  const SMA::Polygonal_schema s = SMA::polygonal_schema(twin);
  check_topology(s, t);
  check_sides_of_cycle(s, twin);
  if (schema_out)
    *schema_out = s;
  return check_reduction(s, t);
}

// ------------------------------------------------------------------ cut square grids on a torus
// An m x m grid of squares on the torus, some squares removed (holes), cut along `cut` edges
// (ids: horizontal (i, j) -> i + m j, vertical -> m^2 + i + m j). Walks the boundary of the cut
// surface as a disk would be walked: halfedges of cut or border edges, chained around vertices.
struct Torus_grid
{
  std::size_t m;
  std::set<std::size_t> holes; // face ids i + m j

  std::size_t face(std::size_t i, std::size_t j) const { return i % m + m * (j % m); }
  // Halfedge k of face (i, j) counter-clockwise: bottom, right, top, left.
  std::size_t edge(std::size_t f, int k) const
  {
    const std::size_t i = f % m, j = f / m;
    switch (k) {
      case 0: return i + m * j;
      case 1: return m * m + (i + 1) % m + m * j;
      case 2: return i + m * ((j + 1) % m);
      default: return m * m + i + m * j;
    }
  }
  std::size_t neighbour(std::size_t f, int k) const
  {
    const std::size_t i = f % m, j = f / m;
    switch (k) {
      case 0: return face(i, j + m - 1);
      case 1: return face(i + 1, j);
      case 2: return face(i, j + 1);
      default: return face(i + m - 1, j);
    }
  }
  bool is_hole(std::size_t f) const { return holes.count(f) > 0; }
  bool on_border(std::size_t f, int k) const { return is_hole(neighbour(f, k)); }

  // The boundary cycle of the surface cut along `cut` and its twins; requires the cut surface
  // to be a disk (one boundary cycle covering every cut and border halfedge).
  Twins cut_cycle(const std::set<std::size_t>& cut) const
  {
    auto on_boundary = [&](std::size_t f, int k) { return on_border(f, k) || cut.count(edge(f, k)); };
    std::vector<std::pair<std::size_t, int>> cycle;
    std::size_t start_face = 0;
    int start_k = 0;
    auto starts_here = [&] { return !is_hole(start_face) && on_boundary(start_face, start_k); };
    while (start_face < m * m && !starts_here())
      if (++start_k == 4) {
        start_k = 0;
        ++start_face;
      }
    BOOST_REQUIRE(start_face < m * m);
    std::size_t f = start_face;
    int k = start_k;
    do {
      cycle.emplace_back(f, k);
      k = (k + 1) % 4;
      while (!on_boundary(f, k)) { // cross to the neighbour and turn around the vertex
        const std::size_t g = neighbour(f, k);
        k = (k + 2) % 4;
        f = g;
        k = (k + 1) % 4;
      }
    } while (!(f == start_face && k == start_k) && cycle.size() <= 8 * m * m);
    std::size_t halfedges_on_boundary = 0;
    for (std::size_t g = 0; g < m * m; ++g)
      for (int q = 0; q < 4 && !is_hole(g); ++q)
        halfedges_on_boundary += on_boundary(g, q);
    BOOST_REQUIRE_EQUAL(cycle.size(), halfedges_on_boundary); // the cut surface is a disk
    Twins twin(cycle.size(), border);
    std::map<std::size_t, std::size_t> position_of_edge;
    for (std::size_t p = 0; p < cycle.size(); ++p) {
      const auto [g, q] = cycle[p];
      if (on_border(g, q))
        continue;
      auto [it, inserted] = position_of_edge.emplace(edge(g, q), p);
      if (!inserted) {
        twin[p] = it->second;
        twin[it->second] = p;
      }
    }
    return twin;
  }

  // The cut of a spanning tree of the dual graph: every edge its tree does not cross (and that
  // is not on the border), so long dangling paths remain in the cut.
  std::set<std::size_t> cotree_cut() const
  {
    std::set<std::size_t> crossed;
    std::vector<bool> seen(m * m, false);
    std::queue<std::size_t> queue;
    std::size_t root = 0;
    while (is_hole(root))
      ++root;
    queue.push(root);
    seen[root] = true;
    while (!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop();
      for (int k = 0; k < 4; ++k) {
        const std::size_t g = neighbour(f, k);
        if (!is_hole(g) && !seen[g]) {
          seen[g] = true;
          crossed.insert(edge(f, k));
          queue.push(g);
        }
      }
    }
    std::set<std::size_t> cut;
    for (std::size_t f = 0; f < m * m; ++f)
      for (int k = 0; k < 4 && !is_hole(f); ++k)
        if (!on_border(f, k) && !crossed.count(edge(f, k)))
          cut.insert(edge(f, k));
    return cut;
  }

  // Row 0 and column 0: a meridian and a longitude through one vertex.
  std::set<std::size_t> meridian_longitude_cut() const
  {
    std::set<std::size_t> cut;
    for (std::size_t i = 0; i < m; ++i) {
      cut.insert(i);         // horizontal edge (i, 0)
      cut.insert(m * m + m * i); // vertical edge (0, i)
    }
    return cut;
  }
};

} // namespace

// ================================================================== known answers
BOOST_AUTO_TEST_CASE(torus_from_square_grid_cut_along_meridian_and_longitude)
{
  for (std::size_t m = 1; m <= 5; ++m) {
    const Torus_grid grid{m, {}};
    const Twins twin = grid.cut_cycle(grid.meridian_longitude_cut());
    BOOST_TEST(twin.size() == 4 * m);
    SMA::Polygonal_schema s;
    const SMA::Polygonal_schema c = check_cycle(twin, &s);
    BOOST_TEST(s.word() == "a b a^-1 b^-1");
    BOOST_TEST(s.euler_characteristic == 0);
    BOOST_TEST(s.genus == 1u);
    for (const SMA::Schema_side& side : s.sides)
      BOOST_TEST(side.edge_count == m);
    BOOST_TEST(c.word() == "a b a^-1 b^-1");
  }
}

BOOST_AUTO_TEST_CASE(torus_cut_along_a_dual_spanning_tree_is_redundant_and_reduces)
{
  // The cut of a dual spanning tree keeps every dangling path: many folds "x x^-1".
  for (std::size_t m = 2; m <= 6; ++m) {
    const Torus_grid grid{m, {}};
    SMA::Polygonal_schema s;
    const SMA::Polygonal_schema c = check_cycle(grid.cut_cycle(grid.cotree_cut()), &s);
    BOOST_TEST(s.genus == 1u);
    BOOST_TEST(s.boundaries == 0u);
    if (m >= 3)
      BOOST_TEST(s.sides.size() > 4u, "the tree-cotree schema has redundant sides: " << s.word());
    BOOST_TEST(c.word() == "a b a^-1 b^-1");
  }
}

BOOST_AUTO_TEST_CASE(torus_with_holes_cut_along_a_dual_spanning_tree)
{
  // Removed squares that share no vertex are separate boundaries.
  const Torus_grid one{5, {6}}, two{5, {6, 18}}, three{6, {0, 14, 28}};
  const SMA::Polygonal_schema c1 = check_cycle(one.cut_cycle(one.cotree_cut()));
  BOOST_TEST(c1.genus == 1u);
  BOOST_TEST(c1.boundaries == 1u);
  BOOST_TEST(c1.word() == "a b a^-1 b^-1 c B1 c^-1");
  const SMA::Polygonal_schema c2 = check_cycle(two.cut_cycle(two.cotree_cut()));
  BOOST_TEST(c2.word() == "a b a^-1 b^-1 c B1 c^-1 d B2 d^-1");
  const SMA::Polygonal_schema c3 = check_cycle(three.cut_cycle(three.cotree_cut()));
  BOOST_TEST(c3.genus == 1u);
  BOOST_TEST(c3.boundaries == 3u);
  BOOST_TEST(c3.sides.size() == 13u);
}

BOOST_AUTO_TEST_CASE(genus_two_octagon)
{
  const Twins twin = twins_of_word("a:2 b:3 a^-1:2 b^-1:3 c d:4 c^-1 d^-1:4");
  SMA::Polygonal_schema s;
  const SMA::Polygonal_schema c = check_cycle(twin, &s);
  BOOST_TEST(s.word() == "a b a^-1 b^-1 c d c^-1 d^-1");
  BOOST_TEST(s.euler_characteristic == -2);
  BOOST_TEST(s.genus == 2u);
  BOOST_TEST(s.sides[1].edge_count == 3u);
  BOOST_TEST(s.sides[1].first_edge == 2u);
  BOOST_TEST(c.word() == "a b a^-1 b^-1 c d c^-1 d^-1");
}

BOOST_AUTO_TEST_CASE(sphere_cut_along_a_path_is_two_sides)
{
  for (std::size_t k = 1; k <= 6; ++k) {
    Twins twin(2 * k);
    for (std::size_t i = 0; i < 2 * k; ++i)
      twin[i] = 2 * k - 1 - i; // e1 .. ek ek^-1 .. e1^-1
    SMA::Polygonal_schema s;
    const SMA::Polygonal_schema c = check_cycle(twin, &s);
    BOOST_TEST(s.word() == "a a^-1", "two folds, at the two tips of the path");
    BOOST_TEST(s.sides[0].edge_count == k);
    BOOST_TEST(s.euler_characteristic == 2);
    BOOST_TEST(c.word() == "a a^-1");
  }
}

BOOST_AUTO_TEST_CASE(disk_is_its_border_arc)
{
  SMA::Polygonal_schema s;
  BOOST_TEST(check_cycle(Twins(5, border), &s).word() == "B1");
  BOOST_TEST(s.sides.size() == 1u);
  BOOST_TEST(s.sides[0].edge_count == 5u);
  BOOST_TEST(s.euler_characteristic == 1);
  // A disk cut along a path from its border: B1 a a^-1, and the fold a^-1 .. a around B1.
  BOOST_TEST(check_cycle(twins_of_word("B1:3 a:2 a^-1:2"), &s).word() == "B1");
  BOOST_TEST(s.word() == "B1 a a^-1");
}

BOOST_AUTO_TEST_CASE(cut_graph_without_bifurcations_has_4b_minus_4_sides)
{
  // gamma1 Gamma1 gamma2' Gamma2 ... gamma_{b-1}' Gamma_{b-1} gamma_b Gamma_{b-1}^-1
  // gamma_{b-1}'' ... gamma2'' Gamma1^-1 (thesis, 4.9.2; its Gamma_b gamma_b' is a misprint for
  // Gamma_{b-1} gamma_b: b - 1 link paths join b boundaries).
  for (std::size_t b = 2; b <= 5; ++b) {
    std::string word = "C1:3";
    for (std::size_t i = 1; i + 1 <= b - 1; ++i)
      word += " l" + std::to_string(i) + ":2 C" + std::to_string(i + 1) + "p:" + std::to_string(i + 1);
    word += " l" + std::to_string(b - 1) + ":2 Cb:4";
    for (std::size_t i = b - 1; i >= 1; --i) {
      word += " l" + std::to_string(i) + "^-1:2";
      if (i >= 2)
        word += " C" + std::to_string(i) + "q:1";
    }
    SMA::Polygonal_schema s;
    const SMA::Polygonal_schema c = check_cycle(twins_of_word(word), &s);
    BOOST_TEST(s.sides.size() == 4 * b - 4, word << " -> " << s.word());
    BOOST_TEST(s.genus == 0u);
    BOOST_TEST(s.boundaries == b);
    BOOST_TEST(s.euler_characteristic == 2 - static_cast<long>(b));
    BOOST_TEST(c.sides.size() == 3 * b);
  }
  SMA::Polygonal_schema s;
  check_cycle(twins_of_word("C1 l1 C2p l2 C3 l2^-1 C2q l1^-1"), &s);
  BOOST_TEST(s.word() == "B1 a B2 b B3 b^-1 B4 a^-1");
}

BOOST_AUTO_TEST_CASE(cut_graph_with_a_source_point)
{
  // The thesis's word with p on gamma1: gamma1 Gamma1 gamma2 Gamma1^-1 Gamma2 gamma3 Gamma2^-1 ...
  // Gamma_{b-1} gamma_b Gamma_{b-1}^-1. Counted side by side it has 1 + 3(b - 1) = 3b - 2 sides
  // (the thesis says 3b); with the source p inside the surface, every boundary has its own link
  // path, Gamma1 gamma1 Gamma1^-1 ... Gamma_b gamma_b Gamma_b^-1: 3b sides, the canonical form.
  for (std::size_t b = 2; b <= 5; ++b) {
    std::string on_gamma1 = "C1:2", inside;
    for (std::size_t i = 1; i <= b - 1; ++i) {
      const std::string l = "l" + std::to_string(i);
      on_gamma1 += " " + l + ":2 C" + std::to_string(i + 1) + ":3 " + l + "^-1:2";
    }
    for (std::size_t i = 1; i <= b; ++i) {
      const std::string l = "l" + std::to_string(i);
      inside += " " + l + ":" + std::to_string(i) + " C" + std::to_string(i) + ":2 " + l + "^-1:" +
                std::to_string(i);
    }
    SMA::Polygonal_schema s;
    check_cycle(twins_of_word(on_gamma1), &s);
    BOOST_TEST(s.sides.size() == 3 * b - 2, on_gamma1 << " -> " << s.word());
    BOOST_TEST(s.boundaries == b);
    BOOST_TEST(s.genus == 0u);
    const SMA::Polygonal_schema c = check_cycle(twins_of_word(inside), &s);
    // For b = 2, Gamma1^-1 Gamma2 and Gamma2^-1 Gamma1 are consecutive copies: one side each.
    BOOST_TEST(s.sides.size() == (b == 2 ? 4 : 3 * b), inside << " -> " << s.word());
    if (b >= 3)
      BOOST_TEST(s.word() == c.word(), "with an inner source the schema is already canonical");
  }
}

BOOST_AUTO_TEST_CASE(redundant_schemas_reduce_to_4g_sides)
{
  // x1 .. xm x1^-1 .. xm^-1: corners alternate between two vertices for m odd, one for m even,
  // so chi = 2 - m (m odd) or 1 - m (m even): genus floor(m / 2) (m = 1 is the sphere).
  for (std::size_t m = 1; m <= 9; ++m) {
    std::string word;
    for (std::size_t i = 0; i < m; ++i)
      word += "x" + std::to_string(i) + " ";
    for (std::size_t i = 0; i < m; ++i)
      word += "x" + std::to_string(i) + "^-1 ";
    SMA::Polygonal_schema s;
    const SMA::Polygonal_schema c = check_cycle(twins_of_word(word), &s);
    BOOST_TEST(s.sides.size() == 2 * m);
    BOOST_TEST(s.genus == m / 2, word);
    BOOST_TEST(c.sides.size() == (m == 1 ? 2 : 4 * (m / 2)));
  }
  SMA::Polygonal_schema s;
  // A handle reached through a tree path x: two vertices, genus 2, 10 sides.
  BOOST_TEST(check_cycle(twins_of_word("a b a^-1 b^-1 x c d c^-1 d^-1 x^-1"), &s).word() ==
             "a b a^-1 b^-1 c d c^-1 d^-1");
  BOOST_TEST(s.sides.size() == 10u);
  BOOST_TEST(s.genus == 2u);
  // d^-1 a b and b^-1 a^-1 d are consecutive copies of each other (cyclically): one side each,
  // and the 8 edges are the torus X c X^-1 c^-1.
  check_cycle(twins_of_word("a b c b^-1 a^-1 d c^-1 d^-1"), &s);
  BOOST_TEST(s.word() == "a b a^-1 b^-1");
  BOOST_TEST(s.sides.size() == 4u);
  BOOST_TEST(s.genus == 1u);
  // A torus with one boundary split into two arcs at its two vertices.
  BOOST_TEST(check_cycle(twins_of_word("a B1 b a^-1 B2 b^-1"), &s).word() ==
             "a b a^-1 b^-1 c B1 c^-1");
  BOOST_TEST(s.genus == 1u);
  BOOST_TEST(s.boundaries == 1u);
  // Genus 1, two boundaries, one of them at the handle's vertex.
  BOOST_TEST(check_cycle(twins_of_word("a b a^-1 b^-1 B1 c B2 c^-1"), &s).word() ==
             "a b a^-1 b^-1 c B1 c^-1 d B2 d^-1");
  // The annulus: its 4 maximal sides become the 6 of (4.31).
  BOOST_TEST(check_cycle(twins_of_word("B1 a B2 a^-1"), &s).word() == "a B1 a^-1 b B2 b^-1");
}

BOOST_AUTO_TEST_CASE(random_orientable_gluings)
{
  std::mt19937 random(20261221);
  std::size_t cases = 0, with_border = 0, reducing_steps = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t m = random() % 26;
    const std::size_t r = (m == 0 ? 1 : 0) + random() % 5;
    const std::size_t n = 2 * m + r;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), random);
    Twins twin(n, border); // the first r shuffled positions stay border edges
    for (std::size_t p = r; p + 1 < n; p += 2) {
      twin[order[p]] = order[p + 1];
      twin[order[p + 1]] = order[p];
    }
    const Topology t = topology_of_edges(twin);
    const SMA::Polygonal_schema s = SMA::polygonal_schema(twin);
    check_topology(s, t);
    check_sides_of_cycle(s, twin);
    const SMA::Polygonal_schema c = check_reduction(s, t);
    const std::size_t expected =
        t.genus == 0 && t.boundaries == 0 ? 2 : t.genus == 0 && t.boundaries == 1
                                                    ? 1 : 4 * t.genus + 3 * t.boundaries;
    BOOST_TEST(c.sides.size() == expected, s.word() << " -> " << c.word());
    // The canonical polygon, cut into edges, is a cut surface of the same topology.
    check_topology(SMA::polygonal_schema(twins_of_sides(c)), t);
    ++cases;
    with_border += t.boundaries > 0;
    reducing_steps += SMA::canonical_schema_reduction(s).size();
  }
  BOOST_TEST(cases == 300u);
  BOOST_TEST(with_border > 100u, "the random inputs cover bordered surfaces");
  BOOST_TEST(reducing_steps > 300u * 3, "the random inputs need real reductions");
}

BOOST_AUTO_TEST_CASE(random_words_not_made_of_maximal_sides)
{
  // canonical_schema() takes any valid word: labels in any order and range, the inverse copy met
  // first, consecutive border arcs, copies that polygonal_schema() would merge.
  std::mt19937 random(4831);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t m = random() % 16, r = (m == 0 ? 1 : 0) + random() % 6;
    const std::size_t n = 2 * m + r;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), random);
    SMA::Polygonal_schema s;
    s.sides.resize(n);
    for (std::size_t p = 0; p < r; ++p)
      s.sides[order[p]] = SMA::Schema_side{1000000 + 3 * p, false, true, 0, 1};
    for (std::size_t p = r; p + 1 < n; p += 2) {
      const bool first_inverse = random() % 2 == 0;
      s.sides[order[p]] = SMA::Schema_side{17 * p, first_inverse, false, 0, 1};
      s.sides[order[p + 1]] = SMA::Schema_side{17 * p, !first_inverse, false, 0, 1};
    }
    const Topology t = topology_of_edges(twins_of_sides(s));
    check_reduction(s, t);
  }
}

BOOST_AUTO_TEST_CASE(reduction_uses_the_classical_operations)
{
  // The annulus needs a fold inserted (both its vertices are on the border); the octagon with a
  // tree path moves corners; the 10-gon makes handles; the bordered torus moves a group.
  auto operations = [](const std::string& word) {
    std::set<SMA::Schema_operation> used;
    for (const auto& step : SMA::canonical_schema_reduction(SMA::polygonal_schema(twins_of_word(word))))
      used.insert(step.operation);
    return used;
  };
  BOOST_TEST(operations("B1 a B2 a^-1").count(SMA::Schema_operation::insert_fold) == 1u);
  BOOST_TEST(operations("a b a^-1 b^-1 x c d c^-1 d^-1 x^-1").count(SMA::Schema_operation::move_corner) == 1u);
  const auto handles = operations("x0 x1 x2 x3 x4 x0^-1 x1^-1 x2^-1 x3^-1 x4^-1");
  BOOST_TEST(handles.count(SMA::Schema_operation::separate_pair) == 1u);
  BOOST_TEST(handles.count(SMA::Schema_operation::make_commutator) == 1u);
  BOOST_TEST(operations("c B1 c^-1 a b a^-1 b^-1 d B2 d^-1 e f e^-1 f^-1")
                 .count(SMA::Schema_operation::move_border_group) == 1u);
  BOOST_TEST(operations("a:3 a^-1:3 b:2 b^-1:2 B1").count(SMA::Schema_operation::cancel_fold) == 1u);
}

// ================================================================== bad input
namespace {
template <class F>
void check_refused(F f, const std::string& part)
{
  try {
    f();
    BOOST_ERROR("accepted an invalid input (expected: " << part << ")");
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST((e.kind() == SMA::Error_kind::bad_parameter));
    BOOST_TEST(std::string(e.what()).find(part) != std::string::npos, e.what());
  }
}
} // namespace

BOOST_AUTO_TEST_CASE(invalid_edge_cycles_are_refused)
{
  check_refused([] { SMA::polygonal_schema({}); }, "no edge");
  check_refused([] { SMA::polygonal_schema({1, 2, 0}); }, "not an involution");
  check_refused([] { SMA::polygonal_schema({1, 0, 1}); }, "not an involution"); // odd pairing
  check_refused([] { SMA::polygonal_schema({border, 0}); }, "not an involution");
  check_refused([] { SMA::polygonal_schema({0, border}); }, "glued to itself");
  check_refused([] { SMA::polygonal_schema({5, border}); }, "not an edge of the cycle");
}

BOOST_AUTO_TEST_CASE(invalid_schemas_are_refused)
{
  auto schema = [](std::vector<SMA::Schema_side> sides) {
    SMA::Polygonal_schema s;
    s.sides = std::move(sides);
    return s;
  };
  using Side = SMA::Schema_side;
  check_refused([&] { SMA::canonical_schema(schema({})); }, "no side");
  check_refused([&] { SMA::canonical_schema(schema({Side{0, false, false, 0, 1}})); }, "occurs once");
  check_refused([&] {
    SMA::canonical_schema(schema({Side{0, false, false, 0, 1}, Side{0, false, false, 1, 1}}));
  }, "same direction");
  check_refused([&] {
    SMA::canonical_schema_reduction(schema({Side{0, false, true, 0, 1}, Side{0, false, true, 1, 1}}));
  }, "border arc");
  check_refused([&] { SMA::canonical_schema(schema({Side{0, true, true, 0, 1}})); }, "inverse");
  check_refused([&] {
    SMA::canonical_schema(schema({Side{0, false, false, 0, 1}, Side{0, true, false, 1, 1},
                                  Side{0, true, false, 2, 1}}));
  }, "more than twice");
}

BOOST_AUTO_TEST_CASE(any_labels_are_accepted)
{
  // The reduction names its new sides itself: the caller's labels may be anything, even npos.
  const std::size_t top = SMA::Polygonal_schema::npos;
  SMA::Polygonal_schema s;
  s.sides = {SMA::Schema_side{top, true, false, 0, 1}, SMA::Schema_side{top - 1, false, false, 1, 1},
             SMA::Schema_side{top, false, false, 2, 1}, SMA::Schema_side{0, false, true, 3, 1},
             SMA::Schema_side{top - 1, true, false, 4, 1}};
  const SMA::Polygonal_schema c = SMA::canonical_schema(s);
  BOOST_TEST(c.word() == "a b a^-1 b^-1 c B1 c^-1");
  BOOST_TEST(s.word() == "a^-1 b a B1 b^-1");
}

BOOST_AUTO_TEST_CASE(word_names)
{
  SMA::Polygonal_schema s;
  BOOST_TEST(s.word().empty());
  for (std::size_t k = 0; k < 28; ++k) {
    s.sides.push_back(SMA::Schema_side{100 + k, false, false, 2 * k, 1});
    s.sides.push_back(SMA::Schema_side{100 + k, true, false, 2 * k + 1, 1});
  }
  s.sides.push_back(SMA::Schema_side{7, false, true, 56, 1});
  const std::string w = s.word();
  BOOST_TEST(w.substr(0, 10) == "a a^-1 b b");
  BOOST_TEST(w.find("z z^-1 a1 a1^-1 b1 b1^-1 B1") != std::string::npos, w);
}

BOOST_AUTO_TEST_SUITE_END()
