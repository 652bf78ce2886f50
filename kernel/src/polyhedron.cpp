// Polyhedron construction and validation (DESIGN.md §4). The checks run in this order and
// the first failure throws Input_error("<name>: <defect>"); input elements are named by
// their 0-based position in the file ("face 3", "vertex 5", "edge 1-2"):
//  1. counts and indices (empty mesh, face with < 3 vertices, index out of range, a vertex
//     used twice in one face), duplicate vertex coordinates, unused vertices;
//  2. closed (every edge has a neighbour), edge-manifold (no edge in > 2 faces), consistent
//     orientation (each edge traversed once each way), vertex-manifold (one fan per
//     vertex), one connected shell;
//  3. each face planar, of nonzero area and a simple polygon;
//  4. no self-intersection (exact, triangles of different faces);
//  5. outward orientation (positive signed volume).
// Then coplanar edge-adjacent faces are merged into maximal planar faces (possibly with
// holes), collinear edges are merged, and elements get their ids (see polyhedron.hpp).
#include "cstate/kernel/polyhedron.hpp"

#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/polygon2.hpp"
#include "cstate/kernel/internal/self_intersection.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace cstate {
namespace {

struct Union_find {
  std::vector<int> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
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
    return Input_error("'" + std::string(t) + "' is not an element id (expected v<i>, e<i> or f<i>, e.g. v0, e12, f3)");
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

Polyhedron::Polyhedron(std::vector<Vec3> points, std::vector<std::vector<int>> faces, std::string name)
    : name_(std::move(name)), points_(std::move(points)), input_faces_(std::move(faces)) {
  auto fail = [&](const std::string& msg) { throw Input_error(name_ + ": " + msg); };
  const std::size_t nv = points_.size(), nf = input_faces_.size();

  // 1. Counts, indices, duplicates, unused vertices.
  if (nv == 0) fail("the mesh has no vertices");
  if (nf == 0) fail("the mesh has no faces");
  std::vector<char> used(nv, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& F = input_faces_[f];
    if (F.size() < 3)
      fail("face " + std::to_string(f) + " has only " + std::to_string(F.size()) +
           " vertices (a face needs at least 3)");
    std::set<int> seen;
    for (int i : F) {
      if (i < 0 || sz(i) >= nv)
        fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(i) + ", but there are only " +
             std::to_string(nv) + " vertices");
      if (!seen.insert(i).second) fail("face " + std::to_string(f) + " uses vertex " + std::to_string(i) + " twice");
      used[sz(i)] = 1;
    }
  }
  if (nf < 4)
    fail("the mesh has only " + std::to_string(nf) + (nf == 1 ? " face" : " faces") +
         "; a closed polyhedron needs at least 4");
  {
    std::vector<int> order(nv);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return points_[sz(a)] < points_[sz(b)]; });
    for (std::size_t k = 1; k < nv; ++k)
      if (points_[sz(order[k])] == points_[sz(order[k - 1])]) {
        int a = std::min(order[k], order[k - 1]), b = std::max(order[k], order[k - 1]);
        fail("vertices " + std::to_string(a) + " and " + std::to_string(b) + " have the same coordinates (" +
             to_string(points_[sz(a)]) + ")");
      }
  }
  for (std::size_t i = 0; i < nv; ++i)
    if (!used[i]) fail("vertex " + std::to_string(i) + " is not used by any face");

  // 2. Closed, manifold, consistently oriented, connected.
  std::map<std::pair<int, int>, std::vector<int>> directed;  // (a, b) -> faces traversing a->b
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& F = input_faces_[f];
    for (std::size_t k = 0; k < F.size(); ++k) directed[{F[k], F[(k + 1) % F.size()]}].push_back(static_cast<int>(f));
  }
  std::vector<std::pair<int, int>> mesh_edges;
  for (const auto& [e, fs] : directed) {
    auto [a, b] = e;
    auto twin = directed.find({b, a});
    const std::size_t n_ab = fs.size(), n_ba = twin == directed.end() ? 0 : twin->second.size();
    const std::string en = std::to_string(std::min(a, b)) + "-" + std::to_string(std::max(a, b));
    if (n_ab + n_ba > 2) {
      std::vector<int> all = fs;
      if (twin != directed.end()) all.insert(all.end(), twin->second.begin(), twin->second.end());
      std::sort(all.begin(), all.end());
      fail("non-manifold edge " + en + ": shared by " + std::to_string(n_ab + n_ba) + " faces (" + list_ints(all) + ")");
    }
    if (n_ab == 2)
      fail("faces " + std::to_string(fs[0]) + " and " + std::to_string(fs[1]) +
           " are inconsistently oriented: both traverse edge " + en + " from vertex " + std::to_string(a) +
           " to vertex " + std::to_string(b));
    if (n_ba == 0)
      fail("the mesh is not closed: edge " + en + " of face " + std::to_string(fs[0]) +
           " has no neighbouring face (a hole in the surface)");
    if (a < b) mesh_edges.emplace_back(a, b);
  }
  std::sort(mesh_edges.begin(), mesh_edges.end());
  auto face_of = [&](int a, int b) { return directed.at({a, b}).front(); };
  {
    // Vertex manifoldness: the corners around each vertex form one cycle.
    std::vector<std::map<int, int>> next_around(nv);  // at v: incoming-from u -> outgoing-to w
    for (std::size_t f = 0; f < nf; ++f) {
      const auto& F = input_faces_[f];
      const std::size_t n = F.size();
      for (std::size_t k = 0; k < n; ++k) next_around[sz(F[k])][F[(k + n - 1) % n]] = F[(k + 1) % n];
    }
    for (std::size_t v = 0; v < nv; ++v) {
      // corner (u -> v -> w); the next corner around v enters from w.
      std::set<int> visited;
      int fans = 0;
      for (const auto& [u, w] : next_around[v]) {
        if (visited.count(u)) continue;
        ++fans;
        int cur = u;
        while (!visited.count(cur)) {
          visited.insert(cur);
          auto it = next_around[v].find(next_around[v].at(cur));
          if (it == next_around[v].end()) break;
          cur = it->first;
        }
      }
      if (fans > 1)
        fail("non-manifold vertex " + std::to_string(v) + ": its faces form " + std::to_string(fans) +
             " separate fans (the surface pinches there)");
    }
  }
  {
    Union_find uf(nf);
    for (const auto& [a, b] : mesh_edges) uf.unite(face_of(a, b), face_of(b, a));
    std::set<int> roots;
    for (std::size_t f = 0; f < nf; ++f) roots.insert(uf.find(static_cast<int>(f)));
    if (roots.size() > 1)
      fail("the mesh has " + std::to_string(roots.size()) +
           " separate shells (connected components); a cstate model is one connected closed surface");
  }

  // 3. Planar, nonzero area, simple; triangulate.
  std::vector<Vec3> in_normal(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& F = input_faces_[f];
    const std::size_t n = F.size();
    Vec3 N;
    for (std::size_t k = 0; k < n; ++k) N += cross(points_[sz(F[k])], points_[sz(F[(k + 1) % n])]);
    if (N.is_zero())
      fail("face " + std::to_string(f) + " has zero area (its vertices are collinear or it folds onto itself)");
    const Rational d = dot(N, points_[sz(F[0])]);
    for (std::size_t k = 1; k < n; ++k)
      if (dot(N, points_[sz(F[k])]) != d)
        fail("face " + std::to_string(f) + " is not planar: vertex " + std::to_string(F[k]) +
             " is off the plane of the face");
    in_normal[f] = primitive_direction(N);
    internal::Projection proj(in_normal[f]);
    std::vector<internal::Point2> loop;
    loop.reserve(n);
    for (int i : F) loop.push_back(proj(points_[sz(i)]));
    if (!internal::is_simple(loop))
      fail("face " + std::to_string(f) + " is not a simple polygon (its boundary crosses or touches itself)");
    if (sgn(internal::signed_area2(loop)) <= 0)
      fail("face " + std::to_string(f) + " has zero area (its vertices are collinear or it folds onto itself)");
    std::vector<std::array<int, 3>> local;
    try {
      local = internal::triangulate(loop);
    } catch (const Precondition_error&) {
      fail("face " + std::to_string(f) + " could not be triangulated (is it a simple polygon?)");
    }
    for (const auto& t : local) {
      triangles_.push_back({F[sz(t[0])], F[sz(t[1])], F[sz(t[2])]});
      triangle_face_.push_back(static_cast<int>(f));
    }
  }

  // 4. Self-intersection.
  if (auto hit = internal::find_self_intersection(points_, triangles_, triangle_face_, mesh_edges)) {
    int fa = triangle_face_[sz(hit->first)], fb = triangle_face_[sz(hit->second)];
    fail("faces " + std::to_string(std::min(fa, fb)) + " and " + std::to_string(std::max(fa, fb)) +
         " intersect each other (self-intersection)");
  }

  // 5. Outward orientation.
  {
    const Rational vol = volume();
    if (sgn(vol) < 0)
      fail("the faces are oriented inward (the signed volume " + to_string(vol) +
           " is negative); reverse the vertex order of every face");
    if (sgn(vol) == 0) fail("the mesh encloses zero volume");
  }

  // Merge coplanar edge-adjacent faces with the same orientation.
  Union_find groups(nf);
  for (const auto& [a, b] : mesh_edges) {
    int f = face_of(a, b), g = face_of(b, a);
    if (in_normal[sz(f)] == in_normal[sz(g)]) groups.unite(f, g);
  }
  std::map<int, int> root_to_face;  // union-find roots are the smallest member: ids by min input face
  input_face_to_face_.assign(nf, -1);
  for (std::size_t f = 0; f < nf; ++f) {
    int r = groups.find(static_cast<int>(f));
    auto [it, fresh] = root_to_face.emplace(r, static_cast<int>(root_to_face.size()));
    input_face_to_face_[f] = it->second;
  }
  faces_.resize(root_to_face.size());
  for (std::size_t f = 0; f < nf; ++f) faces_[sz(input_face_to_face_[f])].input_faces.push_back(static_cast<int>(f));
  for (auto& F : faces_) {
    F.normal = in_normal[sz(F.input_faces.front())];
    F.offset = dot(F.normal, points_[sz(input_faces_[sz(F.input_faces.front())].front())]);
  }
  auto group_of_half = [&](int a, int b) { return input_face_to_face_[sz(face_of(a, b))]; };

  // Boundary segments (mesh edges between different merged faces) and vertex degrees.
  std::vector<std::vector<int>> seg_at(nv);  // vertex -> other endpoints of boundary segments
  for (const auto& [a, b] : mesh_edges)
    if (group_of_half(a, b) != group_of_half(b, a)) {
      seg_at[sz(a)].push_back(b);
      seg_at[sz(b)].push_back(a);
    }
  std::vector<int> vid(nv, -1);  // input vertex -> vertex id (corners only)
  std::vector<char> chain(nv, 0);
  for (std::size_t i = 0; i < nv; ++i) {
    const auto& s = seg_at[i];
    if (s.empty()) continue;  // interior to a merged face
    if (s.size() == 2 && parallel(points_[sz(s[0])] - points_[i], points_[sz(s[1])] - points_[i])) {
      chain[i] = 1;  // in the middle of a straight edge
      continue;
    }
    vid[i] = static_cast<int>(vertices_.size());
    Vertex V;
    V.point = points_[i];
    V.input_index = static_cast<int>(i);
    vertices_.push_back(std::move(V));
  }

  // Edges: maximal chains of boundary segments between corners.
  std::set<std::pair<int, int>> used_seg;
  std::vector<Edge> edges;
  for (std::size_t c = 0; c < nv; ++c) {
    if (vid[c] < 0) continue;
    for (int first : seg_at[c]) {
      if (used_seg.count({static_cast<int>(c), first})) continue;
      std::vector<int> path{static_cast<int>(c)};
      int prev = static_cast<int>(c), cur = first;
      used_seg.insert({prev, cur});
      used_seg.insert({cur, prev});
      path.push_back(cur);
      while (chain[sz(cur)]) {
        const auto& s = seg_at[sz(cur)];
        int nxt = s[0] == prev ? s[1] : s[0];
        prev = cur;
        cur = nxt;
        used_seg.insert({prev, cur});
        used_seg.insert({cur, prev});
        path.push_back(cur);
      }
      if (vid[sz(path.front())] > vid[sz(path.back())]) std::reverse(path.begin(), path.end());
      Edge E;
      E.vertices = {vid[sz(path.front())], vid[sz(path.back())]};
      E.face_left = group_of_half(path[0], path[1]);
      E.face_right = group_of_half(path[1], path[0]);
      E.input_chain = path;
      edges.push_back(std::move(E));
    }
  }
  for (std::size_t i = 0; i < nv; ++i)
    for (int j : seg_at[i])
      if (!used_seg.count({static_cast<int>(i), j}))
        fail("internal error: edge chain through vertex " + std::to_string(i) + " has no corner");
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.vertices < b.vertices; });
  edges_ = std::move(edges);
  std::map<std::pair<int, int>, int> edge_id;
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    auto key = std::make_pair(edges_[e].vertices[0], edges_[e].vertices[1]);
    if (!edge_id.emplace(key, static_cast<int>(e)).second)
      fail("internal error: two edges join vertices v" + std::to_string(key.first) + " and v" + std::to_string(key.second));
  }

  // Face loops from the boundary half-edges of each merged face.
  for (std::size_t fid = 0; fid < faces_.size(); ++fid) {
    Face& F = faces_[fid];
    std::map<int, int> succ;  // boundary half-edge a -> b of this face
    for (int f : F.input_faces) {
      const auto& P = input_faces_[sz(f)];
      for (std::size_t k = 0; k < P.size(); ++k) {
        int a = P[k], b = P[(k + 1) % P.size()];
        if (group_of_half(b, a) == static_cast<int>(fid)) continue;  // interior edge of the merged face
        if (!succ.emplace(a, b).second)
          fail("the coplanar faces " + list_ints(F.input_faces) + " form a face whose boundary touches itself at vertex " +
               std::to_string(a) + " (not supported)");
      }
    }
    internal::Projection proj(F.normal);
    std::vector<std::vector<int>> loops;
    std::vector<Rational> areas;
    std::set<int> done;
    for (const auto& [start, unused_next] : succ) {
      if (done.count(start)) continue;
      std::vector<int> loop;
      int cur = start;
      while (!done.count(cur)) {
        done.insert(cur);
        loop.push_back(cur);
        cur = succ.at(cur);
      }
      std::vector<internal::Point2> pl;
      for (int i : loop) pl.push_back(proj(points_[sz(i)]));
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
    if (outer < 0) fail("internal error: merged face has no outer boundary");
    // Rotate each loop to start at its smallest corner id; outer first, holes by first id.
    std::vector<std::pair<std::vector<int>, std::vector<int>>> ordered;  // (corner loop, input loop)
    for (std::size_t k = 0; k < loops.size(); ++k) {
      auto& L = loops[k];
      std::size_t best = L.size();
      for (std::size_t i = 0; i < L.size(); ++i)
        if (vid[sz(L[i])] >= 0 && (best == L.size() || vid[sz(L[i])] < vid[sz(L[best])])) best = i;
      if (best == L.size()) fail("internal error: face loop without corners");
      std::rotate(L.begin(), L.begin() + static_cast<std::ptrdiff_t>(best), L.end());
      std::vector<int> corners;
      for (int i : L)
        if (vid[sz(i)] >= 0) corners.push_back(vid[sz(i)]);
      ordered.emplace_back(std::move(corners), L);
    }
    std::pair<std::vector<int>, std::vector<int>> outer_loop = ordered[sz(outer)];
    ordered.erase(ordered.begin() + outer);
    std::sort(ordered.begin(), ordered.end());
    ordered.insert(ordered.begin(), std::move(outer_loop));
    for (auto& [corners, input] : ordered) {
      for (std::size_t i = 0; i < corners.size(); ++i) {
        int a = corners[i], b = corners[(i + 1) % corners.size()];
        auto it = edge_id.find({std::min(a, b), std::max(a, b)});
        if (it == edge_id.end()) fail("internal error: face loop step without an edge");
        F.edges.push_back(it->second);
        F.vertices.push_back(a);
      }
      F.loops.push_back(std::move(corners));
      F.input_loops.push_back(std::move(input));
    }
    std::sort(F.edges.begin(), F.edges.end());
    std::sort(F.vertices.begin(), F.vertices.end());
  }

  // Edge convexity, vertex incidences and kinds.
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    Edge& E = edges_[e];
    const Vec3 d = edge_direction(static_cast<int>(e));
    const Rational s = dot(cross(faces_[sz(E.face_left)].normal, faces_[sz(E.face_right)].normal), d);
    if (sgn(s) == 0) fail("internal error: edge e" + std::to_string(e) + " between coplanar faces");
    E.convex = sgn(s) > 0;
    for (int v : E.vertices) {
      vertices_[sz(v)].edges.push_back(static_cast<int>(e));
      vertices_[sz(v)].faces.push_back(E.face_left);
      vertices_[sz(v)].faces.push_back(E.face_right);
    }
  }
  for (auto& V : vertices_) {
    std::sort(V.edges.begin(), V.edges.end());
    std::sort(V.faces.begin(), V.faces.end());
    V.faces.erase(std::unique(V.faces.begin(), V.faces.end()), V.faces.end());
    bool any_convex = false, any_concave = false;
    for (int e : V.edges) (edges_[sz(e)].convex ? any_convex : any_concave) = true;
    V.kind = any_convex && any_concave ? Vertex_kind::saddle : (any_convex ? Vertex_kind::convex : Vertex_kind::concave);
  }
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
  if (r.kind == Element_kind::vertex) {
    const Vertex& v = vertex(r.index);
    out.reserve(v.edges.size() + v.faces.size());
    for (int e : v.edges) out.push_back({Element_kind::edge, e});
    for (int f : v.faces) out.push_back({Element_kind::face, f});
  } else if (r.kind == Element_kind::edge) {
    out.push_back({Element_kind::face, edge(r.index).face_left});
    out.push_back({Element_kind::face, edge(r.index).face_right});
  }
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
