// The shape graph of real Plumber segmentations (plumber.h) on the generated bodies with tubes of
// test_surfaces.h, whose answers are known by construction: a body with three arms (three
// T-junction tubes ending in caps) and a pot (one handle: an H-junction).

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/plumber.h>
#include <CGAL/Surface_mesh_analysis/shape_graph.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

BOOST_AUTO_TEST_SUITE(shape_graph_plumber)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Kind = SMA::Plumber_segment_kind;

BOOST_AUTO_TEST_CASE(body_with_three_arms)
{
  Mesh tm;
  SMA::make_body_with_arms(tm, {0.1, 0.15, 0.2}, 1.2, 12);
  const auto r = SMA::plumber_segmentation(tm, {0.15, 0.25, 0.35, 0.45});
  const auto g = SMA::shape_graph(tm, r);
  BOOST_TEST_MESSAGE("tubes " << g.count(Kind::tube) << ", caps " << g.count(Kind::cap) << ", bodies "
                              << g.count(Kind::body) << ", arcs " << g.arcs.size());
  BOOST_CHECK_EQUAL(g.count(Kind::body), 1u);
  BOOST_CHECK_EQUAL(g.count(Kind::tube), 3u);
  BOOST_CHECK_EQUAL(g.count(Kind::cap), 3u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_arc_kind::tube_body), 3u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_arc_kind::cap_tube), 3u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_junction::t_junction), 6u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_junction::h_junction), 0u);
  BOOST_CHECK_EQUAL(g.cycle_count(), 0); // a sphere with arms: the graph is a tree
  BOOST_CHECK_EQUAL(g.components(), 1u);
  for (const auto& n : g.nodes)
    if (n.kind == Kind::body) {
      BOOST_CHECK_EQUAL(n.genus, 0);
      BOOST_CHECK_EQUAL(n.holes, std::size_t(g.count(SMA::Shape_graph_arc_kind::tube_body)));
    }
}

BOOST_AUTO_TEST_CASE(pot_handle)
{
  Mesh tm;
  SMA::make_pot(tm, 12, 0.15);
  const auto r = SMA::plumber_segmentation(tm, {0.2, 0.35, 0.5});
  const auto g = SMA::shape_graph(tm, r);
  BOOST_TEST_MESSAGE("tubes " << g.count(Kind::tube) << ", bodies " << g.count(Kind::body) << ", arcs "
                              << g.arcs.size() << ", H " << g.count(SMA::Shape_graph_junction::h_junction));
  BOOST_CHECK_EQUAL(g.cycle_count(), 1); // genus 1: the handle closes one cycle of the graph
  BOOST_CHECK_EQUAL(g.count(Kind::tube), 1u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_arc_kind::tube_body), 2u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_junction::h_junction), 2u);
  for (const auto& n : g.nodes)
    if (n.kind == Kind::tube)
      BOOST_CHECK_CLOSE(n.mean_radius, 0.15, 10.); // the handle's radius
    else
      BOOST_CHECK_EQUAL(n.holes, 2u); // the body: a sphere with the handle's two feet cut off
}

BOOST_AUTO_TEST_SUITE_END()
