#include "obj.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace facegen {

namespace {

struct Lines {
  std::string_view text;
  std::size_t pos = 0;
  int number = 0;
  bool next(std::string_view& line) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++number;
    return true;
  }
};

void skipSpace(std::string_view& s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
}

std::string where(const std::string& name, int line) { return name + ":" + std::to_string(line) + ": "; }

float number(std::string_view& s, const std::string& name, int line) {
  skipSpace(s);
  float x = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc{} || !std::isfinite(x)) throw InputError(where(name, line) + "expected a number");
  s.remove_prefix(std::size_t(p - s.data()));
  return x;
}

// One "v/vt/vn" corner; returns false at the end of the line.
bool corner(std::string_view& s, int& v, int& t, const std::string& name, int line) {
  skipSpace(s);
  if (s.empty()) return false;
  auto idx = [&](int& out) {
    long x = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (ec != std::errc{} || x == 0) throw InputError(where(name, line) + "bad face index");
    if (x < 0) throw InputError(where(name, line) + "relative (negative) face indices are not supported");
    s.remove_prefix(std::size_t(p - s.data()));
    out = int(x - 1);
  };
  idx(v);
  t = -1;
  if (!s.empty() && s.front() == '/') {
    s.remove_prefix(1);
    if (!s.empty() && s.front() != '/') idx(t);
    if (!s.empty() && s.front() == '/') {
      s.remove_prefix(1);
      int n = 0;
      idx(n);  // normals are recomputed
    }
  }
  if (!s.empty() && s.front() != ' ' && s.front() != '\t') throw InputError(where(name, line) + "bad face corner");
  return true;
}

}  // namespace

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

ObjMesh parseObj(std::string_view text, const std::string& name) {
  ObjMesh m;
  Lines lines{text};
  std::string_view line;
  while (lines.next(line)) {
    skipSpace(line);
    if (line.size() < 2) continue;
    if (line[0] == 'v' && line[1] == ' ') {
      line.remove_prefix(2);
      float x = number(line, name, lines.number), y = number(line, name, lines.number), z = number(line, name, lines.number);
      m.v.emplace_back(x, y, z);
    } else if (line[0] == 'v' && line[1] == 't' && line.size() > 2 && line[2] == ' ') {
      line.remove_prefix(3);
      float u = number(line, name, lines.number), v = number(line, name, lines.number);
      m.vt.emplace_back(u, v);
    } else if (line[0] == 'f' && line[1] == ' ') {
      line.remove_prefix(2);
      ObjFace f;
      int n = 0, v = 0, t = 0;
      while (corner(line, v, t, name, lines.number)) {
        if (n == 4) throw InputError(where(name, lines.number) + "faces with more than 4 corners are not supported");
        if (v >= int(m.v.size())) throw InputError(where(name, lines.number) + "vertex index " + std::to_string(v + 1) + " out of range");
        if (t >= int(m.vt.size())) throw InputError(where(name, lines.number) + "uv index " + std::to_string(t + 1) + " out of range");
        f.v[std::size_t(n)] = v;
        f.t[std::size_t(n)] = t;
        ++n;
      }
      if (n < 3) throw InputError(where(name, lines.number) + "a face needs at least 3 corners");
      f.n = n;
      m.f.push_back(f);
    }
  }
  if (m.v.empty()) throw InputError(name + ": no vertices");
  if (m.f.empty()) throw InputError(name + ": no faces");
  return m;
}

std::vector<glm::vec3> parseObjPositions(std::string_view text, const std::string& name, std::size_t expected) {
  std::vector<glm::vec3> v;
  v.reserve(expected);
  Lines lines{text};
  std::string_view line;
  while (lines.next(line)) {
    skipSpace(line);
    if (line.size() < 2 || line[0] != 'v' || line[1] != ' ') continue;
    line.remove_prefix(2);
    float x = number(line, name, lines.number), y = number(line, name, lines.number), z = number(line, name, lines.number);
    v.emplace_back(x, y, z);
  }
  if (v.size() != expected)
    throw InputError(name + ": " + std::to_string(v.size()) + " vertices, expected " + std::to_string(expected) +
                     " (the neutral mesh's count)");
  return v;
}

}  // namespace facegen
