// cstate/kernel/error.hpp — the typed errors of cstate.
//
// Library code never aborts: a violated precondition, bad input or an internal
// inconsistency throws one of these, with a message that names the element or token at
// fault. The command-line front end prints what() as one line and exits with status 1 for
// Input_error, 2 for bad usage and 3 for Internal_error (or any other exception).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace cstate {

/// Malformed or invalid input data: a model file, a pose text, an element id, a CF text.
class Input_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A caller broke a documented precondition (the caller's fault, CGAL's "checks" chapter).
class Precondition_error : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Something that cannot happen did: an inconsistency inside cstate (a bug), never the
/// user's bad file. The message starts with "internal error: ".
class Internal_error : public std::logic_error {
 public:
  explicit Internal_error(const std::string& what) : std::logic_error("internal error: " + what) {}
};

/// The longest excerpt of a token or number that a message quotes (in characters).
inline constexpr std::size_t max_quoted_chars = 60;

/// `text` as a message quotes it: unchanged when at most max_chars long, otherwise its
/// first max_chars − 3 characters followed by "..." and the total length, e.g.
/// "123456...(1000000 characters)". Keeps every message short whatever the input holds.
inline std::string excerpt(std::string_view text, std::size_t max_chars = max_quoted_chars) {
  if (text.size() <= max_chars) return std::string(text);
  const std::size_t keep = max_chars > 3 ? max_chars - 3 : 0;
  return std::string(text.substr(0, keep)) + "...(" + std::to_string(text.size()) + " characters)";
}

}  // namespace cstate
