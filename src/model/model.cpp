#include "model/model.hpp"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

namespace facsrig::model {

glm::mat4 Node::localMatrix() const {
  if (hasMatrix) return matrix;
  return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

void Bounds::add(const glm::vec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
  } else {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
}

std::vector<glm::mat4> Model::restWorldMatrices() const {
  std::vector<glm::mat4> world;
  worldMatrices([this](std::size_t n) { return nodes[n].localMatrix(); }, world);
  return world;
}

void Model::worldMatrices(const std::function<glm::mat4(std::size_t node)>& local, std::vector<glm::mat4>& world) const {
  world.assign(nodes.size(), glm::mat4(1.0f));
  // Parents before children: walk from the roots (the loader rejects cycles).
  std::vector<int> stack(roots.rbegin(), roots.rend());
  std::vector<bool> seen(nodes.size(), false);
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (seen[std::size_t(n)]) continue;
    seen[std::size_t(n)] = true;
    const Node& node = nodes[std::size_t(n)];
    const glm::mat4 parent = node.parent >= 0 ? world[std::size_t(node.parent)] : glm::mat4(1.0f);
    world[std::size_t(n)] = parent * local(std::size_t(n));
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back(*it);
  }
}

std::vector<glm::mat4> jointMatrices(const Skin& skin, const std::vector<glm::mat4>& world) {
  std::vector<glm::mat4> out(skin.joints.size(), glm::mat4(1.0f));
  for (std::size_t j = 0; j < out.size(); ++j)
    if (std::size_t(skin.joints[j]) < world.size()) out[j] = world[std::size_t(skin.joints[j])] * skin.inverseBind[j];
  return out;
}

glm::mat4 blendJoints(const std::vector<glm::mat4>& joints, glm::u16vec4 index, glm::vec4 weight) {
  glm::mat4 m(0.0f);
  for (int k = 0; k < 4; ++k)
    if (weight[k] > 0.0f && index[k] < joints.size()) m += weight[k] * joints[index[k]];
  return m;
}

Bounds Model::restBounds() const {
  Bounds b;
  const auto world = restWorldMatrices();
  std::vector<std::vector<glm::mat4>> perSkin(skins.size());  // once per skin, however many nodes use it
  for (std::size_t k = 0; k < skins.size(); ++k) perSkin[k] = jointMatrices(skins[k], world);
  static const std::vector<glm::mat4> none;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].mesh < 0) continue;
    const std::vector<glm::mat4>& joints = nodes[n].skin >= 0 ? perSkin[std::size_t(nodes[n].skin)] : none;
    for (const VertexStream& s : meshes[std::size_t(nodes[n].mesh)].streams)
      for (std::size_t v = 0; v < s.positions.size(); ++v) {
        // Skinned vertices are placed by their joints alone, as the renderer draws them.
        const glm::mat4& m = joints.empty() || s.joints.empty() ? world[n] : blendJoints(joints, s.joints[v], s.weights[v]);
        b.add(glm::vec3(m * glm::vec4(s.positions[v], 1.0f)));
      }
  }
  return b;
}

Bounds Model::framingBounds() const {
  const int f = findNode("frame");
  if (f < 0 || nodes[std::size_t(f)].mesh >= 0) return restBounds();
  const glm::mat4 w = restWorldMatrices()[std::size_t(f)];
  const Bounds unit{glm::vec3(-1.0f), glm::vec3(1.0f), false};
  Bounds b;
  for (int k = 0; k < 8; ++k) b.add(glm::vec3(w * glm::vec4(unit.corner(k), 1.0f)));
  return b;
}

std::size_t Model::vertexCount() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes)
    for (const VertexStream& s : m.streams) n += s.positions.size();
  return n;
}

std::size_t Model::triangleCount() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes)
    for (const Primitive& p : m.primitives) n += p.indices.size() / 3;
  return n;
}

int Model::findNode(const std::string& name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return int(i);
  return -1;
}

}  // namespace facsrig::model
