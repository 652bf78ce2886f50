// cstate/kernel/error.hpp — the typed errors of cstate.
//
// Library code never aborts: a violated precondition or bad input throws one of these, with
// a message that names the element or token at fault. The command-line front end prints
// what() as one line and exits with status 1.
#pragma once

#include <stdexcept>
#include <string>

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

}  // namespace cstate
