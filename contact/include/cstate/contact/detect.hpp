// cstate/contact/detect.hpp — exact detection of the contact formation at a pose
// (Xiao & Ji §2.1; DESIGN.md §6; the rules are tabulated in contact/README.md).
#pragma once

#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/pose.hpp"

#include <cstdint>
#include <memory>

namespace cstate {

namespace internal {
struct Contact_body_access;
}

enum class Detect_status { separated, penetrating, contact };
const char* to_string(Detect_status s);

struct Detect_result {
  Detect_status status = Detect_status::separated;
  Contact_formation cf;  ///< the principal contacts (status == contact)
};

/// A body prepared for contact detection: the Body of non-penetration plus element boxes
/// and per-face 2-D data. Build once per model.
class Contact_body {
 public:
  explicit Contact_body(const Polyhedron& p);
  ~Contact_body();
  Contact_body(Contact_body&&) noexcept;
  Contact_body& operator=(Contact_body&&) noexcept;

  const Polyhedron& polyhedron() const;
  const Body& body() const;

 private:
  friend struct internal::Contact_body_access;  // internal/detect_internal.hpp
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct Detect_stats {
  std::uint64_t calls = 0;
  std::uint64_t candidate_pairs = 0;   ///< element pairs that passed the box broad phase
  std::uint64_t exact_tests = 0;       ///< pair tests the interval filter ran on and could not decide
  std::uint64_t int128_tests = 0;      ///< pair tests decided exactly on checked 128-bit integers
  std::uint64_t gmp_tests = 0;         ///< pair tests decided on GMP integers (numbers too large)
  std::uint64_t touching_pairs = 0;    ///< pairs whose relative interiors meet
  /// gmp_tests split by element kinds: index 3 · kind(A's element) + kind(B's element),
  /// kinds vertex 0, edge 1, face 2.
  std::uint64_t exact_by_kinds[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
};

/// The exact contact state of A at pose_of_a against B:
///  * separated / penetrating as relation() decides (exact);
///  * contact: the CF — the touching element pairs (relative interiors intersect), minus
///    the non-principal ones (dominated by a touching pair of the same or bounding
///    elements), with degenerate pairs involving a non-convex edge or vertex replaced by
///    non-degenerate PCs with the incident faces (paper, footnote 2), principal rule again.
/// Guarantee: exact; every decision is the sign of a rational expression. Cost: a box tree
/// over B's elements; each candidate pair decided on checked 128-bit integers when the
/// query's integers fit (62 bits), otherwise by intervals with GMP integers only where the
/// intervals cannot decide (contact/README.md, "Exact evaluation").
Detect_result detect(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a,
                     Detect_stats* stats = nullptr);

/// Memoized detection for a batch of queries on one pair of bodies. A GCR growth asks the
/// same poses many times (each segment's start is the previous segment's end, certify() and
/// the motion search both look at a candidate's ends, the reconfiguration targets of a state
/// recur across its hypotheses): 50–80 % of its detect() calls repeat a pose. While a
/// Detect_memo for (a, b) is alive on this thread (they nest: the innermost one is used),
/// detect(a, b, pose) without stats answers a pose it has decided before from memory. The
/// answer is the same — detection is a function of the two bodies and the exact pose, which
/// is the key (compared exactly, hashed on its integers). Calls with other bodies (by
/// address) or with stats are not affected. At most `capacity` poses are kept; past that the
/// memory starts over.
class Detect_memo {
 public:
  Detect_memo(const Contact_body& a, const Contact_body& b, std::size_t capacity = std::size_t(1) << 16);
  ~Detect_memo();
  Detect_memo(const Detect_memo&) = delete;
  Detect_memo& operator=(const Detect_memo&) = delete;
  std::uint64_t hits() const;    ///< calls answered from memory
  std::uint64_t misses() const;  ///< calls decided (and remembered)

  struct Impl;  ///< opaque (detect.cpp)

 private:
  std::unique_ptr<Impl> impl_;
};


}  // namespace cstate
