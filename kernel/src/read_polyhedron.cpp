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
  if (!ok) fail_at(name, line, std::string("bad ") + what + " '" + token + "' (expected a non-negative integer)");
  return std::stol(token);
}

}  // namespace

Polyhedron parse_off(const std::string& text, const std::string& name) {
  auto lines = tokenize(text, name);
  if (lines.empty()) throw Input_error(name + ": the file is empty (expected an OFF header)");
  std::size_t li = 0;
  std::size_t ti = 0;  // token index within the current line
  if (lines[0].tokens[0] == "OFF") {
    ti = 1;
    if (ti == lines[0].tokens.size()) {
      ++li;
      ti = 0;
    }
  } else if (!std::isdigit(static_cast<unsigned char>(lines[0].tokens[0][0]))) {
    fail_at(name, lines[0].number, "expected 'OFF' or the counts line, found '" + lines[0].tokens[0] + "'");
  }
  if (li >= lines.size()) throw Input_error(name + ": the file ends after the OFF header (expected 'nv nf ne')");
  const Line& header = lines[li];
  std::vector<std::string> counts(header.tokens.begin() + static_cast<std::ptrdiff_t>(ti), header.tokens.end());
  if (counts.size() != 3 && counts.size() != 2)
    fail_at(name, header.number, "expected the counts 'nv nf ne', found " + std::to_string(counts.size()) + " tokens");
  const long nv = count_at(name, header.number, counts[0], "vertex count");
  const long nf = count_at(name, header.number, counts[1], "face count");
  if (counts.size() == 3) count_at(name, header.number, counts[2], "edge count");
  ++li;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(nv));
  for (long i = 0; i < nv; ++i, ++li) {
    if (li >= lines.size())
      throw Input_error(name + ": the file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                        " vertices");
    const Line& l = lines[li];
    if (l.tokens.size() != 3)
      fail_at(name, l.number, "vertex " + std::to_string(i) + " needs 3 coordinates, found " +
                                  std::to_string(l.tokens.size()) + " tokens");
    points.emplace_back(number_at(name, l.number, l.tokens[0], "coordinate"),
                        number_at(name, l.number, l.tokens[1], "coordinate"),
                        number_at(name, l.number, l.tokens[2], "coordinate"));
  }
  std::vector<std::vector<int>> faces;
  faces.reserve(static_cast<std::size_t>(nf));
  for (long f = 0; f < nf; ++f, ++li) {
    if (li >= lines.size())
      throw Input_error(name + ": the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    const Line& l = lines[li];
    const long k = count_at(name, l.number, l.tokens[0], "face vertex count");
    if (static_cast<long>(l.tokens.size()) != k + 1)
      fail_at(name, l.number, "face " + std::to_string(f) + " announces " + std::to_string(k) + " vertices but lists " +
                                  std::to_string(l.tokens.size() - 1));
    std::vector<int> F;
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
          fail_at(name, l.number, "vertex index " + l.tokens[j] + " refers to no vertex");
        F.push_back(resolved);
      }
      raw_faces.push_back(std::move(F));
      face_lines.push_back(l.number);
    } else if (kw == "vn" || kw == "vt" || kw == "vp" || kw == "o" || kw == "g" || kw == "s" || kw == "usemtl" ||
               kw == "mtllib" || kw == "l") {
      continue;
    } else {
      fail_at(name, l.number, "unknown OBJ statement '" + kw + "'");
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
