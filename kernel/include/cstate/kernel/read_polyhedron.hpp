// cstate/kernel/read_polyhedron.hpp — reading OFF and OBJ models with exact numbers.
//
// Numbers are read exactly (parse_rational): integers, fractions p/q, finite decimals,
// within the limits of number.hpp. '#' starts a comment anywhere (to the end of the line);
// blank lines are ignored. The reader is line-based: one vertex or face per line.
// OFF (Geomview's text OFF, kernel/README.md "Reading OFF" has the exact rules):
//   an optional header keyword [ST][C][N][n]OFF (OFF, COFF, NOFF, CNOFF, STOFF, nOFF, ...;
//   nOFF is followed by the dimension, which must be 3; 4OFF and "OFF BINARY" are refused),
//   then "nv nf [ne]" (on the header line or the next), nv vertex lines "x y z" followed by
//   exactly the values the keyword declares (N: a normal of 3, C: a colour of 3 or 4, ST:
//   2 texture coordinates; numbers, ignored), nf face lines "k i1 ... ik" (0-based),
//   optionally followed by a face colour of 3 or 4 numbers (ignored) — in a file without C
//   at least one of them must not be a plain integer, so that a miscounted face stays an
//   error. Counts must match the data exactly; nothing is reserved beyond what the file holds.
// OBJ: "v x y z [w]" (w must be 1 if present), "f a b c ..." with 1-based or negative
//   indices, "a/b/c" forms allowed (texture/normal indices ignored); vn/vt/o/g/s/usemtl/
//   mtllib lines ignored; anything else rejected.
// Every error throws Input_error with "<file>:<line>: <what is wrong>" (quoting at most ~60
// characters of a token), and then the Polyhedron constructor validates the mesh.
#pragma once

#include "cstate/kernel/polyhedron.hpp"

#include <string>

namespace cstate {

/// Reads a model by extension (.off or .obj, case-insensitive). Throws Input_error for a
/// missing or unreadable file, an unknown extension, a parse error or an invalid mesh.
Polyhedron read_polyhedron(const std::string& path);

/// Parses OFF text. `name` appears in messages.
Polyhedron parse_off(const std::string& text, const std::string& name = "model.off");
/// Parses OBJ text. `name` appears in messages.
Polyhedron parse_obj(const std::string& text, const std::string& name = "model.obj");

}  // namespace cstate
