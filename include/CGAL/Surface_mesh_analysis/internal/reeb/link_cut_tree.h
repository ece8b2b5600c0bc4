// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_LINK_CUT_TREE_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_LINK_CUT_TREE_H

// A link-cut tree (Sleator and Tarjan 1983, splay-tree version with path reversal) over nodes
// 0 ... n-1 carrying weights, with the node of minimum weight on a path: the structure of the
// offline dynamic connectivity used by pl_reeb_graph.h. Every operation is O(log n) amortized.

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace reeb {

class Link_cut_forest
{
public:
  static constexpr std::size_t infinite = (std::numeric_limits<std::size_t>::max)();

  explicit Link_cut_forest(std::size_t n) : node_(n + 1)
  {
    for (std::size_t i = 0; i <= n; ++i)
      node_[i].min = i;
  }

  /// Sets the weight of `x`, which must be alone in its tree.
  void set_weight(std::size_t x, std::size_t w)
  {
    ++x;
    access(x);
    node_[x].weight = w;
    pull(x);
  }
  std::size_t weight(std::size_t x) const { return node_[x + 1].weight; }

  /// The root of the represented tree of `x` (it does not change the root).
  std::size_t find_root(std::size_t x)
  {
    ++x;
    access(x);
    while (push(x), node_[x].child[0] != 0)
      x = node_[x].child[0];
    splay(x);
    return x - 1;
  }
  bool connected(std::size_t x, std::size_t y) { return find_root(x) == find_root(y); }

  /// Joins the trees of `x` and `y` (which must differ) by the edge x–y.
  void link(std::size_t x, std::size_t y)
  {
    ++x;
    ++y;
    make_root(x);
    node_[x].parent = y;
  }

  /// Removes the edge x–y (which must exist).
  void cut(std::size_t x, std::size_t y)
  {
    ++x;
    ++y;
    make_root(x);
    access(y);
    // y's splay tree is the path x, y: x is its left child, with no right child
    node_[y].child[0] = 0;
    node_[x].parent = 0;
    pull(y);
  }

  /// The node of minimum weight on the path x … y (x, y connected).
  std::size_t path_min(std::size_t x, std::size_t y)
  {
    ++x;
    ++y;
    make_root(x);
    access(y);
    return node_[y].min - 1;
  }

private:
  struct Node
  {
    std::size_t parent = 0, child[2] = {0, 0};
    std::size_t weight = infinite;
    std::size_t min = 0; // node of minimum weight in the splay subtree
    bool flip = false;
  };
  std::vector<Node> node_; // node 0 is the null node

  bool is_splay_root(std::size_t x) const
  {
    const std::size_t p = node_[x].parent;
    return p == 0 || (node_[p].child[0] != x && node_[p].child[1] != x);
  }
  void pull(std::size_t x)
  {
    Node& n = node_[x];
    n.min = x;
    for (std::size_t c : n.child)
      if (c != 0 && node_[node_[c].min].weight < node_[n.min].weight)
        n.min = node_[c].min;
  }
  void push(std::size_t x)
  {
    Node& n = node_[x];
    if (!n.flip)
      return;
    std::swap(n.child[0], n.child[1]);
    for (std::size_t c : n.child)
      if (c != 0)
        node_[c].flip = !node_[c].flip;
    n.flip = false;
  }
  void rotate(std::size_t x)
  {
    const std::size_t p = node_[x].parent, g = node_[p].parent;
    const int side = node_[p].child[1] == x;
    const std::size_t b = node_[x].child[1 - side];
    if (!is_splay_root(p))
      node_[g].child[node_[g].child[1] == p] = x;
    node_[x].parent = g;
    node_[x].child[1 - side] = p;
    node_[p].parent = x;
    node_[p].child[side] = b;
    if (b != 0)
      node_[b].parent = p;
    pull(p);
    pull(x);
  }
  void splay(std::size_t x)
  {
    // push the pending reversals from the top of x's splay tree down to x
    path_.clear();
    for (std::size_t y = x;; y = node_[y].parent) {
      path_.push_back(y);
      if (is_splay_root(y))
        break;
    }
    for (auto it = path_.rbegin(); it != path_.rend(); ++it)
      push(*it);
    while (!is_splay_root(x)) {
      const std::size_t p = node_[x].parent;
      if (!is_splay_root(p))
        rotate((node_[node_[p].parent].child[1] == p) == (node_[p].child[1] == x) ? p : x);
      rotate(x);
    }
  }
  // makes the path from the root to x preferred, x at the root of its splay tree with no right child
  void access(std::size_t x)
  {
    std::size_t last = 0;
    for (std::size_t y = x; y != 0; y = node_[y].parent) {
      splay(y);
      node_[y].child[1] = last;
      pull(y);
      last = y;
    }
    splay(x);
  }
  void make_root(std::size_t x)
  {
    access(x);
    node_[x].flip = !node_[x].flip;
    push(x);
  }

  std::vector<std::size_t> path_;
};

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_LINK_CUT_TREE_H
