#include "face_input.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace facegen {

namespace {

using nlohmann::json;

void readNeutral(const std::string& dir, FaceInput& in) {
  const std::string neutralFile = dir + "/generic_neutral_mesh.obj";
  in.mesh = parseObj(readTextFile(neutralFile), neutralFile);
  if (in.mesh.v.size() != kIctVertices)
    throw InputError(neutralFile + ": " + std::to_string(in.mesh.v.size()) + " vertices, expected ICT's " +
                     std::to_string(kIctVertices));
  in.parts = ictFaceParts(in.mesh.f.size(), neutralFile);
  in.partFaces.assign(kPartCount, {});
  for (std::size_t f = 0; f < in.parts.size(); ++f) in.partFaces[std::size_t(in.parts[f])].push_back(f);
}

// Shape names: vertex_indices.json's expressions, ICT's cheekRaiser extras, the pupils.
std::vector<std::string> shapeNames(const std::string& dir) {
  const std::string indexFile = dir + "/vertex_indices.json";
  json index;
  try {
    index = json::parse(readTextFile(indexFile));
  } catch (const json::exception& e) {
    throw InputError(indexFile + ": " + e.what());
  }
  if (!index.contains("expressions") || !index["expressions"].is_array())
    throw InputError(indexFile + ": /expressions: missing or not an array");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < index["expressions"].size(); ++i) {
    const json& n = index["expressions"][i];
    if (!n.is_string()) throw InputError(indexFile + ": /expressions/" + std::to_string(i) + ": not a string");
    names.push_back(n.get<std::string>());
  }
  for (const char* extra : {"cheekRaiser_L", "cheekRaiser_R", kPupilShapes[0], kPupilShapes[1]}) names.push_back(extra);
  return names;
}

void readShapes(const std::string& dir, FaceInput& in) {
  const std::vector<glm::vec3>& v = in.mesh.v;
  for (const std::string& n : shapeNames(dir)) {
    const std::string f = dir + "/" + n + ".obj";
    std::vector<glm::vec3> p = parseObjPositions(readTextFile(f), f, v.size());
    Shape s{n, std::vector<glm::vec3>(p.size())};
    for (std::size_t i = 0; i < p.size(); ++i) s.d[i] = p[i] - v[i];
    in.shapes.push_back(std::move(s));
  }
}

void readIdentityModes(const std::string& dir, FaceInput& in) {
  const std::vector<glm::vec3>& v = in.mesh.v;
  for (int k = 0; k < kIdentityModes; ++k) {
    char n[32];
    std::snprintf(n, sizeof n, "identity%03d.obj", k);
    const std::string f = dir + "/" + n;
    std::vector<glm::vec3> p = parseObjPositions(readTextFile(f), f, v.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = (p[i] - v[i]) * kToMetres;
    in.identity.push_back(std::move(p));
  }
}

}  // namespace

FaceInput readFaceInput(const std::string& dir) {
  FaceInput in;
  readNeutral(dir, in);
  readShapes(dir, in);
  readIdentityModes(dir, in);
  return in;
}

std::vector<std::size_t> partVertices(const FaceInput& in, Part p) {
  std::vector<bool> used(in.mesh.v.size(), false);
  for (std::size_t f : in.partFaces[std::size_t(p)])
    for (int k = 0; k < in.mesh.f[f].n; ++k) used[std::size_t(in.mesh.f[f].v[std::size_t(k)])] = true;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) out.push_back(i);
  return out;
}

}  // namespace facegen
