// Identities of the default head: ICT-FaceKit's 100 PCA identity modes
// (assets/face/identity.bin, written by tools/facegen; format in
// docs/face.md) and the weights that pick a face - a reproducible draw of
// standard normals (--identity N) or ICT's own coefficient JSON
// (--identity-file F.json). The identity is baked into a model's rest pose
// once (positions and normals), never blended per frame.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "model/model.hpp"

namespace facsrig::model {

struct IdentityModes {
  std::string source;
  std::uint32_t vertices = 0;             // ICT vertices
  std::vector<std::uint32_t> topo;        // render vertex -> ICT vertex
  std::vector<float> scale;               // per mode: metres per step
  std::vector<std::vector<std::int16_t>> q;  // per mode: 3 per ICT vertex
  std::size_t modes() const { return q.size(); }
};

// Reads identity.bin; errors name the file and the byte offset.
std::variant<IdentityModes, std::string> loadIdentityModes(const std::string& path);
std::variant<IdentityModes, std::string> parseIdentityModes(const std::vector<std::uint8_t>& bytes, const std::string& source);

// Identity 0: all zeros (ICT's generic face). N >= 1: `modes` independent
// standard normals from a generator seeded by N (the same on every platform).
std::vector<float> drawIdentity(std::uint64_t index, std::size_t modes);

// ICT's JSON ({"identity_coefficients": [...]}, as its sample_identity_coeffs.json);
// fewer coefficients than modes leave the rest at 0, more are an error.
std::variant<std::vector<float>, std::string> parseIdentityCoefficients(const std::string& text, const std::string& source,
                                                                        std::size_t modes);
std::variant<std::vector<float>, std::string> loadIdentityCoefficients(const std::string& path, std::size_t modes);

// Bakes identities into a model: keeps the generic rest positions of the
// stream the modes were made for (mesh 0, stream 0, same vertex count) and
// rewrites its positions and normals for each new identity.
class IdentityBaker {
 public:
  // Fails when the model does not match the modes (vertex counts).
  static std::variant<IdentityBaker, std::string> create(const Model& model, IdentityModes modes);
  // Writes generic + sum(w_k x mode_k) into the model's rest positions and
  // recomputes smooth normals (welded per ICT vertex, so uv seams stay smooth).
  // All-zero weights restore the model's own positions and normals exactly.
  // The eyeBlink targets are adapted so the lids still meet (see Closure).
  void apply(Model& model, const std::vector<float>& weights) const;
  std::size_t modes() const { return modes_.modes(); }

 private:
  IdentityModes modes_;
  std::vector<glm::vec3> generic_;  // per ICT vertex
  std::vector<glm::vec3> restPositions_, restNormals_;  // the model's own, for identity 0
  // Blink closure: ICT's eyeBlink deltas are the generic face's; an identity
  // with a taller eye would not close. Each blink vertex instead takes the
  // identity offset of the skin vertex nearest its closed position.
  struct Closure {
    std::size_t target = 0;
    std::vector<glm::vec3> delta;        // the file's deltas
    std::vector<std::uint32_t> near;     // ICT vertex nearest each closed position
  };
  std::vector<Closure> closures_;
  std::vector<std::uint32_t> triangles_;  // all triangles of the stream, in ICT vertices
};

}  // namespace facsrig::model
