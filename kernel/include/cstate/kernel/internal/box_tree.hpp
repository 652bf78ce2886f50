// cstate/kernel/internal/box_tree.hpp — a static tree of axis-aligned boxes (a bounding
// volume hierarchy): one box per item, median split on the longest spread of the box
// centres, leaves of at most `leaf_size` items.
//
// Two queries:
//   query(q, f)               f(item) for every item whose box meets the closed box q;
//   for_each_pair(a, b, ...)  a dual traversal of two trees in which the boxes of the first
//                             tree are transformed per query (a moving body): the caller
//                             gives the transformed box of a node and of an item (both
//                             enclosures: every point of the moved box lies inside), and
//                             f(item_a, item_b) runs for every pair whose boxes meet.
// Boxes are closed: two boxes that touch meet. The boxes are filters only (outward-rounded
// enclosures); pairs they keep are decided exactly by the caller.
//
// Why not CGAL's box_intersection_d: it intersects two box sets from scratch (n log n per
// query after moving every box of A); the dual traversal moves only the nodes it visits.
// Why not CGAL's AABB_tree: it indexes primitives for one static tree and ray / primitive
// queries, not a moving tree against a static one. Internal (kernel and contact/).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace cstate::internal {

struct Box3 {
  std::array<double, 3> lo{}, hi{};
};

/// The closed boxes have a common point.
inline bool overlap(const Box3& a, const Box3& b) {
  for (std::size_t k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

/// The smallest box containing a and b.
inline Box3 join(Box3 a, const Box3& b) {
  for (std::size_t k = 0; k < 3; ++k) {
    a.lo[k] = std::min(a.lo[k], b.lo[k]);
    a.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
  return a;
}

class Box_tree {
 public:
  struct Node {
    Box3 box;
    double size = 0;          // sum of the extents (descent heuristic of for_each_pair)
    int left = -1, right = -1;
    int begin = 0, end = 0;   // range of items() below this node
    bool leaf() const { return left < 0; }
  };

  Box_tree() = default;
  /// Complexity: O(n log n) for n boxes.
  explicit Box_tree(std::vector<Box3> boxes, int leaf_size = 4)
      : boxes_(std::move(boxes)), items_(boxes_.size()), leaf_size_(std::max(1, leaf_size)) {
    std::iota(items_.begin(), items_.end(), 0);
    nodes_.reserve(2 * items_.size() / static_cast<std::size_t>(leaf_size_) + 2);
    if (!items_.empty()) build(0, static_cast<int>(items_.size()));
  }

  bool empty() const { return nodes_.empty(); }
  std::size_t size() const { return boxes_.size(); }
  const std::vector<Node>& nodes() const { return nodes_; }   ///< nodes()[0] is the root
  const Node& node(int n) const { return nodes_[static_cast<std::size_t>(n)]; }
  int item(int k) const { return items_[static_cast<std::size_t>(k)]; }  ///< item at leaf position k
  const Box3& box(int item) const { return boxes_[static_cast<std::size_t>(item)]; }

  /// f(item) for every item whose box meets q.
  template <class F>
  void query(const Box3& q, F&& f) const {
    if (nodes_.empty()) return;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top) {
      const Node& n = nodes_[static_cast<std::size_t>(stack[--top])];
      if (!overlap(n.box, q)) continue;
      if (n.leaf()) {
        for (int k = n.begin; k < n.end; ++k)
          if (overlap(box(item(k)), q)) f(item(k));
      } else {
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
    }
  }

  /// Dual traversal of a (moving) against b (fixed). node_box_a(n) and item_box_a(i) give the
  /// moved boxes of a's node n and item i (the caller may cache them); f(item_a, item_b) is
  /// called for every pair of meeting boxes and returns true to stop the traversal. Returns
  /// true iff f stopped it. `stack` is scratch space (reused across calls).
  template <class Node_box, class Item_box, class F>
  static bool for_each_pair(const Box_tree& a, const Box_tree& b, Node_box&& node_box_a, Item_box&& item_box_a,
                            F&& f, std::vector<std::pair<int, int>>& stack) {
    if (a.empty() || b.empty()) return false;
    stack.clear();
    stack.emplace_back(0, 0);
    while (!stack.empty()) {
      const auto [ia, ib] = stack.back();
      stack.pop_back();
      const Node& na = a.node(ia);
      const Node& nb = b.node(ib);
      if (!overlap(node_box_a(ia), nb.box)) continue;
      if (na.leaf() && nb.leaf()) {
        for (int ka = na.begin; ka < na.end; ++ka) {
          const int pa = a.item(ka);
          const Box3& ba = item_box_a(pa);
          for (int kb = nb.begin; kb < nb.end; ++kb) {
            const int pb = b.item(kb);
            if (overlap(ba, b.box(pb)) && f(pa, pb)) return true;
          }
        }
      } else if (nb.leaf() || (!na.leaf() && na.size >= nb.size)) {
        stack.emplace_back(na.right, ib);
        stack.emplace_back(na.left, ib);
      } else {
        stack.emplace_back(ia, nb.right);
        stack.emplace_back(ia, nb.left);
      }
    }
    return false;
  }

 private:
  int build(int begin, int end) {
    Node n;
    n.begin = begin;
    n.end = end;
    n.box = box(item(begin));
    for (int k = begin + 1; k < end; ++k) n.box = join(n.box, box(item(k)));
    for (std::size_t i = 0; i < 3; ++i) n.size += n.box.hi[i] - n.box.lo[i];
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back(n);
    if (end - begin <= leaf_size_) return id;
    // Median split on the axis along which the box centres spread most.
    auto centre2 = [&](int it, std::size_t i) { return box(it).lo[i] + box(it).hi[i]; };
    std::array<double, 3> lo{}, hi{};
    for (std::size_t i = 0; i < 3; ++i) lo[i] = hi[i] = centre2(item(begin), i);
    for (int k = begin + 1; k < end; ++k)
      for (std::size_t i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], centre2(item(k), i));
        hi[i] = std::max(hi[i], centre2(item(k), i));
      }
    std::size_t axis = 0;
    for (std::size_t i = 1; i < 3; ++i)
      if (hi[i] - lo[i] > hi[axis] - lo[axis]) axis = i;
    const int mid = begin + (end - begin) / 2;
    std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end,
                     [&](int x, int y) { return centre2(x, axis) < centre2(y, axis); });
    const int l = build(begin, mid);
    const int r = build(mid, end);
    nodes_[static_cast<std::size_t>(id)].left = l;
    nodes_[static_cast<std::size_t>(id)].right = r;
    return id;
  }

  std::vector<Box3> boxes_;
  std::vector<int> items_;
  std::vector<Node> nodes_;
  int leaf_size_ = 4;
};

}  // namespace cstate::internal
