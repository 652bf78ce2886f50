// Polyhedron construction and validation (DESIGN.md §4, kernel/README.md "Validation").
// The constructor runs named steps, one job each, in this order; the first failure throws
// Input_error("<name>: <defect>"), naming input elements by their 0-based position in the
// file ("face 3", "vertex 5", "edge 1-2"):
//   validate_indices       face sizes, index range, a vertex twice in a face, >= 4 faces
//   validate_vertices      (weld) no two vertices at one point, every vertex used
//   build_topology         sorted half-edges: closed, edge-manifold, consistently oriented
//   validate_vertex_fans   one fan of corners around each vertex
//   validate_one_shell     one connected component
//   face_geometry          per face: nonzero area, planar, simple; normal and triangles
//   validate_no_self_intersection   exact, triangles of different faces (box_intersection_d)
//   validate_outward       positive signed volume
//   merge_coplanar         maximal planar faces (edge-adjacent, same normal)
//   build_edges            corners and maximal straight edges
//   build_face_loops       outer loop and holes of every face
//   classify               edge convexity, vertex incidences and kinds
// Every step is O(n log n) in the number of face corners (sorting, binary search, union-
// find; faces of more than 32 sides use O(k log k) polygon tests, see polygon2.cpp). An
// inconsistency no input can cause throws Internal_error instead (a bug, not a bad file).
#include "cstate/kernel/polyhedron.hpp"

#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/polygon2.hpp"
#include "cstate/kernel/internal/self_intersection.hpp"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>

namespace cstate {
namespace {

// Union-find over 0..n−1 (Boost's disjoint sets, union by rank with path compression). The
// representative of a set is arbitrary; callers that need an order use the members.
class Union_find {
 public:
  explicit Union_find(std::size_t n) : sets_(n) {
    for (std::size_t i = 0; i < n; ++i) sets_.make_set(static_cast<int>(i));
  }
  int find(int x) { return sets_.find_set(x); }
  void unite(int a, int b) { sets_.union_set(a, b); }

 private:
  boost::disjoint_sets_with_storage<> sets_;
};

std::string list_ints(const std::vector<int>& v, std::size_t max_items = 6) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size() && i < max_items; ++i) o << (i ? ", " : "") << v[i];
  if (v.size() > max_items) o << ", ...";
  return o.str();
}

template <class T>
std::size_t sz(const T& x) {
  return static_cast<std::size_t>(x);
}

}  // namespace

std::string to_string(const Element_ref& r) {
  const char c = r.kind == Element_kind::vertex ? 'v' : (r.kind == Element_kind::edge ? 'e' : 'f');
  return c + std::to_string(r.index);
}

Element_ref parse_element_ref(std::string_view t) {
  auto bad = [&]() {
    return Input_error("'" + excerpt(t) + "' is not an element id (expected v<i>, e<i> or f<i>, e.g. v0, e12, f3)");
  };
  if (t.size() < 2 || t.size() > 10) throw bad();
  Element_ref r;
  switch (t[0]) {
    case 'v': r.kind = Element_kind::vertex; break;
    case 'e': r.kind = Element_kind::edge; break;
    case 'f': r.kind = Element_kind::face; break;
    default: throw bad();
  }
  std::string_view d = t.substr(1);
  for (char c : d)
    if (c < '0' || c > '9') throw bad();
  if (d.size() > 1 && d[0] == '0') throw bad();
  r.index = std::stoi(std::string(d));
  return r;
}

const char* to_string(Vertex_kind k) {
  switch (k) {
    case Vertex_kind::convex: return "convex";
    case Vertex_kind::concave: return "concave";
    case Vertex_kind::saddle: return "saddle";
  }
  return "?";
}

namespace {

// The failure report of one model: Input_error("<name>: <defect>").
struct Reporter {
  const std::string& name;
  [[noreturn]] void operator()(const std::string& msg) const { throw Input_error(name + ": " + msg); }
  [[noreturn]] void internal(const std::string& msg) const { throw Internal_error(name + ": " + msg); }
};

std::string str(std::size_t i) { return std::to_string(i); }
std::string str(int i) { return std::to_string(i); }

// Step 1: counts and indices (a face of >= 3 in-range indices, none twice; >= 4 faces).
void validate_indices(std::size_t nv, const std::vector<std::vector<int>>& faces, const Reporter& fail) {
  const std::size_t nf = faces.size();
  if (nv == 0) fail("the mesh has no vertices");
  if (nf == 0) fail("the mesh has no faces");
  std::vector<std::pair<int, std::size_t>> sorted;  // (vertex, position in the face)
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& F = faces[f];
    if (F.size() < 3) fail("face " + str(f) + " has only " + str(F.size()) + " vertices (a face needs at least 3)");
    for (int i : F)
      if (i < 0 || sz(i) >= nv)
        fail("face " + str(f) + " refers to vertex " + str(i) + ", but there are only " + str(nv) + " vertices");
    sorted.clear();
    for (std::size_t k = 0; k < F.size(); ++k) sorted.emplace_back(F[k], k);
    std::sort(sorted.begin(), sorted.end());
    // The first position, in the order of the face, that repeats an earlier vertex.
    std::size_t first_repeat = F.size();
    for (std::size_t k = 1; k < sorted.size(); ++k)
      if (sorted[k].first == sorted[k - 1].first) first_repeat = std::min(first_repeat, sorted[k].second);
    if (first_repeat < F.size()) fail("face " + str(f) + " uses vertex " + str(F[first_repeat]) + " twice");
  }
  if (nf < 4) fail("the mesh has only " + str(nf) + (nf == 1 ? " face" : " faces") + "; a closed polyhedron needs at least 4");
}

// Step 2 (weld): no two vertices at one point, no vertex outside every face.
void validate_vertices(const std::vector<Vec3>& points, const std::vector<std::vector<int>>& faces, const Reporter& fail) {
  const std::size_t nv = points.size();
  std::vector<int> order(nv);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return points[sz(a)] < points[sz(b)]; });
  for (std::size_t k = 1; k < nv; ++k)
    if (points[sz(order[k])] == points[sz(order[k - 1])]) {
      int a = std::min(order[k], order[k - 1]), b = std::max(order[k], order[k - 1]);
      fail("vertices " + str(a) + " and " + str(b) + " have the same coordinates (" + excerpt(to_string(points[sz(a)])) + ")");
    }
  std::vector<char> used(nv, 0);
  for (const auto& F : faces)
    for (int i : F) used[sz(i)] = 1;
  for (std::size_t i = 0; i < nv; ++i)
    if (!used[i]) fail("vertex " + str(i) + " is not used by any face");
}

// The directed edges a -> b of the input faces, sorted, and the undirected mesh edges.
struct Topology {
  struct Half {
    int a, b, face;
    auto operator<=>(const Half&) const = default;
  };
  std::vector<Half> halves;                      // sorted by (a, b, face)
  std::vector<std::pair<int, int>> mesh_edges;  // a < b, sorted
  /// The one input face that traverses a -> b (exists for every edge after step 3).
  int face_of(int a, int b) const {
    auto it = std::lower_bound(halves.begin(), halves.end(), Half{a, b, -1});
    return it->face;
  }
};

// Step 3a (edges): closed, edge-manifold, consistently oriented.
Topology build_topology(const std::vector<std::vector<int>>& faces, const Reporter& fail) {
  Topology t;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& F = faces[f];
    for (std::size_t k = 0; k < F.size(); ++k) t.halves.push_back({F[k], F[(k + 1) % F.size()], static_cast<int>(f)});
  }
  std::sort(t.halves.begin(), t.halves.end());
  // For every undirected edge {a, b} (visited from its run a -> b, or b -> a when a -> b is
  // missing): the faces traversing each way.
  auto run = [&](int a, int b) {
    auto lo = std::lower_bound(t.halves.begin(), t.halves.end(), Topology::Half{a, b, -1});
    auto hi = lo;
    while (hi != t.halves.end() && hi->a == a && hi->b == b) ++hi;
    return std::make_pair(lo, hi);
  };
  for (std::size_t i = 0; i < t.halves.size();) {
    const int a = t.halves[i].a, b = t.halves[i].b;
    std::size_t j = i;
    while (j < t.halves.size() && t.halves[j].a == a && t.halves[j].b == b) ++j;
    const std::size_t n_ab = j - i;
    auto [tlo, thi] = run(b, a);
    const std::size_t n_ba = static_cast<std::size_t>(thi - tlo);
    const std::string en = str(std::min(a, b)) + "-" + str(std::max(a, b));
    if (n_ab + n_ba > 2) {
      std::vector<int> all;
      for (std::size_t k = i; k < j; ++k) all.push_back(t.halves[k].face);
      for (auto it = tlo; it != thi; ++it) all.push_back(it->face);
      std::sort(all.begin(), all.end());
      fail("non-manifold edge " + en + ": shared by " + str(n_ab + n_ba) + " faces (" + list_ints(all) + ")");
    }
    if (n_ab == 2)
      fail("faces " + str(t.halves[i].face) + " and " + str(t.halves[i + 1].face) +
           " are inconsistently oriented: both traverse edge " + en + " from vertex " + str(a) + " to vertex " + str(b));
    if (n_ba == 0)
      fail("the mesh is not closed: edge " + en + " of face " + str(t.halves[i].face) +
           " has no neighbouring face (a hole in the surface)");
    if (a < b) t.mesh_edges.emplace_back(a, b);
    i = j;
  }
  std::sort(t.mesh_edges.begin(), t.mesh_edges.end());
  return t;
}

// Step 3b (vertices): the corners around each vertex form one cycle (one fan).
void validate_vertex_fans(const std::vector<std::vector<int>>& faces, const Reporter& fail) {
  struct Corner {
    int v, from, to;  // the corner from -> v -> to of one face
    auto operator<=>(const Corner&) const = default;
  };
  std::vector<Corner> corners;
  for (const auto& F : faces) {
    const std::size_t n = F.size();
    for (std::size_t k = 0; k < n; ++k) corners.push_back({F[k], F[(k + n - 1) % n], F[(k + 1) % n]});
  }
  std::sort(corners.begin(), corners.end());
  std::vector<char> visited(corners.size(), 0);
  for (std::size_t lo = 0; lo < corners.size();) {
    const int v = corners[lo].v;
    std::size_t hi = lo;
    while (hi < corners.size() && corners[hi].v == v) ++hi;
    // Around v, the corner entering from u leaves to w; the next corner enters from w.
    auto find = [&](int from) -> std::size_t {
      auto it = std::lower_bound(corners.begin() + static_cast<std::ptrdiff_t>(lo),
                                 corners.begin() + static_cast<std::ptrdiff_t>(hi), Corner{v, from, -1});
      if (it == corners.begin() + static_cast<std::ptrdiff_t>(hi) || it->from != from) return corners.size();
      return static_cast<std::size_t>(it - corners.begin());
    };
    int fans = 0;
    for (std::size_t c = lo; c < hi; ++c) {
      if (visited[c]) continue;
      ++fans;
      for (std::size_t cur = c; cur < corners.size() && !visited[cur]; cur = find(corners[cur].to)) visited[cur] = 1;
    }
    if (fans > 1)
      fail("non-manifold vertex " + str(v) + ": its faces form " + str(fans) + " separate fans (the surface pinches there)");
    lo = hi;
  }
}

// Step 3c: one connected shell.
void validate_one_shell(std::size_t nf, const Topology& topo, const Reporter& fail) {
  Union_find uf(nf);
  for (const auto& [a, b] : topo.mesh_edges) uf.unite(topo.face_of(a, b), topo.face_of(b, a));
  std::size_t roots = 0;
  for (std::size_t f = 0; f < nf; ++f) roots += uf.find(static_cast<int>(f)) == static_cast<int>(f);
  if (roots > 1)
    fail("the mesh has " + str(roots) + " separate shells (connected components); a cstate model is one connected closed surface");
}

// Step 4 (per-face geometry): nonzero area, planar, simple; the face's primitive normal and
// its triangles (input point indices, CCW about the normal).
struct Face_geometry {
  std::vector<Vec3> normals;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_face;
};

Face_geometry face_geometry(const std::vector<Vec3>& points, const std::vector<std::vector<int>>& faces,
                            const Reporter& fail) {
  Face_geometry g;
  g.normals.resize(faces.size());
  std::vector<internal::Point2> loop;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& F = faces[f];
    const std::size_t n = F.size();
    Vec3 N;
    for (std::size_t k = 0; k < n; ++k) N += cross(points[sz(F[k])], points[sz(F[(k + 1) % n])]);
    if (N.is_zero()) fail("face " + str(f) + " has zero area (its vertices are collinear or it folds onto itself)");
    const Rational d = dot(N, points[sz(F[0])]);
    for (std::size_t k = 1; k < n; ++k)
      if (dot(N, points[sz(F[k])]) != d)
        fail("face " + str(f) + " is not planar: vertex " + str(F[k]) + " is off the plane of the face");
    g.normals[f] = primitive_direction(N);
    internal::Projection proj(g.normals[f]);
    loop.clear();
    for (int i : F) loop.push_back(proj(points[sz(i)]));
    if (!internal::is_simple(loop))
      fail("face " + str(f) + " is not a simple polygon (its boundary crosses or touches itself)");
    if (sgn(internal::signed_area2(loop)) <= 0)
      fail("face " + str(f) + " has zero area (its vertices are collinear or it folds onto itself)");
    std::vector<std::array<int, 3>> local;
    try {
      local = internal::triangulate(loop);
    } catch (const Precondition_error& e) {
      fail.internal("face " + str(f) + ", a simple polygon, could not be triangulated (" + e.what() + ")");
    }
    for (const auto& t : local) {
      g.triangles.push_back({F[sz(t[0])], F[sz(t[1])], F[sz(t[2])]});
      g.triangle_face.push_back(static_cast<int>(f));
    }
  }
  return g;
}

// Step 5: no two faces meet other than along their shared edges and vertices.
void validate_no_self_intersection(const std::vector<Vec3>& points, const Face_geometry& g, const Topology& topo,
                                   const Reporter& fail) {
  std::vector<std::pair<int, int>> edge_faces;
  edge_faces.reserve(topo.mesh_edges.size());
  for (const auto& [a, b] : topo.mesh_edges) edge_faces.emplace_back(topo.face_of(a, b), topo.face_of(b, a));
  if (auto hit = internal::find_self_intersection(points, g.triangles, g.triangle_face, g.normals, topo.mesh_edges,
                                                  edge_faces)) {
    int fa = g.triangle_face[sz(hit->first)], fb = g.triangle_face[sz(hit->second)];
    fail("faces " + str(std::min(fa, fb)) + " and " + str(std::max(fa, fb)) + " intersect each other (self-intersection)");
  }
}

// Step 6: outward orientation (positive signed volume).
void validate_outward(const Rational& vol, const Reporter& fail) {
  if (sgn(vol) < 0)
    fail("the faces are oriented inward (the signed volume " + excerpt(to_string(vol)) +
         " is negative); reverse the vertex order of every face");
  if (sgn(vol) == 0) fail("the mesh encloses zero volume");
}

// Step 7 (merge): edge-adjacent input faces with the same normal form one maximal face;
// faces are numbered by their smallest input face. Returns input face -> face.
std::vector<int> merge_coplanar(const std::vector<Vec3>& normals, const Topology& topo) {
  const std::size_t nf = normals.size();
  Union_find groups(nf);
  for (const auto& [a, b] : topo.mesh_edges) {
    int f = topo.face_of(a, b), g = topo.face_of(b, a);
    if (normals[sz(f)] == normals[sz(g)]) groups.unite(f, g);
  }
  // The first member of a group met in input order is its smallest input face: numbering the
  // groups as they are met numbers them by their smallest input face.
  std::vector<int> face_of_root(nf, -1), out(nf, -1);
  int next = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const int r = groups.find(static_cast<int>(f));
    if (face_of_root[sz(r)] < 0) face_of_root[sz(r)] = next++;
    out[f] = face_of_root[sz(r)];
  }
  return out;
}

// Step 8 (corners and edges): boundary segments are mesh edges between two different merged
// faces; a vertex on no segment lies inside a face, one on exactly two collinear segments
// lies inside an edge; the others are the corners (vertex ids in input order). Edges are
// the maximal chains of segments between corners, sorted by their vertex ids.
struct Corners_and_edges {
  std::vector<int> vid;  // input vertex -> vertex id, or -1
  std::vector<Vertex> vertices;
  std::vector<Edge> edges;
};

Corners_and_edges build_edges(const std::vector<Vec3>& points, const Topology& topo,
                              const std::function<int(int, int)>& face_of_half, const Reporter& fail) {
  const std::size_t nv = points.size();
  Corners_and_edges out;
  std::vector<std::vector<int>> seg_at(nv);  // vertex -> other endpoints of boundary segments
  for (const auto& [a, b] : topo.mesh_edges)
    if (face_of_half(a, b) != face_of_half(b, a)) {
      seg_at[sz(a)].push_back(b);
      seg_at[sz(b)].push_back(a);
    }
  for (auto& s : seg_at) std::sort(s.begin(), s.end());
  out.vid.assign(nv, -1);
  std::vector<char> chain(nv, 0);
  for (std::size_t i = 0; i < nv; ++i) {
    const auto& s = seg_at[i];
    if (s.empty()) continue;
    if (s.size() == 2 && parallel(points[sz(s[0])] - points[i], points[sz(s[1])] - points[i])) {
      chain[i] = 1;
      continue;
    }
    out.vid[i] = static_cast<int>(out.vertices.size());
    Vertex V;
    V.point = points[i];
    V.input_index = static_cast<int>(i);
    out.vertices.push_back(std::move(V));
  }
  // Walk each chain from a corner; a segment is used once (marked at both ends).
  std::vector<std::vector<char>> used(nv);
  for (std::size_t i = 0; i < nv; ++i) used[i].assign(seg_at[i].size(), 0);
  auto mark = [&](int a, int b) {  // O(log degree): seg_at lists are sorted
    const auto& s = seg_at[sz(a)];
    used[sz(a)][static_cast<std::size_t>(std::lower_bound(s.begin(), s.end(), b) - s.begin())] = 1;
  };
  for (std::size_t c = 0; c < nv; ++c) {
    if (out.vid[c] < 0) continue;
    for (std::size_t k0 = 0; k0 < seg_at[c].size(); ++k0) {
      if (used[c][k0]) continue;
      std::vector<int> path{static_cast<int>(c)};
      int prev = static_cast<int>(c), cur = seg_at[c][k0];
      mark(prev, cur);
      mark(cur, prev);
      path.push_back(cur);
      while (chain[sz(cur)]) {
        const auto& s = seg_at[sz(cur)];
        int nxt = s[0] == prev ? s[1] : s[0];
        prev = cur;
        cur = nxt;
        mark(prev, cur);
        mark(cur, prev);
        path.push_back(cur);
      }
      if (out.vid[sz(path.front())] > out.vid[sz(path.back())]) std::reverse(path.begin(), path.end());
      Edge E;
      E.vertices = {out.vid[sz(path.front())], out.vid[sz(path.back())]};
      E.face_left = face_of_half(path[0], path[1]);
      E.face_right = face_of_half(path[1], path[0]);
      E.input_chain = std::move(path);
      out.edges.push_back(std::move(E));
    }
  }
  for (std::size_t i = 0; i < nv; ++i)
    for (std::size_t k = 0; k < seg_at[i].size(); ++k)
      if (!used[i][k]) fail.internal("edge chain through vertex " + str(i) + " has no corner");
  std::sort(out.edges.begin(), out.edges.end(), [](const Edge& a, const Edge& b) { return a.vertices < b.vertices; });
  for (std::size_t e = 1; e < out.edges.size(); ++e)
    if (out.edges[e].vertices == out.edges[e - 1].vertices)
      fail.internal("two edges join vertices v" + str(out.edges[e].vertices[0]) + " and v" + str(out.edges[e].vertices[1]));
  return out;
}

// Step 9 (loops): the boundary half-edges of each merged face form its loops: one outer loop
// (positive area about the normal), holes; each rotated to start at its smallest corner id,
// the outer first, the holes by their first id.
void build_face_loops(std::vector<Face>& faces, const std::vector<Vec3>& points,
                      const std::vector<std::vector<int>>& input_faces, const std::vector<int>& vid,
                      const std::vector<Edge>& edges, const std::function<int(int, int)>& face_of_half,
                      const Reporter& fail) {
  for (std::size_t fid = 0; fid < faces.size(); ++fid) {
    Face& F = faces[fid];
    std::vector<std::pair<int, int>> succ;  // boundary half-edges a -> b of this face, sorted by a
    for (int f : F.input_faces) {
      const auto& P = input_faces[sz(f)];
      for (std::size_t k = 0; k < P.size(); ++k) {
        int a = P[k], b = P[(k + 1) % P.size()];
        if (face_of_half(b, a) != static_cast<int>(fid)) succ.emplace_back(a, b);  // else interior to the face
      }
    }
    std::sort(succ.begin(), succ.end());
    for (std::size_t k = 1; k < succ.size(); ++k)
      if (succ[k].first == succ[k - 1].first)
        fail("the coplanar faces " + list_ints(F.input_faces) + " form a face whose boundary touches itself at vertex " +
             str(succ[k].first) + " (not supported)");
    auto next_of = [&](int a) -> std::size_t {
      auto it = std::lower_bound(succ.begin(), succ.end(), std::make_pair(a, std::numeric_limits<int>::min()));
      if (it == succ.end() || it->first != a) fail.internal("open boundary loop at vertex " + str(a));
      return static_cast<std::size_t>(it - succ.begin());
    };
    internal::Projection proj(F.normal);
    std::vector<std::vector<int>> loops;
    std::vector<Rational> areas;
    std::vector<char> done(succ.size(), 0);
    for (std::size_t s = 0; s < succ.size(); ++s) {
      if (done[s]) continue;
      std::vector<int> loop;
      for (std::size_t cur = s; !done[cur]; cur = next_of(succ[cur].second)) {
        done[cur] = 1;
        loop.push_back(succ[cur].first);
      }
      std::vector<internal::Point2> pl;
      pl.reserve(loop.size());
      for (int i : loop) pl.push_back(proj(points[sz(i)]));
      areas.push_back(internal::signed_area2(pl));
      loops.push_back(std::move(loop));
    }
    int outer = -1;
    for (std::size_t k = 0; k < loops.size(); ++k)
      if (sgn(areas[k]) > 0) {
        if (outer >= 0)
          fail("the coplanar faces " + list_ints(F.input_faces) + " form a face with more than one outer boundary");
        outer = static_cast<int>(k);
      }
    if (outer < 0) fail.internal("merged face f" + str(fid) + " has no outer boundary");
    std::vector<std::pair<std::vector<int>, std::vector<int>>> ordered;  // (corner loop, input loop)
    for (auto& L : loops) {
      std::size_t best = L.size();
      for (std::size_t i = 0; i < L.size(); ++i)
        if (vid[sz(L[i])] >= 0 && (best == L.size() || vid[sz(L[i])] < vid[sz(L[best])])) best = i;
      if (best == L.size()) fail.internal("a loop of face f" + str(fid) + " has no corners");
      std::rotate(L.begin(), L.begin() + static_cast<std::ptrdiff_t>(best), L.end());
      std::vector<int> corners;
      for (int i : L)
        if (vid[sz(i)] >= 0) corners.push_back(vid[sz(i)]);
      ordered.emplace_back(std::move(corners), L);
    }
    auto outer_loop = std::move(ordered[sz(outer)]);
    ordered.erase(ordered.begin() + outer);
    std::sort(ordered.begin(), ordered.end());
    ordered.insert(ordered.begin(), std::move(outer_loop));
    for (auto& [corners, input] : ordered) {
      for (std::size_t i = 0; i < corners.size(); ++i) {
        const std::array<int, 2> key{std::min(corners[i], corners[(i + 1) % corners.size()]),
                                     std::max(corners[i], corners[(i + 1) % corners.size()])};
        auto it = std::lower_bound(edges.begin(), edges.end(), key,
                                   [](const Edge& e, const std::array<int, 2>& k) { return e.vertices < k; });
        if (it == edges.end() || it->vertices != key) fail.internal("a loop step of face f" + str(fid) + " has no edge");
        F.edges.push_back(static_cast<int>(it - edges.begin()));
        F.vertices.push_back(corners[i]);
      }
      F.loops.push_back(std::move(corners));
      F.input_loops.push_back(std::move(input));
    }
    std::sort(F.edges.begin(), F.edges.end());
    std::sort(F.vertices.begin(), F.vertices.end());
  }
}

// Step 10 (classify): edge convexity from the two face normals, vertex incidences and kinds.
void classify(std::vector<Vertex>& vertices, std::vector<Edge>& edges, const std::vector<Face>& faces,
              const Reporter& fail) {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    Edge& E = edges[e];
    const Vec3 d = vertices[sz(E.vertices[1])].point - vertices[sz(E.vertices[0])].point;
    const Rational s = dot(cross(faces[sz(E.face_left)].normal, faces[sz(E.face_right)].normal), d);
    if (sgn(s) == 0) fail.internal("edge e" + str(e) + " lies between coplanar faces");
    E.convex = sgn(s) > 0;
    for (int v : E.vertices) {
      vertices[sz(v)].edges.push_back(static_cast<int>(e));
      vertices[sz(v)].faces.push_back(E.face_left);
      vertices[sz(v)].faces.push_back(E.face_right);
    }
  }
  for (auto& V : vertices) {
    std::sort(V.edges.begin(), V.edges.end());
    std::sort(V.faces.begin(), V.faces.end());
    V.faces.erase(std::unique(V.faces.begin(), V.faces.end()), V.faces.end());
    bool any_convex = false, any_concave = false;
    for (int e : V.edges) (edges[sz(e)].convex ? any_convex : any_concave) = true;
    V.kind = any_convex && any_concave ? Vertex_kind::saddle : (any_convex ? Vertex_kind::convex : Vertex_kind::concave);
  }
}

}  // namespace

Polyhedron::Polyhedron(std::vector<Vec3> points, std::vector<std::vector<int>> faces, std::string name)
    : name_(std::move(name)), points_(std::move(points)), input_faces_(std::move(faces)) {
  const Reporter fail{name_};
  // Coordinates built from (numerator, denominator) are not canonical until told so (gmpxx);
  // every comparison of the model's points is by value.
  for (Vec3& p : points_)
    for (Rational* c : {&p.x, &p.y, &p.z})
      if (c->get_den() != 1) {
        if (sgn(c->get_den()) == 0) fail("a vertex coordinate has denominator 0");
        c->canonicalize();
      }
  validate_indices(points_.size(), input_faces_, fail);
  validate_vertices(points_, input_faces_, fail);
  const Topology topo = build_topology(input_faces_, fail);
  validate_vertex_fans(input_faces_, fail);
  validate_one_shell(input_faces_.size(), topo, fail);
  Face_geometry geometry = face_geometry(points_, input_faces_, fail);
  validate_no_self_intersection(points_, geometry, topo, fail);
  triangles_ = std::move(geometry.triangles);
  triangle_face_ = std::move(geometry.triangle_face);
  validate_outward(volume(), fail);

  input_face_to_face_ = merge_coplanar(geometry.normals, topo);
  const auto face_of_half = [&](int a, int b) { return input_face_to_face_[sz(topo.face_of(a, b))]; };
  faces_.resize(input_face_to_face_.empty() ? 0 : sz(*std::max_element(input_face_to_face_.begin(), input_face_to_face_.end()) + 1));
  for (std::size_t f = 0; f < input_faces_.size(); ++f) faces_[sz(input_face_to_face_[f])].input_faces.push_back(static_cast<int>(f));
  for (auto& F : faces_) {
    F.normal = geometry.normals[sz(F.input_faces.front())];
    F.offset = dot(F.normal, points_[sz(input_faces_[sz(F.input_faces.front())].front())]);
  }
  Corners_and_edges ce = build_edges(points_, topo, face_of_half, fail);
  vertices_ = std::move(ce.vertices);
  edges_ = std::move(ce.edges);
  build_face_loops(faces_, points_, input_faces_, ce.vid, edges_, face_of_half, fail);
  classify(vertices_, edges_, faces_, fail);
}

bool Polyhedron::has(const Element_ref& r) const {
  if (r.index < 0) return false;
  switch (r.kind) {
    case Element_kind::vertex: return sz(r.index) < vertices_.size();
    case Element_kind::edge: return sz(r.index) < edges_.size();
    case Element_kind::face: return sz(r.index) < faces_.size();
  }
  return false;
}

void Polyhedron::check(const Element_ref& r) const {
  if (has(r)) return;
  std::string what;
  switch (r.kind) {
    case Element_kind::vertex: what = std::to_string(vertices_.size()) + " vertices"; break;
    case Element_kind::edge: what = std::to_string(edges_.size()) + " edges"; break;
    case Element_kind::face: what = std::to_string(faces_.size()) + " faces"; break;
  }
  throw Input_error("model '" + name_ + "' has no element " + to_string(r) + " (it has " + what + ")");
}

std::size_t Polyhedron::convex_edge_count() const {
  return static_cast<std::size_t>(std::count_if(edges_.begin(), edges_.end(), [](const Edge& e) { return e.convex; }));
}
std::size_t Polyhedron::concave_edge_count() const { return edges_.size() - convex_edge_count(); }

Rational Polyhedron::volume() const {
  Rational v = 0;
  for (const auto& t : triangles_) v += det(points_[sz(t[0])], points_[sz(t[1])], points_[sz(t[2])]);
  return v / 6;
}

std::vector<Element_ref> Polyhedron::boundary(const Element_ref& r) const {
  std::vector<Element_ref> out;
  if (r.kind == Element_kind::face) {
    const Face& f = face(r.index);
    out.reserve(f.edges.size() + f.vertices.size());
    for (int e : f.edges) out.push_back({Element_kind::edge, e});
    for (int v : f.vertices) out.push_back({Element_kind::vertex, v});
  } else if (r.kind == Element_kind::edge) {
    for (int v : edge(r.index).vertices) out.push_back({Element_kind::vertex, v});
  }
  return out;
}

std::vector<Element_ref> Polyhedron::cofaces(const Element_ref& r) const {
  std::vector<Element_ref> out;
  any_coface(r, [&](const Element_ref& c) {
    out.push_back(c);
    return false;
  });
  return out;
}

std::vector<int> Polyhedron::incident_faces(const Element_ref& r) const {
  switch (r.kind) {
    case Element_kind::vertex: return vertex(r.index).faces;
    case Element_kind::edge: {
      const Edge& e = edge(r.index);
      return {std::min(e.face_left, e.face_right), std::max(e.face_left, e.face_right)};
    }
    case Element_kind::face: face(r.index); return {r.index};
  }
  return {};
}

bool Polyhedron::is_convex(const Element_ref& r) const {
  switch (r.kind) {
    case Element_kind::vertex: return vertex(r.index).kind == Vertex_kind::convex;
    case Element_kind::edge: return edge(r.index).convex;
    case Element_kind::face: face(r.index); return true;
  }
  return true;
}

}  // namespace cstate
