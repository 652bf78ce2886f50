// Google Benchmark of motions (issue 7, item 8): exact certification of a segment
// (certify.hpp) side by side with FCL 0.7's continuousCollide on the same screw motions, and
// neighbouring relaxation per hypothesis (relax.hpp).
//
// Pairs (B is the table [−5,5]² × [−1,0], top face z = 0, in both):
//  * "cube":  A = the unit cube [0,1]³ (6 + 6 = 12 faces);
//  * "prism": A = a 194-gon prism (196 + 6 = 202 faces): polygon vertices exactly on the
//    circle of radius 1/2 about (1/2, 1/2) (rational parametrization, t = k/128), z ∈ [0, 1].
//
// Swings (bm_certify_swing, bm_fcl_swing): A at a rational pose P* whose lowest element is an
// edge parallel to y (cube: turned about y by tan(θ/2) = 1/2; prism: turned about x by a
// quarter turn, so that it lies on its side), lifted so that this edge is at height c; the
// segment is the rotation (rotation_segment) about the horizontal line parallel to y through
// the point r = 4 above that edge, σ ∈ [0, 1/4], passing P* at σ = 1/8 (the swing is ≈ ±14°).
// That edge is the farthest point of A from the line (checked exactly at set-up), so the
// lowest height along the swing is c, reached at σ = 1/8 only. Cases:
//   far c = 1, clear c = 1/10 (both certified as separated), graze c = 0 (A touches the
//   table at the single instant σ = 1/8: a double root), dip c = −1/20 (A penetrates 1/20 of
//   the cube's size deep). The claim is "separated" on the whole segment; the exact answer
//   (checked at set-up against path_events) is the reference. FCL gets the same motion: A's
//   transforms at σ = 0 and σ = 1/4 converted to double (CCDM_SCREW interpolates the screw
//   between them, here a rotation about the same line), B fixed; BVHModel<OBBRSS> meshes of
//   the same triangles (Polyhedron::triangles()); solvers CCDC_CONSERVATIVE_ADVANCEMENT and
//   CCDC_NAIVE, default request otherwise (10 iterations, toc_err 1e-4); and conservative
//   advancement on BVHModel<RSS> as well. Sanity counters: screw_dev (largest distance between
//   A's vertices under FCL's interpolated screw and under our pose at the same angle) and
//   fcl_dist_at_star (fcl::distance at P*, which should be max(c, 0)).
// bm_certify_tilt: the contact motion f-f → e-f (A flat on the table, rotated about one of its
// bottom edges, tan(θ/2) up to 1/10), claimed e-f on (0, S]: certified; every cell is in
// contact, so most pair tests need the exact stage.
//
// Counters (per certify call): candidate_pairs (swept boxes), filtered / exact pair tests (the
// interval filter decided the pair on a whole cell, or the exact polynomial test ran),
// exact_share, polynomials (distinct, with a root in the segment), roots (breakpoints), cells.
// FCL rows: fcl_collide (FCL's is_collide), fcl_right (1 when it equals the exact answer:
// collide iff A and B meet at some σ, touching included), fcl_toc (FCL's time of contact) and
// exact_toc (the exact first contact in FCL's time, the fraction of the swing's angle).
//
// Relaxation (bm_relax_*): relax() from the cube flat in the middle of the table to each of
// its 17 LCN hypotheses (lcn_cfs plus "none"; the 8 f-e / f-v ones need a reconfiguration
// slide to the table's edge first), and from the unit box in the concave corner of
// ct::corner_block() (three f-f) to each of its 7 drop targets. One row per hypothesis, and
// a summary row whose counters are the median / mean / max over hypotheses of the CPU time
// of one relax() call (thread CPU clock), reconfiguration included. bm_relax_after_slide: for
// one f-e and one f-v hypothesis, the found path's own work (certify its slide, relax from
// the slide's end), to see what the attempts at the start pose cost.
//
// Run: build/tests/bench/cstate_bench_motion --benchmark_min_time=0.2   (benchmark 1.7: seconds, no unit)
#include "../contact/constraint_scenes.hpp"
#include "../kernel/test_models.hpp"
#include "cstate/contact/certify.hpp"
#include "cstate/contact/neighbours.hpp"
#include "cstate/contact/path.hpp"
#include "cstate/contact/relax.hpp"

#include <benchmark/benchmark.h>

#ifdef CSTATE_HAVE_FCL
#include <fcl/fcl.h>
#endif

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace cstate;
using cstate::test::ct::edge_between;
using cstate::test::ct::face_with;

// ---- models ---------------------------------------------------------------------------------

Polyhedron prism_194() {
  // t_j = round(128 tan(φ_j / 2)) / 128 for φ_j = −90° + j·360°/194, j = 0..96, gives the
  // points of the half circle φ ∈ [−90°, 90°) in order (the steps in k are ≥ 2, so they are
  // distinct); the other half is their reflection through the centre. Convex, CCW.
  const int n = 194;
  std::vector<std::pair<Rational, Rational>> unit;
  unit.reserve(n);
  for (int j = 0; j < n / 2; ++j) {
    const double phi = -std::numbers::pi / 2 + 2 * std::numbers::pi * j / n;
    const long k = std::lround(128 * std::tan(phi / 2));
    const Rational t = Rational(k) / 128, d = 1 + t * t;
    unit.emplace_back(Rational((1 - t * t) / d), Rational(2 * t / d));
  }
  for (std::size_t j = 0; j < static_cast<std::size_t>(n / 2); ++j)
    unit.emplace_back(Rational(-unit[j].first), Rational(-unit[j].second));
  std::vector<std::pair<Rational, Rational>> poly;
  const Rational h = Rational(1) / 2;
  for (const auto& [x, y] : unit) poly.emplace_back(Rational(h + h * x), Rational(h + h * y));
  return test::make(test::extrude(poly, 0, 1), "prism194");
}

struct Pair {
  std::string name;
  std::unique_ptr<Contact_body> a, b;
  Quaternion swing_rotation;  // P*'s rotation: A's lowest element is an edge parallel to y
};

const Pair& pair(int which) {
  static std::map<int, std::unique_ptr<Pair>> cache;
  auto it = cache.find(which);
  if (it != cache.end()) return *it->second;
  auto p = std::make_unique<Pair>();
  const Polyhedron table = test::make(test::box(-5, -5, -1, 5, 5, 0), "table");
  if (which == 0) {
    p->name = "cube";
    p->a = std::make_unique<Contact_body>(test::make(test::box(0, 0, 0, 1, 1, 1), "cube"));
    p->swing_rotation = Quaternion(2, 0, 1, 0);  // about y, tan(θ/2) = 1/2: (1,0,0)–(1,1,0) lowest
  } else {
    p->name = "prism194";
    p->a = std::make_unique<Contact_body>(prism_194());
    p->swing_rotation = Quaternion(1, 1, 0, 0);  // about x, a quarter turn: lying on its side
  }
  p->b = std::make_unique<Contact_body>(table);
  return *cache.emplace(which, std::move(p)).first->second;
}

// ---- the swing ----------------------------------------------------------------------------

const char* const case_names[] = {"far", "clear", "graze", "dip"};
Rational case_clearance(int c) {
  switch (c) {
    case 0: return 1;
    case 1: return Rational(1, 10);
    case 2: return 0;
    default: return Rational(-1, 20);
  }
}
[[maybe_unused]] bool case_meets(int c) { return c >= 2; }  // A and B meet at some σ (touch or penetration)

struct Swing {
  Contact_path path;
  Pose begin, end;  // A's poses at σ = 0 and σ = S
};

Swing make_swing(const Pair& pr, int c) {
  const Polyhedron& a = pr.a->polyhedron();
  const Pose rot(pr.swing_rotation, Vec3());
  // A's lowest vertices under the rotation; they must project to one point in the xz-plane.
  Rational zmin, xlow;
  bool first = true;
  for (const auto& v : a.vertices()) {
    const Vec3 x = rot.apply(v.point);
    if (first || x.z < zmin) {
      zmin = x.z;
      xlow = x.x;
      first = false;
    }
  }
  for (const auto& v : a.vertices()) {
    const Vec3 x = rot.apply(v.point);
    if (x.z == zmin && x.x != xlow) throw std::logic_error("swing: the lowest element is not parallel to y");
  }
  const Rational clearance = case_clearance(c), r = 4;
  const Pose star(pr.swing_rotation, Vec3(-xlow, 0, clearance - zmin));  // lowest edge at x = 0, z = c
  const Vec3 p(0, 0, clearance + r), axis(0, 1, 0);
  // The lowest edge is the only farthest element from the line (x, z) = (0, c + r).
  for (const auto& v : a.vertices()) {
    const Vec3 x = star.apply(v.point);
    const Rational d2 = x.x * x.x + (x.z - p.z) * (x.z - p.z);
    const bool lowest = x.z == clearance;
    if (lowest ? d2 != r * r : d2 >= r * r) throw std::logic_error("swing: the lowest edge is not the farthest");
  }
  const Rational s_star(1, 8), S(1, 4);
  Swing s;
  s.path.start = Pose::rotation_about_axis(p, axis, -s_star).compose(star);
  s.path.start_cf = {};
  s.path.segments.push_back(rotation_segment(s.path.start, p, axis, S, {}));
  s.begin = s.path.start;
  s.end = traversal_end(s.path.start, s.path.segments[0]);
  return s;
}

// The exact events along the swing must be the designed ones.
void check_swing(const Pair& pr, int c, const Swing& s) {
  const auto ev = path_events(*pr.a, *pr.b, s.path);
  std::vector<Detect_status> got;
  for (const auto& e : ev) got.push_back(e.state.status);
  using D = Detect_status;
  const std::vector<std::vector<D>> want = {{D::separated},
                                            {D::separated},
                                            {D::separated, D::contact, D::separated},
                                            {D::separated, D::contact, D::penetrating, D::contact, D::separated}};
  if (got != want[static_cast<std::size_t>(c)]) throw std::logic_error("swing: the exact events are not the designed ones");
  if (c == 2 && !(ev[1].instant && ev[1].from.is_rational() && ev[1].from.rational() == Rational(1, 8)))
    throw std::logic_error("swing: the graze is not the instant σ = 1/8");
}

std::string exact_answer(const Certify_result& r) {
  if (r.certified) return "certified separated";
  const auto& v = *r.violation;
  return std::string(to_string(v.kind)) + (v.instant ? " at " : " after ") + v.where.to_string();
}

void stats_counters(benchmark::State& state, const Certify_stats& st, double n) {
  auto per = [&](std::uint64_t x) { return static_cast<double>(x) / n; };
  state.counters["candidate_pairs"] = per(st.candidate_pairs);
  state.counters["filtered_tests"] = per(st.filtered_pair_tests);
  state.counters["exact_tests"] = per(st.exact_pair_tests);
  const double all = static_cast<double>(st.filtered_pair_tests + st.exact_pair_tests);
  state.counters["exact_share"] = all > 0 ? static_cast<double>(st.exact_pair_tests) / all : 0.0;
  state.counters["polynomials"] = per(st.polynomials);
  state.counters["polys_w_roots"] = per(st.polynomials_with_roots);
  state.counters["roots"] = per(st.roots);
  state.counters["cells"] = per(st.cells);
}

void bm_certify_swing(benchmark::State& state) {
  const Pair& pr = pair(static_cast<int>(state.range(0)));
  const int c = static_cast<int>(state.range(1));
  Swing s;
  try {
    s = make_swing(pr, c);
    check_swing(pr, c, s);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  Certify_stats st;
  std::string answer;
  for (auto _ : state) {
    const Certify_result r = certify(*pr.a, *pr.b, s.path, &st);
    if (answer.empty()) answer = exact_answer(r);
    benchmark::DoNotOptimize(r.certified);
  }
  state.SetLabel(pr.name + "/" + case_names[c] + ": " + answer);
  stats_counters(state, st, static_cast<double>(state.iterations()));
}

// f-f → e-f: A flat on the table (bottom face z = 0 on the top face), rotated about one of its
// bottom edges so that it tilts up on that edge; claimed e-f on (0, S].
void bm_certify_tilt(benchmark::State& state) {
  const Pair& pr = pair(static_cast<int>(state.range(0)));
  const Polyhedron& a = pr.a->polyhedron();
  const Polyhedron& b = pr.b->polyhedron();
  // The bottom edge from vertex 0's point to the next bottom vertex in the CCW order of the
  // bottom polygon seen from above (extrude(): points 0..n−1 are the bottom, CCW about +z);
  // rotating about that direction lifts the inner side (z × d points inward).
  const Vec3 p0 = a.input_points()[0], p1 = a.input_points()[1];
  const Vec3 d = p1 - p0;
  Contact_path path;
  path.start = Pose();
  path.start_cf = Contact_formation({{Pc_type::f_f, face_with(a, Vec3(0, 0, -1), 0), face_with(b, Vec3(0, 0, 1), 0)}});
  // tan(θ/2) = S |d| ≈ 1/10.
  const double len = std::sqrt(Rational(d.x * d.x + d.y * d.y).get_d());
  const Rational S = Rational(1, 10) / Rational(std::max(1L, std::lround(len * 1000)), 1000);
  const Contact_formation ef({{Pc_type::e_f, edge_between(a, p0, p1), face_with(b, Vec3(0, 0, 1), 0)}});
  path.segments.push_back(rotation_segment(path.start, p0, d, S, ef));
  Certify_stats st;
  std::string answer;
  for (auto _ : state) {
    const Certify_result r = certify(*pr.a, *pr.b, path, &st);
    if (answer.empty()) answer = r.certified ? "certified e-f" : "VIOLATED: " + r.violation->message;
    benchmark::DoNotOptimize(r.certified);
  }
  state.SetLabel(pr.name + "/tilt f-f->e-f: " + answer);
  stats_counters(state, st, static_cast<double>(state.iterations()));
}

// ---- FCL ----------------------------------------------------------------------------------

#ifdef CSTATE_HAVE_FCL
template <class Bv>
std::shared_ptr<fcl::BVHModel<Bv>> fcl_mesh(const Polyhedron& p) {
  static std::map<const Polyhedron*, std::shared_ptr<fcl::BVHModel<Bv>>> cache;
  auto it = cache.find(&p);
  if (it != cache.end()) return it->second;
  std::vector<fcl::Vector3d> pts;
  for (const auto& v : p.input_points()) pts.emplace_back(v.x.get_d(), v.y.get_d(), v.z.get_d());
  std::vector<fcl::Triangle> tris;
  for (const auto& t : p.triangles())
    tris.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  auto m = std::make_shared<fcl::BVHModel<Bv>>();
  m->beginModel();
  m->addSubModel(pts, tris);
  m->endModel();
  return cache.emplace(&p, m).first->second;
}

fcl::Transform3d fcl_transform(const Pose& pose) {
  const Quaternion& q = pose.rotation();
  Eigen::Quaterniond e(q.w().get_d(), q.x().get_d(), q.y().get_d(), q.z().get_d());
  e.normalize();
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = e.toRotationMatrix();
  const Vec3& t = pose.translation();
  tf.translation() = fcl::Vector3d(t.x.get_d(), t.y.get_d(), t.z.get_d());
  return tf;
}

template <class Bv>
void fcl_swing(benchmark::State& state, bool ca, const char* solver) {
  const Pair& pr = pair(static_cast<int>(state.range(0)));
  const int c = static_cast<int>(state.range(1));
  Swing s;
  try {
    s = make_swing(pr, c);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const auto ma = fcl_mesh<Bv>(pr.a->polyhedron());
  const auto mb = fcl_mesh<Bv>(pr.b->polyhedron());
  const fcl::Transform3d a0 = fcl_transform(s.begin), a1 = fcl_transform(s.end), id = fcl::Transform3d::Identity();
  fcl::ContinuousCollisionRequestd request;
  request.ccd_motion_type = fcl::CCDM_SCREW;
  request.ccd_solver_type = ca ? fcl::CCDC_CONSERVATIVE_ADVANCEMENT : fcl::CCDC_NAIVE;
  fcl::ContinuousCollisionResultd answer;
  fcl::continuousCollide(ma.get(), a0, a1, mb.get(), id, id, request, answer);
  // Sanity of the comparison: FCL's screw between a0 and a1 is our rotation (largest distance
  // between A's vertices placed by FCL's interpolated transform at t and by our pose at the
  // same angle, σ = tan(t·atan S), over t = k/8), and FCL's own distance at P* (σ = 1/8).
  double screw_dev = 0;
  {
    const Path_segment& seg = s.path.segments[0];
    const Segment_curve curve = curve_from(s.path.start, seg);
    fcl::ScrewMotion<double> motion(a0, a1);
    for (int k = 0; k <= 8; ++k) {
      const double t = k / 8.0;
      motion.integrate(t);
      fcl::Transform3d f;
      motion.getCurrentTransform(f);
      const double sigma = std::tan(t * std::atan(seg.length.get_d()));
      const fcl::Transform3d ours = fcl_transform(curve.at(Rational(sigma)));
      for (const auto& v : pr.a->polyhedron().input_points()) {
        const fcl::Vector3d x(v.x.get_d(), v.y.get_d(), v.z.get_d());
        screw_dev = std::max(screw_dev, (f * x - ours * x).norm());
      }
    }
  }
  // The exact first contact in FCL's time (the fraction of the swing's angle): t = atan σ / atan S.
  double exact_toc = 1;
  {
    const Certify_result r = certify(*pr.a, *pr.b, s.path);
    if (!r.certified) {
      Real_root w = r.violation->where;
      w.refine_until_width_below(Rational(1, 1 << 30));
      exact_toc = std::atan(w.to_double()) / std::atan(s.path.segments[0].length.get_d());
    }
  }
  double dist_at_star = 0;
  {
    const Pose star = curve_from(s.path.start, s.path.segments[0]).at(Rational(1, 8));
    fcl::DistanceRequestd dq;
    fcl::DistanceResultd dr;
    fcl::distance(ma.get(), fcl_transform(star), mb.get(), id, dq, dr);
    dist_at_star = dr.min_distance;
  }
  for (auto _ : state) {
    fcl::ContinuousCollisionResultd r;
    benchmark::DoNotOptimize(fcl::continuousCollide(ma.get(), a0, a1, mb.get(), id, id, request, r));
    benchmark::DoNotOptimize(r.is_collide);
  }
  const bool right = answer.is_collide == case_meets(c);
  state.SetLabel(pr.name + "/" + case_names[c] + " FCL " + solver + ": " +
                 (answer.is_collide ? "collide" : "no collision") + (right ? " (right)" : " (WRONG)"));
  state.counters["fcl_collide"] = answer.is_collide ? 1 : 0;
  state.counters["fcl_right"] = right ? 1 : 0;
  state.counters["fcl_toc"] = answer.time_of_contact;
  state.counters["exact_toc"] = exact_toc;
  state.counters["screw_dev"] = screw_dev;
  state.counters["fcl_dist_at_star"] = dist_at_star;
}
// solver 0: conservative advancement on BVHModel<OBBRSS>; 1: naive on OBBRSS; 2: conservative
// advancement on BVHModel<RSS> (FCL issue #120 reports CA working only with RSS meshes).
void bm_fcl_swing(benchmark::State& state) {
  switch (state.range(2)) {
    case 0: fcl_swing<fcl::OBBRSSd>(state, true, "CA/OBBRSS"); break;
    case 1: fcl_swing<fcl::OBBRSSd>(state, false, "naive/OBBRSS"); break;
    default: fcl_swing<fcl::RSSd>(state, true, "CA/RSS"); break;
  }
}
#else
void bm_fcl_swing(benchmark::State& state) {
  state.SkipWithError("built without FCL (libfcl-dev not found at configure time): FCL benchmarks skipped");
  for (auto _ : state) {
  }
}
#endif

// ---- relaxation ---------------------------------------------------------------------------

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Relax_scene {
  std::string name;
  std::unique_ptr<Contact_body> a, b;
  Pose from;
  std::vector<Contact_formation> targets;
};

const Relax_scene& relax_scene(int which) {
  static std::map<int, std::unique_ptr<Relax_scene>> cache;
  auto it = cache.find(which);
  if (it != cache.end()) return *it->second;
  auto s = std::make_unique<Relax_scene>();
  const Polyhedron cube = test::make(test::box(0, 0, 0, 1, 1, 1), "cube");
  s->a = std::make_unique<Contact_body>(cube);
  s->from = Pose();
  if (which == 0) {
    s->name = "flat cube";
    const Polyhedron table = test::make(test::box(-5, -5, -1, 5, 5, 0), "table");
    s->b = std::make_unique<Contact_body>(table);
    const Contact_formation cf = detect(*s->a, *s->b, s->from).cf;
    s->targets = lcn_cfs(cube, table, cf);
    s->targets.push_back(Contact_formation());
  } else {
    s->name = "corner box";
    s->b = std::make_unique<Contact_body>(test::make(test::ct::corner_block(), "corner"));
    const auto pcs = detect(*s->a, *s->b, s->from).cf.pcs();
    for (unsigned mask = 0; mask < 7; ++mask) {  // the subsets of the three f-f kept (not all)
      std::vector<Principal_contact> keep;
      for (unsigned i = 0; i < pcs.size(); ++i)
        if (mask & (1u << i)) keep.push_back(pcs[i]);
      s->targets.emplace_back(keep);
    }
  }
  return *cache.emplace(which, std::move(s)).first->second;
}

std::string relax_label(const Relax_scene& s, const Contact_formation& target, const Relax_result& r) {
  return s.name + " -> " + to_string(target) + ": " + to_string(r.status) + (r.reconfigured ? " (reconfigured)" : "");
}

void bm_relax(benchmark::State& state) {
  const Relax_scene& s = relax_scene(static_cast<int>(state.range(0)));
  const auto k = static_cast<std::size_t>(state.range(1));
  if (k >= s.targets.size()) {
    state.SkipWithError("no such target");
    return;
  }
  const Contact_formation& target = s.targets[k];
  std::string label;
  std::uint64_t certifications = 0, candidates = 0;
  for (auto _ : state) {
    const Relax_result r = relax(*s.a, *s.b, s.from, target);
    if (label.empty()) label = relax_label(s, target, r);
    certifications += r.stats.certifications;
    candidates += r.stats.candidates;
  }
  state.SetLabel(label);
  const double n = static_cast<double>(state.iterations());
  state.counters["certifications"] = static_cast<double>(certifications) / n;
  state.counters["candidates"] = static_cast<double>(candidates) / n;
}

// For the hypotheses that need a reconfiguration: the cost of the found path's own steps —
// certifying its slide (segment 0, within CF_i) plus relax() from the pose the slide reaches
// (where the transition exists) — against bm_relax's full call, which first tries transitions
// at the start pose, where one of CF_j's pairs is far from touching.
void bm_relax_after_slide(benchmark::State& state) {
  const Relax_scene& s = relax_scene(static_cast<int>(state.range(0)));
  const auto k = static_cast<std::size_t>(state.range(1));
  const Contact_formation& target = s.targets.at(k);
  const Relax_result full = relax(*s.a, *s.b, s.from, target);
  if (!full.reconfigured || full.path.segments.size() < 2) {
    state.SkipWithError("not a reconfigured hypothesis");
    return;
  }
  Contact_path slide = full.path;
  slide.segments.resize(1);
  const Pose there = segment_start_poses(slide).back();
  std::uint64_t certifications = 0;
  std::string status;
  for (auto _ : state) {
    benchmark::DoNotOptimize(certify(*s.a, *s.b, slide).certified);
    const Relax_result r = relax(*s.a, *s.b, there, target);
    certifications += 1 + r.stats.certifications;
    if (status.empty()) status = to_string(r.status);
  }
  state.SetLabel(s.name + " -> " + to_string(target) + ": slide + relax from its end: " + status);
  state.counters["certifications"] = static_cast<double>(certifications) / static_cast<double>(state.iterations());
}

// Every hypothesis of the scene per iteration; counters over hypotheses of the mean CPU time
// of one call.
void bm_relax_all(benchmark::State& state) {
  const Relax_scene& s = relax_scene(static_cast<int>(state.range(0)));
  std::vector<double> total(s.targets.size(), 0.0);
  std::size_t found = 0;
  for (auto _ : state) {
    found = 0;
    for (std::size_t k = 0; k < s.targets.size(); ++k) {
      const double t0 = thread_cpu_seconds();
      const Relax_result r = relax(*s.a, *s.b, s.from, s.targets[k]);
      total[k] += thread_cpu_seconds() - t0;
      found += r.status == Relax_status::found;
    }
  }
  const double n = static_cast<double>(state.iterations());
  std::vector<double> ms;
  for (double t : total) ms.push_back(1e3 * t / n);
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t m = sorted.size();
  const double median = m % 2 ? sorted[m / 2] : (sorted[m / 2 - 1] + sorted[m / 2]) / 2;
  double mean = 0;
  for (double x : ms) mean += x / static_cast<double>(m);
  state.counters["median_ms"] = median;
  state.counters["mean_ms"] = mean;
  state.counters["max_ms"] = sorted.back();
  state.counters["min_ms"] = sorted.front();
  state.counters["found"] = static_cast<double>(found);
  state.SetLabel(s.name + ": " + std::to_string(m) + " hypotheses");
}

}  // namespace

// (pair, case): pair 0 = cube / table (12 faces), 1 = prism194 / table (202 faces);
// case 0 far, 1 clear, 2 graze, 3 dip.
BENCHMARK(bm_certify_swing)->ArgsProduct({{0, 1}, {0, 1, 2, 3}})->Unit(benchmark::kMicrosecond);
// (pair, case, solver): solver 0 CA/OBBRSS, 1 naive/OBBRSS, 2 CA/RSS.
BENCHMARK(bm_fcl_swing)->ArgsProduct({{0, 1}, {0, 1, 2, 3}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_certify_tilt)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);
// (scene, target): scene 0 = the flat cube's 17 hypotheses, 1 = the corner box's 7.
BENCHMARK(bm_relax)->ArgsProduct({{0}, benchmark::CreateDenseRange(0, 16, 1)})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_relax)->ArgsProduct({{1}, benchmark::CreateDenseRange(0, 6, 1)})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_relax_after_slide)->ArgsProduct({{0}, {0, 8}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_relax_all)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
