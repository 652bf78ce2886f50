// cstate/kernel/read_polyhedron.hpp — reading OFF and OBJ models with exact numbers.
//
// Numbers are read exactly (parse_rational): integers, fractions p/q, finite decimals.
// OFF: optional "OFF" header line, then "nv nf ne", nv vertex lines "x y z", nf face lines
//   "k i1 ... ik" (0-based); '#' starts a comment. Extra trailing tokens on a vertex line
//   (e.g. colours) are rejected, counts must match the data exactly.
// OBJ: "v x y z [w]" (w must be 1 if present), "f a b c ..." with 1-based or negative
//   indices, "a/b/c" forms allowed (texture/normal indices ignored); vn/vt/o/g/s/usemtl/
//   mtllib lines ignored; anything else rejected.
// Every error throws Input_error with "<file>:<line>: <what is wrong>", and then the
// Polyhedron constructor validates the mesh.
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
