// `facsrig inspect MODEL`: what a glTF character contains (meshes, morph
// targets, nodes, materials, wrinkle maps) and which AUs a profile can drive
// on it - the first thing to run on a new character.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "app/commands.hpp"
#include "model/gltf_loader.hpp"
#include "render/pose_binding.hpp"
#include "app/render_setup.hpp"
#include "runtime/run_options.hpp"

namespace facsrig::app {
namespace {

struct InspectSettings {
  std::string model;
  std::string profile;
};

const char* alphaName(model::AlphaMode a) {
  return a == model::AlphaMode::Blend ? "blend" : a == model::AlphaMode::Mask ? "mask" : "opaque";
}

void printNode(const model::Model& m, int n, const std::vector<bool>& joint, int depth, std::ostream& out) {
  const model::Node& node = m.nodes[std::size_t(n)];
  out << "  " << std::string(std::size_t(depth) * 2, ' ') << (node.name.empty() ? "(unnamed)" : node.name);
  if (node.mesh >= 0) out << "  [mesh " << m.meshes[std::size_t(node.mesh)].name << "]";
  if (node.skin >= 0) {
    const model::Skin& s = m.skins[std::size_t(node.skin)];
    out << "  [skin " << (s.name.empty() ? std::to_string(node.skin) : s.name) << ", " << s.joints.size() << " joints]";
  }
  // Joints are what a profile's rotate/translate poses on a skinned character.
  if (joint[std::size_t(n)]) out << "  (joint)";
  out << "\n";
  if (depth > 64) return;
  for (int c : node.children) printNode(m, c, joint, depth + 1, out);
}

// Counts, bounds, meshes with their materials.
void printSummary(const model::Model& m, const std::string& path, std::ostream& out) {
  out << "model " << path << ": " << m.meshes.size() << " meshes, " << m.vertexCount() << " vertices, "
      << m.triangleCount() << " triangles, " << m.nodes.size() << " nodes, " << m.materials.size() << " materials, "
      << m.textures.size() << " textures\n";
  const model::Bounds b = m.restBounds();
  out << "bounds (rest pose): min " << b.min.x << " " << b.min.y << " " << b.min.z << ", max " << b.max.x << " "
      << b.max.y << " " << b.max.z << "\n";
  out << "\nmeshes\n";
  for (const auto& mesh : m.meshes) {
    std::size_t verts = 0, tris = 0;
    for (const auto& st : mesh.streams) verts += st.positions.size();
    for (const auto& p : mesh.primitives) tris += p.indices.size() / 3;
    out << "  " << mesh.name << ": " << mesh.primitives.size() << " primitives, " << verts << " vertices, " << tris
        << " triangles, " << mesh.targetNames.size() << " morph targets";
    std::set<std::string> mats;
    for (const auto& p : mesh.primitives)
      mats.insert(p.material >= 0 ? m.materials[std::size_t(p.material)].name : "(default)");
    out << "; materials:";
    for (const auto& n : mats) out << " " << n;
    out << "\n";
  }
}

// Morph targets with the number of vertices each moves, and wrinkle maps.
void printTargets(const model::Model& m, std::ostream& out) {
  out << "\nmorph targets (vertices moved)\n";
  for (const auto& mesh : m.meshes) {
    if (mesh.targetNames.empty()) continue;
    out << "  " << mesh.name << ":";
    for (std::size_t t = 0; t < mesh.targetNames.size(); ++t) {
      std::size_t moved = 0;
      for (const auto& st : mesh.streams) moved += st.targets[t].vertex.size();
      out << (t % 6 == 0 ? "\n    " : "  ") << mesh.targetNames[t] << " (" << moved << ")";
    }
    out << "\n";
    if (mesh.wrinkleMap.texture >= 0) {
      out << "    wrinkle map: texture " << mesh.wrinkleMap.texture << ", regions:";
      for (const auto& r : mesh.wrinkleMap.regions) {
        out << " " << r.name << " (" << r.vertex.size() << " vertices;";
        for (const auto& d : r.drives) out << " " << mesh.targetNames[d.target] << " x" << d.gain;
        out << ")";
      }
      out << "\n";
    }
  }
}

void printNodesAndMaterials(const model::Model& m, std::ostream& out) {
  out << "\nnodes\n";
  std::vector<bool> joint(m.nodes.size(), false);
  for (const model::Skin& s : m.skins)
    for (const int j : s.joints) joint[std::size_t(j)] = true;
  for (int r : m.roots) printNode(m, r, joint, 0, out);
  out << "\nmaterials\n";
  for (const auto& mat : m.materials)
    out << "  " << (mat.name.empty() ? "(unnamed)" : mat.name) << ": " << alphaName(mat.alphaMode)
        << (mat.baseColorTexture >= 0 ? ", base colour texture" : "") << (mat.normalTexture >= 0 ? ", normal map" : "")
        << ", roughness " << mat.roughness << (mat.doubleSided ? ", double-sided" : "") << "\n";
}

// Which channels the profile can drive on this model, in four lists; the
// partial and impossible ones name what is missing.
struct Driveability {
  std::vector<std::string> can, partly, cannot, absent;
};

Driveability driveability(const core::RigProfile& p, const render::PoseBinding& binding) {
  Driveability d;
  const auto& targets = p.targetNames();
  const auto& nodes = p.nodeNames();
  for (core::ChannelId c = 0; c < core::channelCount(); ++c) {
    const std::string& name = core::channel(c).name;
    const auto& mapping = p.mapping(c);
    if (!mapping) {
      d.absent.push_back(name);
      continue;
    }
    std::size_t total = 0, bound = 0;
    std::string missing;
    for (const auto& [t, w] : mapping->targets) {
      ++total;
      if (binding.targetBound(t)) ++bound;
      else missing += " " + targets[t];
    }
    auto node = [&](const std::string& n) {
      ++total;
      const auto idx = std::size_t(std::find(nodes.begin(), nodes.end(), n) - nodes.begin());
      if (idx < nodes.size() && binding.nodeBound(idx)) ++bound;
      else missing += " node " + n;
    };
    for (const auto& r : mapping->rotate) node(r.node);
    for (const auto& t : mapping->translate) node(t.node);
    if (total > 0 && bound == total) d.can.push_back(name);
    else (bound > 0 ? d.partly : d.cannot).push_back(name + " (missing" + missing + ")");
  }
  return d;
}

void printProfile(const core::RigProfile& p, const render::PoseBinding& binding, std::ostream& out) {
  out << "\nprofile " << p.source() << (p.name().empty() ? "" : " (" + p.name() + ")") << "\n";
  const Driveability d = driveability(p, binding);
  auto list = [&](const char* title, const std::vector<std::string>& v, bool wrap) {
    out << "  " << title << " (" << v.size() << "):";
    for (std::size_t i = 0; i < v.size(); ++i) out << ((wrap || i % 12 == 0) ? "\n    " : " ") << v[i];
    out << "\n";
  };
  list("can drive", d.can, false);
  if (!d.partly.empty()) list("can partly drive", d.partly, true);
  if (!d.cannot.empty()) list("cannot drive (targets or nodes missing)", d.cannot, true);
  list("not in the profile", d.absent, false);
  if (!binding.problems().empty()) {
    out << "  profile problems with this model:\n";
    for (const auto& pr : binding.problems()) out << "    " << pr << "\n";
  }
  // Spellings resolved by the ARKit rule, so users see what matched what.
  bool header = false;
  for (std::size_t t = 0; t < p.targetNames().size(); ++t) {
    const std::string mt = binding.modelTargetName(t);
    if (!mt.empty() && mt != p.targetNames()[t]) {
      if (!header) out << "  target names matched by spelling:\n";
      header = true;
      out << "    " << p.targetNames()[t] << " = " << mt << "\n";
    }
  }
}

int runInspect(const InspectSettings& s) {
  auto loaded = model::loadModel(s.model);
  if (auto* e = std::get_if<std::string>(&loaded)) {
    std::cerr << "facsrig inspect: " << *e << "\n";
    return 1;
  }
  const model::Model& m = std::get<model::Model>(loaded);
  printSummary(m, s.model, std::cout);
  printTargets(m, std::cout);
  printNodesAndMaterials(m, std::cout);
  auto profile = runtime::loadProfile(s.profile);
  if (auto* e = std::get_if<std::string>(&profile)) {
    std::cerr << "facsrig inspect: " << *e << "\n";
    return 1;
  }
  const core::RigProfile& p = std::get<core::RigProfile>(profile);
  printProfile(p, render::PoseBinding(m, p), std::cout);
  return 0;
}

}  // namespace

CommandEntry addInspectCommand(CLI::App& app) {
  auto s = std::make_shared<InspectSettings>();
  CLI::App* sub = app.add_subcommand("inspect", "List a glTF model's meshes, morph targets and nodes, and the AUs a profile drives on it");
  sub->add_option("model", s->model, "glTF 2.0 model (.glb or .gltf)")->required();
  sub->add_option("--profile", s->profile, "Rig profile file or built-in name (arkit, openfacs; default: the bundled head's)");
  return {sub, [s] { return runInspect(*s); }};
}

}  // namespace facsrig::app
