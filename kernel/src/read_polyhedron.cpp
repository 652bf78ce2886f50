// OFF and OBJ readers with exact numbers (see read_polyhedron.hpp for the accepted forms).
#include "cstate/kernel/read_polyhedron.hpp"

#include "cstate/kernel/error.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string_view>
#include <sstream>

namespace cstate {
namespace {

struct Line {
  int number;
  std::vector<std::string> tokens;
};

// Splits into non-empty lines of white-space separated tokens, '#' to end of line ignored.
std::vector<Line> tokenize(const std::string& text, const std::string& name) {
  std::vector<Line> out;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  while (std::getline(in, raw)) {
    ++number;
    if (auto h = raw.find('#'); h != std::string::npos) raw.resize(h);
    for (char c : raw) {
      auto u = static_cast<unsigned char>(c);
      if (u == 0 || (u < 32 && !std::isspace(u)) || u >= 127)
        throw Input_error(name + ":" + std::to_string(number) + ": unexpected binary or non-ASCII character");
    }
    std::istringstream ls(raw);
    Line l{number, {}};
    for (std::string t; ls >> t;) l.tokens.push_back(t);
    if (!l.tokens.empty()) out.push_back(std::move(l));
  }
  return out;
}

[[noreturn]] void fail_at(const std::string& name, int line, const std::string& msg) {
  throw Input_error(name + ":" + std::to_string(line) + ": " + msg);
}

Rational number_at(const std::string& name, int line, const std::string& token, const char* what) {
  try {
    return parse_rational(token);
  } catch (const Input_error& e) {
    fail_at(name, line, std::string("bad ") + what + ": " + e.what());
  }
}

long count_at(const std::string& name, int line, const std::string& token, const char* what) {
  bool ok = !token.empty() && token.size() <= 9 &&
            std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!ok) fail_at(name, line, std::string("bad ") + what + " '" + excerpt(token) + "' (expected a non-negative integer)");
  return std::stol(token);
}

// The header keyword [ST][C][N][4][n]OFF of Geomview's OFF: which optional values follow the
// coordinates on a vertex line (normal, colour, texture coordinates), and whether a
// dimension precedes the counts.
struct Off_header {
  bool texture = false, colour = false, normal = false, homogeneous = false, dimension = false;
  std::string keyword;
};

std::optional<Off_header> off_keyword(const std::string& t) {
  if (t.size() < 3 || t.compare(t.size() - 3, 3, "OFF") != 0) return std::nullopt;
  Off_header h;
  h.keyword = t;
  std::string_view p(t.data(), t.size() - 3);
  auto take = [&](std::string_view prefix) {
    if (p.substr(0, prefix.size()) != prefix) return false;
    p.remove_prefix(prefix.size());
    return true;
  };
  h.texture = take("ST");
  h.colour = take("C");
  h.normal = take("N");
  h.homogeneous = take("4");
  h.dimension = take("n");
  if (!p.empty()) return std::nullopt;
  return h;
}

bool is_integer_token(const std::string& t) {
  return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Token cursor over the header: the tokens after the keyword on its line, then the next lines.
struct Cursor {
  const std::vector<Line>& lines;
  std::size_t li = 0, ti = 0;
  bool at_end() const { return li >= lines.size(); }
  void next_line_if_done() {
    if (!at_end() && ti >= lines[li].tokens.size()) {
      ++li;
      ti = 0;
    }
  }
};

}  // namespace

Polyhedron parse_off(const std::string& text, const std::string& name) {
  auto lines = tokenize(text, name);
  if (lines.empty()) throw Input_error(name + ": the file is empty (expected an OFF header)");
  Cursor c{lines};
  Off_header hdr;
  const std::string& first = lines[0].tokens[0];
  if (auto h = off_keyword(first)) {
    hdr = *h;
    if (hdr.homogeneous)
      fail_at(name, lines[0].number, "'" + first + "': homogeneous coordinates (4OFF) are not supported");
    c.ti = 1;
    if (c.ti < lines[0].tokens.size() && lines[0].tokens[1] == "BINARY")
      fail_at(name, lines[0].number, "binary OFF is not supported (write the model as text OFF)");
    c.next_line_if_done();
    if (hdr.dimension) {
      if (c.at_end()) throw Input_error(name + ": the file ends after the " + first + " header (expected the dimension)");
      const std::string& d = lines[c.li].tokens[c.ti];
      if (d != "3")
        fail_at(name, lines[c.li].number, "dimension '" + excerpt(d) + "' after " + first +
                                              " is not supported (cstate models are 3-dimensional)");
      ++c.ti;
      c.next_line_if_done();
    }
  } else if (!std::isdigit(static_cast<unsigned char>(first[0]))) {
    fail_at(name, lines[0].number, "expected 'OFF' or the counts line, found '" + excerpt(first) +
                                       "' (accepted headers: OFF, COFF, NOFF, CNOFF, STOFF, nOFF, ...)");
  }
  if (c.at_end()) throw Input_error(name + ": the file ends after the OFF header (expected 'nv nf ne')");
  const Line& header = lines[c.li];
  std::vector<std::string> counts(header.tokens.begin() + static_cast<std::ptrdiff_t>(c.ti), header.tokens.end());
  if (counts.size() != 3 && counts.size() != 2)
    fail_at(name, header.number, "expected the counts 'nv nf ne', found " + std::to_string(counts.size()) + " tokens");
  const long nv = count_at(name, header.number, counts[0], "vertex count");
  const long nf = count_at(name, header.number, counts[1], "face count");
  if (counts.size() == 3) count_at(name, header.number, counts[2], "edge count");
  std::size_t li = c.li + 1;
  // Never reserve more than the file holds: each vertex and each face takes a line.
  const std::size_t left = lines.size() - li;

  // Vertex lines: x y z, then the values the header declares: a normal (3), a colour
  // (3 or 4: RGB or RGBA), texture coordinates (2). They must be numbers; they are ignored.
  const std::size_t fixed = 3 + (hdr.normal ? 3 : 0) + (hdr.texture ? 2 : 0);
  auto vertex_shape = [&]() {
    std::string s = "3 coordinates";
    if (hdr.normal) s += ", a normal (3 values)";
    if (hdr.colour) s += ", a colour (3 or 4 values)";
    if (hdr.texture) s += ", texture coordinates (2 values)";
    if (hdr.normal || hdr.colour || hdr.texture) s += " (" + hdr.keyword + ")";
    return s;
  };
  std::vector<Vec3> points;
  points.reserve(std::min(static_cast<std::size_t>(nv), left));
  for (long i = 0; i < nv; ++i, ++li) {
    if (li >= lines.size())
      throw Input_error(name + ": the file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                        " vertices");
    const Line& l = lines[li];
    const std::size_t n = l.tokens.size();
    const bool ok = hdr.colour ? (n == fixed + 3 || n == fixed + 4) : n == fixed;
    if (!ok)
      fail_at(name, l.number, "vertex " + std::to_string(i) + " needs " + vertex_shape() + ", found " +
                                  std::to_string(n) + " tokens");
    points.emplace_back(number_at(name, l.number, l.tokens[0], "coordinate"),
                        number_at(name, l.number, l.tokens[1], "coordinate"),
                        number_at(name, l.number, l.tokens[2], "coordinate"));
    for (std::size_t k = 3; k < n; ++k)
      if (!is_rational_token(l.tokens[k])) number_at(name, l.number, l.tokens[k], "vertex attribute");
  }

  // Face lines: k i1 ... ik, optionally followed by a face colour of 3 or 4 values (RGB or
  // RGBA). Extra values are a colour only when the header declares colours (C) or when one
  // of them is not a plain integer (".7", "0.5"): three or four integers after the list of a
  // plain OFF could as well be a miscounted face and are refused.
  std::vector<std::vector<int>> faces;
  faces.reserve(std::min(static_cast<std::size_t>(nf), lines.size() - std::min(li, lines.size())));
  for (long f = 0; f < nf; ++f, ++li) {
    if (li >= lines.size())
      throw Input_error(name + ": the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    const Line& l = lines[li];
    const long k = count_at(name, l.number, l.tokens[0], "face vertex count");
    const long listed = static_cast<long>(l.tokens.size()) - 1;
    if (listed != k) {
      const long extra = listed - k;
      bool colour = extra == 3 || extra == 4;
      if (colour && !hdr.colour)
        colour = std::any_of(l.tokens.begin() + 1 + k, l.tokens.end(), [](const std::string& t) { return !is_integer_token(t); });
      if (!colour)
        fail_at(name, l.number, "face " + std::to_string(f) + " announces " + std::to_string(k) + " vertices but lists " +
                                    std::to_string(listed) +
                                    (extra > 0 ? " (a face colour after the list has 3 or 4 values, at least one "
                                                 "of them not an integer unless the header is COFF)"
                                               : ""));
      for (long j = k + 1; j <= listed; ++j) {
        const std::string& t = l.tokens[static_cast<std::size_t>(j)];
        if (!is_rational_token(t)) number_at(name, l.number, t, "face colour");
      }
    }
    std::vector<int> F;
    F.reserve(static_cast<std::size_t>(k));
    for (long j = 1; j <= k; ++j) {
      long idx = count_at(name, l.number, l.tokens[static_cast<std::size_t>(j)], "vertex index");
      if (idx >= nv)
        fail_at(name, l.number, "face " + std::to_string(f) + " refers to vertex " + std::to_string(idx) +
                                    ", but there are only " + std::to_string(nv) + " vertices");
      F.push_back(static_cast<int>(idx));
    }
    faces.push_back(std::move(F));
  }
  if (li < lines.size())
    fail_at(name, lines[li].number, "unexpected data after the last face (the counts say " + std::to_string(nv) +
                                        " vertices and " + std::to_string(nf) + " faces)");
  return Polyhedron(std::move(points), std::move(faces), name);
}

Polyhedron parse_obj(const std::string& text, const std::string& name) {
  auto lines = tokenize(text, name);
  if (lines.empty()) throw Input_error(name + ": the file is empty (expected 'v' and 'f' lines)");
  std::vector<Vec3> points;
  std::vector<std::vector<int>> faces;
  std::vector<int> face_lines;
  std::vector<std::vector<long>> raw_faces;
  for (const Line& l : lines) {
    const std::string& kw = l.tokens[0];
    if (kw == "v") {
      if (l.tokens.size() != 4 && l.tokens.size() != 5)
        fail_at(name, l.number, "a vertex needs 3 coordinates (and an optional w = 1), found " +
                                    std::to_string(l.tokens.size() - 1) + " numbers");
      if (l.tokens.size() == 5 && number_at(name, l.number, l.tokens[4], "w") != 1)
        fail_at(name, l.number, "homogeneous vertex with w != 1 is not supported");
      points.emplace_back(number_at(name, l.number, l.tokens[1], "coordinate"),
                          number_at(name, l.number, l.tokens[2], "coordinate"),
                          number_at(name, l.number, l.tokens[3], "coordinate"));
    } else if (kw == "f") {
      if (l.tokens.size() < 4)
        fail_at(name, l.number, "a face needs at least 3 vertices, found " + std::to_string(l.tokens.size() - 1));
      std::vector<long> F;
      for (std::size_t j = 1; j < l.tokens.size(); ++j) {
        std::string t = l.tokens[j].substr(0, l.tokens[j].find('/'));
        bool neg = !t.empty() && t[0] == '-';
        std::string digits = neg ? t.substr(1) : t;
        long idx = count_at(name, l.number, digits, "vertex index");
        if (idx == 0) fail_at(name, l.number, "vertex index 0 (OBJ indices start at 1)");
        // Resolve relative indices against the vertices read so far.
        long resolved = neg ? static_cast<long>(points.size()) - idx : idx - 1;
        if (resolved < 0 || (neg && resolved >= static_cast<long>(points.size())))
          fail_at(name, l.number, "vertex index " + excerpt(l.tokens[j]) + " refers to no vertex");
        F.push_back(resolved);
      }
      raw_faces.push_back(std::move(F));
      face_lines.push_back(l.number);
    } else if (kw == "vn" || kw == "vt" || kw == "vp" || kw == "o" || kw == "g" || kw == "s" || kw == "usemtl" ||
               kw == "mtllib" || kw == "l") {
      continue;
    } else {
      fail_at(name, l.number, "unknown OBJ statement '" + excerpt(kw) + "'");
    }
  }
  for (std::size_t f = 0; f < raw_faces.size(); ++f) {
    std::vector<int> F;
    for (long idx : raw_faces[f]) {
      if (idx >= static_cast<long>(points.size()))
        fail_at(name, face_lines[f], "vertex index " + std::to_string(idx + 1) + " refers to no vertex (there are " +
                                         std::to_string(points.size()) + ")");
      F.push_back(static_cast<int>(idx));
    }
    faces.push_back(std::move(F));
  }
  return Polyhedron(std::move(points), std::move(faces), name);
}

Polyhedron read_polyhedron(const std::string& path) {
  std::string ext;
  if (auto dot = path.find_last_of('.'); dot != std::string::npos && path.find_last_of('/') + 1 <= dot) {
    ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  }
  if (ext != "off" && ext != "obj")
    throw Input_error("'" + path + "': unknown model format (expected a .off or .obj file)");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Input_error("cannot read '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Input_error("cannot open '" + path + "': " + std::strerror(errno));
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw Input_error("cannot read '" + path + "'");
  const std::string text = buf.str();
  return ext == "off" ? parse_off(text, path) : parse_obj(text, path);
}

}  // namespace cstate
