// cstate/contact/certify.hpp — exact certification of motion paths and their CF events
// (DESIGN.md §8; method and proof: contact/README.md "Certification" and
// proofs/path-certification.md).
//
// Along a segment every incidence test of detection (rules.hpp) is a sign of a univariate
// polynomial over Q in σ. certify() splits (0, S) at the real roots of the polynomials the
// tests depend on, exactly (kernel/polynomial.hpp), into open cells and instants, decides
// the state on each (the CF, or separated / penetrating), and compares with the claims.
#pragma once

#include "cstate/contact/detect.hpp"
#include "cstate/contact/path.hpp"
#include "cstate/kernel/polynomial.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cstate {

/// A value of a segment parameter: an exact rational or a real algebraic number (the root
/// of an integer polynomial in an isolating interval).
using Parameter = Real_root;

/// The state of A along a piece of a path.
struct Path_state {
  Detect_status status = Detect_status::separated;
  Contact_formation cf;  ///< when status == contact
  friend bool operator==(const Path_state&, const Path_state&) = default;
};
/// "separated", "penetrating" or the CF's text form.
std::string to_string(const Path_state& s);

/// One cell of a segment in its own parameter: an instant σ = at, or the open interval
/// (from, to); from < to in σ (a reversed segment is traversed from `to` down to `from`).
struct Path_cell {
  bool instant = false;
  Parameter from{Rational(0)}, to{Rational(0)};  ///< for an instant, both are the instant
  Path_state state;
};

enum class Violation_kind {
  discontinuity,   ///< the segment does not start where the previous one ended
  wrong_start_cf,  ///< the state at the start pose is not the claimed start CF
  new_contact,     ///< a PC not in the claimed CF appears
  lost_contact,    ///< a PC of the claimed CF is missing
  penetration,     ///< the interiors of A and B meet
  wrong_end_cf,    ///< the state at the segment's end is not the claimed end CF
};
const char* to_string(Violation_kind k);

struct Path_violation {
  std::size_t segment = 0;  ///< the segment (0 for wrong_start_cf)
  Violation_kind kind = Violation_kind::new_contact;
  /// Where, in the segment's parameter: the first bad σ in the order of traversal. When
  /// `instant`, the state is wrong at σ = where exactly (for instance a grazing touch: a
  /// double root); otherwise it is wrong on the open cell that begins right after `where`
  /// in the direction of traversal (`cell` gives both ends).
  bool instant = true;
  Parameter where{Rational(0)};
  Path_cell cell;
  Path_state claimed, found;
  std::vector<Principal_contact> gained, lost;  ///< found \ claimed, claimed \ found
  std::string message;                          ///< one line naming segment, σ and pairs
};

struct Certify_stats {
  std::uint64_t segments = 0;
  std::uint64_t cells = 0;               ///< open cells and instants decided
  std::uint64_t candidate_pairs = 0;     ///< element pairs kept by the swept boxes
  /// Of those, pairs skipped as dominated by a pair touching all along the segment (a PC the
  /// motion keeps, of the same or bounding elements): the CF does not depend on them.
  std::uint64_t dominated_pairs = 0;
  std::uint64_t polynomials = 0;         ///< distinct non-constant polynomials of the tests
  std::uint64_t polynomials_with_roots = 0;  ///< of those, with a root in the segment
  std::uint64_t roots = 0;               ///< distinct breakpoints
  std::uint64_t algebraic_instants = 0;  ///< instants at irrational σ
  /// Element-pair tests per cell or instant decided by the interval filter (the answer holds
  /// on the whole cell), and those that needed the exact polynomial test.
  std::uint64_t filtered_pair_tests = 0;
  std::uint64_t exact_pair_tests = 0;
  /// Pair tests at instants decided without the full exact test by a few exact signs of
  /// quantities that separate the open elements (a corner on a face's edge plane, where two
  /// edges' lines meet), where the filter could not tell.
  std::uint64_t separating_sign_tests = 0;
  /// Candidate pairs whose status on all of [0, S] the interval filters decided at once
  /// (one status all along, or the closed elements certainly apart), and those that needed
  /// exact polynomials in σ (a touch polynomial and its roots, or the pieces between the
  /// roots of the test's polynomials): pairs in contact or incident at an end of the segment
  /// or all along it, where a quantity is exactly zero and no filter answers.
  std::uint64_t pairs_by_filter = 0;
  std::uint64_t pairs_exact = 0;
  std::uint64_t calls = 0;               ///< certify() calls
  double seconds = 0;                    ///< wall time in certify() (not in the JSON: not deterministic)
  /// When set (by the caller, before the calls), the wall time of each segment's analysis
  /// is split into: setting up (the segment's polynomials, swept boxes, candidate pairs);
  /// the pairs the filters decided; the pairs that needed exact polynomials (with their
  /// incidence roots); the cells (detect at each cell's sample, the instants). Off by
  /// default: it costs two clock reads per pair. Not in the JSON (not deterministic).
  bool time_phases = false;
  double seconds_setup = 0, seconds_filter_pairs = 0, seconds_exact_pairs = 0, seconds_cells = 0;

  Certify_stats& operator+=(const Certify_stats& o) {
    calls += o.calls;
    seconds += o.seconds;
    segments += o.segments;
    cells += o.cells;
    candidate_pairs += o.candidate_pairs;
    dominated_pairs += o.dominated_pairs;
    polynomials += o.polynomials;
    polynomials_with_roots += o.polynomials_with_roots;
    roots += o.roots;
    algebraic_instants += o.algebraic_instants;
    filtered_pair_tests += o.filtered_pair_tests;
    exact_pair_tests += o.exact_pair_tests;
    separating_sign_tests += o.separating_sign_tests;
    pairs_by_filter += o.pairs_by_filter;
    pairs_exact += o.pairs_exact;
    seconds_setup += o.seconds_setup;
    seconds_filter_pairs += o.seconds_filter_pairs;
    seconds_exact_pairs += o.seconds_exact_pairs;
    seconds_cells += o.seconds_cells;
    return *this;
  }
};

struct Certify_result {
  bool certified = false;
  std::optional<Path_violation> violation;  ///< the first one along the path
};

/// Decides exactly whether `path` is what it claims: the start pose is in start_cf; every
/// segment is continuous, its state is `cf` at every σ of the open interval (0, S) and its
/// `final_cf()` at the end of the traversal. A claimed CF [] means separated. Stops at the
/// first violation (in the order of traversal).
Certify_result certify(const Contact_body& a, const Contact_body& b, const Contact_path& path,
                       Certify_stats* stats = nullptr);

/// The cells of one segment curve over [0, S]: instants at 0 and S, the open cells between
/// consecutive breakpoints and the instants at them, in increasing σ. Consecutive cells
/// with the same state are not merged.
std::vector<Path_cell> segment_cells(const Contact_body& a, const Contact_body& b, const Segment_curve& curve,
                                     Certify_stats* stats = nullptr);

/// One run of the CF sequence along a path: a maximal stretch of one state, from (segment,
/// σ) to (segment, σ), in the order of traversal.
struct Path_event {
  Path_state state;
  std::size_t from_segment = 0, to_segment = 0;
  Parameter from{Rational(0)}, to{Rational(0)};
  bool instant = false;  ///< the run is one instant
};
/// The CF sequence along the path (runs of equal state merged), from the start pose on.
/// Discontinuous segments are analysed as they are (their curves from the previous end).
std::vector<Path_event> path_events(const Contact_body& a, const Contact_body& b, const Contact_path& path,
                                    Certify_stats* stats = nullptr);

}  // namespace cstate
