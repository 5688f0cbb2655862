#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <utility>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl_program.hpp"
#include "render/shaders.hpp"
#include "render/shading.hpp"

namespace facsrig::render {

namespace {

constexpr GLenum kPackInvertMesa = 0x8758;  // GL_PACK_INVERT_MESA
constexpr int kMinCulledTriangles = 1024;  // smaller parts keep their whole index list

// The bench's draw group of a primitive; masked and blended parts are layers.
Stage stageOf(bool layer, Shading s) {
  if (layer || s == Shading::Hair) return Stage::Layers;
  return s == Shading::Skin ? Stage::Skin
         : s == Shading::Eye ? Stage::Eyes
         : s == Shading::MouthInterior ? Stage::Mouth
                                       : Stage::Other;
}

// The box around a stream's positions (empty without any).
model::Bounds boundsOf(const std::vector<glm::vec3>& positions) {
  model::Bounds b;
  if (positions.empty()) return b;
  glm::vec3 lo = positions.front(), hi = lo;
  for (const glm::vec3& p : positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  b.add(lo);
  b.add(hi);
  return b;
}

}  // namespace

std::optional<Antialiasing> antialiasingByName(std::string_view name) {
  if (name == "none" || name == "off") return Antialiasing::None;
  if (name == "fxaa") return Antialiasing::Fxaa;
  if (name == "msaa" || name == "msaa4") return Antialiasing::Msaa4;
  return std::nullopt;
}

std::string_view antialiasingName(Antialiasing a) {
  switch (a) {
    case Antialiasing::None: return "none";
    case Antialiasing::Fxaa: return "fxaa";
    case Antialiasing::Msaa4: return "msaa";
  }
  return "none";
}

std::variant<std::unique_ptr<Renderer>, std::string> Renderer::create(const GlApi& gl, const model::Model& model) {
  std::unique_ptr<Renderer> r(new Renderer(gl, model));
  std::string error;
  if (!r->init(&error)) return "renderer: " + error;
  return r;
}

unsigned Renderer::compile(const char* vs, const char* fs, const char* name, std::string* error) {
  return compileProgram(gl_, vs, fs, name, error);
}

bool Renderer::init(std::string* error) {
  if (!createPrograms(error)) return false;
  createTextures();
  createMeshes();
  if (!prepareSurfaces(error)) return false;
  pose_ = restPose(model_);
  setPose(pose_);
  if (const GLenum e = gl_.GetError(); e != GL_NO_ERROR) {
    *error = "OpenGL error " + std::to_string(e) + " while uploading the model";
    return false;
  }
  return true;
}

// The post-process and backdrop programs; surface variants come with the meshes.
bool Renderer::createPrograms(std::string* error) {
  background_ = compile(shaders::kFullscreenVertex, shaders::kBackgroundFragment, "background", error);
  if (!background_) return false;
  fxaa_ = compile(shaders::kFullscreenVertex, shaders::kFxaaFragment, "fxaa", error);
  if (!fxaa_) return false;
  overlay_ = compile(shaders::kFullscreenVertex, shaders::kOverlayFragment, "overlay", error);
  if (!overlay_) return false;
  copy_ = compile(shaders::kFullscreenVertex, shaders::kCopyFragment, "copy", error);
  if (!copy_) return false;
  gl_.GenVertexArrays(1, &emptyVao_);
  return true;
}

// Every surface variant a primitive can draw with, compiled at start so no
// frame waits for a compile: wrinkled skin with and without the wrinkle map.
bool Renderer::prepareSurfaces(std::string* error) {
  for (const GpuPrimitive& p : primitives_) {
    const model::Material* m = p.material >= 0 ? &model_.materials[std::size_t(p.material)] : nullptr;
    const bool masked = maskedPassOf(p, m);
    for (bool wrinkleMap : {false, true})
      if ((!wrinkleMap || p.wrinkled) && !surfaces_.prepare(variantOf(p, m, masked, wrinkleMap), error)) return false;
  }
  return true;
}

// Blended (drawn last, far to near): glTF BLEND materials and the cornea.
bool Renderer::blendedOf(const GpuPrimitive& p, const model::Material* m) {
  return (m && m->alphaMode == model::AlphaMode::Blend) || p.shading == Shading::Cornea;
}

bool Renderer::maskedPassOf(const GpuPrimitive& p, const model::Material* m) {
  return !blendedOf(p, m) && m && m->alphaMode == model::AlphaMode::Mask;
}

SurfaceVariant Renderer::variantOf(const GpuPrimitive& p, const model::Material* m, bool masked, bool wrinkleMap) {
  SurfaceVariant v;
  v.shading = p.shading;
  v.masked = masked;
  v.baseTexture = m && m->baseColorTexture >= 0;
  v.normalTexture = m && m->normalTexture >= 0;
  v.wrinkleMap = wrinkleMap;
  return v;
}

// Textures once at start: base colours are sRGB, normal and wrinkle maps
// linear; a 1x1 white stands in for a missing texture.
void Renderer::createTextures() {
  std::vector<bool> srgb(model_.textures.size(), false);
  for (const auto& m : model_.materials)
    if (m.baseColorTexture >= 0) srgb[std::size_t(m.baseColorTexture)] = true;
  textures_.resize(model_.textures.size());
  gl_.GenTextures(GLsizei(textures_.size()), textures_.data());
  for (std::size_t i = 0; i < model_.textures.size(); ++i) {
    const auto& t = model_.textures[i];
    gl_.BindTexture(GL_TEXTURE_2D, textures_[i]);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Rows are stored top first; glTF UV (0,0) is the top-left, so upload as is.
    gl_.TexImage2D(GL_TEXTURE_2D, 0, srgb[i] ? GL_SRGB8_ALPHA8 : GL_RGBA8, t.width, t.height, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, t.rgba.data());
    gl_.GenerateMipmap(GL_TEXTURE_2D);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, t.nearest ? GL_NEAREST : GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, t.clampS ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, t.clampT ? GL_CLAMP_TO_EDGE : GL_REPEAT);
  }
  gl_.GenTextures(1, &whiteTexture_);
  const std::uint8_t white[4] = {255, 255, 255, 255};
  gl_.BindTexture(GL_TEXTURE_2D, whiteTexture_);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

// Meshes once at start: each vertex stream is uploaded once however many
// primitives share it; each primitive gets a vertex array over its stream.
void Renderer::createMeshes() {
  meshStreams_.resize(model_.meshes.size());
  for (std::size_t mi = 0; mi < model_.meshes.size(); ++mi) {
    const auto& mesh = model_.meshes[mi];
    for (const auto& s : mesh.streams) {
      meshStreams_[mi].push_back(streams_.size());
      streams_.push_back(createStream(mi, s));
    }
    for (const auto& p : mesh.primitives) primitives_.push_back(createPrimitive(mi, p));
  }
  // Each mouth part darkens over the whole mouth's depth: from the front of
  // its front-most part (the teeth) to the back of its deepest (the throat).
  for (GpuPrimitive& p : primitives_) {
    if (!p.mouth) continue;
    glm::vec2 mouth = p.depth;
    for (const GpuPrimitive& q : primitives_)
      if (q.mouth && q.mesh == p.mesh) mouth = glm::vec2(std::max(mouth.x, q.depth.x), std::min(mouth.y, q.depth.y));
    p.mouthDepth = mouth;
  }
}

// Dynamic positions and normals (morphs rewrite them), static UVs and tangents.
Renderer::GpuStream Renderer::createStream(std::size_t mesh, const model::VertexStream& s) {
  GpuStream g;
  g.mesh = mesh;
  g.blender = std::make_unique<MorphBlender>(s);
  g.bounds = boundsOf(s.positions);
  // Every node showing a skinned mesh has the same skin (the loader checks).
  for (std::size_t n = 0; n < model_.nodes.size() && !s.joints.empty() && !g.skinner; ++n)
    if (model_.nodes[n].mesh == int(mesh) && model_.nodes[n].skin >= 0) {
      g.skinner = std::make_unique<Skinner>(s);
      g.skin = model_.nodes[n].skin;
    }
  const bool dynamic = !s.targets.empty() || g.skinner;
  gl_.GenBuffers(1, &g.positions);
  gl_.BindBuffer(GL_ARRAY_BUFFER, g.positions);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(s.positions.size() * sizeof(glm::vec3)), s.positions.data(),
                 dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  gl_.GenBuffers(1, &g.normals);
  gl_.BindBuffer(GL_ARRAY_BUFFER, g.normals);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(s.normals.size() * sizeof(glm::vec3)), s.normals.data(),
                 dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  gl_.GenBuffers(1, &g.uvs);
  gl_.BindBuffer(GL_ARRAY_BUFFER, g.uvs);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(s.uvs.size() * sizeof(glm::vec2)), s.uvs.data(), GL_STATIC_DRAW);
  if (!s.tangents.empty()) {
    gl_.GenBuffers(1, &g.tangents);
    gl_.BindBuffer(GL_ARRAY_BUFFER, g.tangents);
    // Skinning turns tangents: then they are rewritten too.
    gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(s.tangents.size() * sizeof(glm::vec4)), s.tangents.data(),
                   g.skinner ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  }
  const model::WrinkleMap& wm = model_.meshes[mesh].wrinkleMap;
  if (wm.texture >= 0) {
    g.amounts = std::make_unique<WrinkleAmounts>(wm, s.positions.size());
    gl_.GenBuffers(1, &g.wrinkles);
    gl_.BindBuffer(GL_ARRAY_BUFFER, g.wrinkles);
    gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(s.positions.size() * sizeof(float)), g.amounts->amounts().data(),
                   GL_DYNAMIC_DRAW);
  }
  return g;
}

// Shading from the material name, the centre for sorting blended parts, and
// the vertex array: attributes 0-4 = position, normal, uv, tangent, wrinkle
// amount (the last two left disabled without tangents or a wrinkle map: GL's
// default attribute (0, 0, 0, 1) then reads as no tangent and no wrinkle).
Renderer::GpuPrimitive Renderer::createPrimitive(std::size_t mesh, const model::Primitive& p) {
  GpuPrimitive gp;
  gp.mesh = mesh;
  gp.stream = meshStreams_[mesh][p.stream];
  gp.material = p.material;
  gp.count = int(p.indices.size());
  const MaterialShading ms = shadingOf(p.material >= 0 ? &model_.materials[std::size_t(p.material)] : nullptr);
  gp.shading = ms.shading;
  gp.occlusion = ms.occlusion;
  gp.mouth = ms.mouth;
  const auto& s = model_.meshes[mesh].streams[p.stream];
  glm::vec3 c(0.0f);
  gp.depth = glm::vec2(-1e30f, 1e30f);
  for (std::uint32_t i : p.indices) {
    c += s.positions[i];
    gp.depth = glm::vec2(std::max(gp.depth.x, s.positions[i].z), std::min(gp.depth.y, s.positions[i].z));
  }
  if (!p.indices.empty()) gp.center = c / float(p.indices.size());
  const GpuStream& g = streams_[gp.stream];
  if (g.skinner) {
    std::vector<float> weight(model_.skins[std::size_t(g.skin)].joints.size(), 0.0f);
    for (std::uint32_t i : p.indices)
      for (int k = 0; k < 4; ++k)
        if (s.joints[i][k] < weight.size()) weight[s.joints[i][k]] += s.weights[i][k];
    gp.mainJoint = int(std::max_element(weight.begin(), weight.end()) - weight.begin());
  }
  std::vector<std::uint32_t> indices = p.indices;
  gp.wrinkleFirst = gp.count;
  if (gp.shading == Shading::Skin && g.amounts) {
    gp.wrinkleFirst = int(plainTrianglesFirst(model_.meshes[mesh].wrinkleMap, indices));
    gp.wrinkled = gp.wrinkleFirst < gp.count - gp.count % 3;  // a stray index or two is no triangle
  }
  gl_.GenVertexArrays(1, &gp.vao);
  gl_.BindVertexArray(gp.vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, g.positions);
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  gl_.BindBuffer(GL_ARRAY_BUFFER, g.normals);
  gl_.EnableVertexAttribArray(1);
  gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  gl_.BindBuffer(GL_ARRAY_BUFFER, g.uvs);
  gl_.EnableVertexAttribArray(2);
  gl_.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 8, nullptr);
  if (g.tangents) {
    gl_.BindBuffer(GL_ARRAY_BUFFER, g.tangents);
    gl_.EnableVertexAttribArray(3);
    gl_.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
  }
  if (gp.wrinkled) {
    gl_.BindBuffer(GL_ARRAY_BUFFER, g.wrinkles);
    gl_.EnableVertexAttribArray(4);
    gl_.VertexAttribPointer(4, 1, GL_FLOAT, GL_FALSE, 4, nullptr);
  }
  // Culled on the CPU: large one-sided parts that one node shows (one index
  // list serves one transform); small ones are not worth an upload a frame.
  int instances = 0;
  for (const model::Node& n : model_.nodes) instances += n.mesh == int(mesh);
  const bool oneSided = p.material < 0 || !model_.materials[std::size_t(p.material)].doubleSided;
  if (oneSided && instances == 1 && gp.count >= kMinCulledTriangles * 3) gp.allIndices = indices;
  gp.drawnCount = gp.count;
  gp.drawnWrinkleFirst = gp.wrinkleFirst;
  gl_.GenBuffers(1, &gp.indices);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, gp.indices);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * 4), indices.data(),
                 gp.allIndices.empty() ? GL_STATIC_DRAW : GL_DYNAMIC_DRAW);
  gl_.BindVertexArray(0);
  return gp;
}

Renderer::~Renderer() {
  finishAhead();  // its job uses the streams
  for (auto& p : primitives_) {
    gl_.DeleteVertexArrays(1, &p.vao);
    gl_.DeleteBuffers(1, &p.indices);
  }
  for (auto& s : streams_) {
    const unsigned b[5] = {s.positions, s.normals, s.uvs, s.tangents, s.wrinkles};
    gl_.DeleteBuffers(5, b);  // names 0 (no tangents, no wrinkle map) are ignored
  }
  if (!textures_.empty()) gl_.DeleteTextures(GLsizei(textures_.size()), textures_.data());
  gl_.DeleteTextures(1, &whiteTexture_);
  if (overlayTexture_) gl_.DeleteTextures(1, &overlayTexture_);
  gl_.DeleteVertexArrays(1, &emptyVao_);
  for (unsigned p : {background_, fxaa_, overlay_, copy_})
    if (p) gl_.DeleteProgram(p);
  deleteTargets();
}

// The FXAA, MSAA and backdrop framebuffers, at a size change and at the end.
void Renderer::deleteTargets() {
  Targets& t = targets_;
  if (t.sceneFbo) gl_.DeleteFramebuffers(1, &t.sceneFbo);
  if (t.sceneColor) gl_.DeleteTextures(1, &t.sceneColor);
  if (t.sceneDepth) gl_.DeleteRenderbuffers(1, &t.sceneDepth);
  freeColourDepthTarget(gl_, t.msaa);
  if (t.backdropFbo) gl_.DeleteFramebuffers(1, &t.backdropFbo);
  if (t.backdropColor) gl_.DeleteRenderbuffers(1, &t.backdropColor);
  if (t.msaaBackdropFbo) gl_.DeleteFramebuffers(1, &t.msaaBackdropFbo);
  if (t.msaaBackdropColor) gl_.DeleteRenderbuffers(1, &t.msaaBackdropColor);
  if (t.resolvedBackdropFbo) gl_.DeleteFramebuffers(1, &t.resolvedBackdropFbo);
  if (t.resolvedBackdropColor) gl_.DeleteRenderbuffers(1, &t.resolvedBackdropColor);
  freeColourDepthTarget(gl_, t.frame);
  t = Targets{};
}

void Renderer::restChanged() {
  finishAhead();
  for (GpuPrimitive& p : primitives_) p.ahead.valid = false;  // culled for the old rest shape
  std::size_t si = 0;
  for (std::size_t mi = 0; mi < model_.meshes.size(); ++mi)
    for (const auto& st : model_.meshes[mi].streams) {
      GpuStream& g = streams_[si++];
      g.blender = std::make_unique<MorphBlender>(st);
      if (g.skinner) g.skinner = std::make_unique<Skinner>(st), g.skinned = false;
      g.bounds = boundsOf(st.positions);
      ++g.moves;
      gl_.BindBuffer(GL_ARRAY_BUFFER, g.positions);
      gl_.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(st.positions.size() * sizeof(glm::vec3)), st.positions.data());
      gl_.BindBuffer(GL_ARRAY_BUFFER, g.normals);
      gl_.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(st.normals.size() * sizeof(glm::vec3)), st.normals.data());
    }
  const ModelPose pose = pose_;
  pose_ = restPose(model_);
  setPose(pose);  // the new blenders start at rest: blend the current pose again
}

namespace {

// A mesh's morph weights in a pose; none (all zero) when the pose has fewer meshes.
const std::vector<float>& meshWeights(const std::vector<std::vector<float>>& weights, std::size_t mesh) {
  static const std::vector<float> none;
  return mesh < weights.size() ? weights[mesh] : none;
}

}  // namespace

void Renderer::blendAhead(const ModelPose& next, const Camera& camera, int w, int h) {
  finishAhead();
  if (next.weights == pose_.weights) return;  // the same weights: nothing to blend (a still, a hold)
  aheadWeights_ = next.weights;
  computeWorld(next, aheadWorld_);
  aheadViewProjection_ = camera.projection * camera.view;
  aheadHalfViewport_ = glm::vec2(float(w) * 0.5f, float(h) * 0.5f);
  aheadCentres_ = frameCentres_;  // sampled as this frame is
  // This pose's boxes under the next pose's node matrices: morphing moves
  // them by millimetres to centimetres, within the error bound's slack.
  aheadTrusted_ = projectionTrusted(camera, aheadHalfViewport_, aheadWorld_);
  aheadJob_ = [this] {
    const auto t0 = std::chrono::steady_clock::now();
    bool any = false;
    for (std::size_t si = 0; si < streams_.size(); ++si) {
      GpuStream& g = streams_[si];
      if (g.skinner || !g.blender->blend(meshWeights(aheadWeights_, g.mesh))) continue;
      g.aheadBlended = any = true;
      if (!cpuCulling_ || !aheadTrusted_) continue;
      // The next frame's culling too, for the camera it will most likely have.
      for (GpuPrimitive& p : primitives_) {
        if (p.stream != si || p.allIndices.empty()) continue;
        const glm::mat4& world = aheadWorld_[nodeOf(p)];
        p.aheadFor = aheadViewProjection_ * world;
        p.aheadSize = aheadHalfViewport_;
        p.aheadCentres = aheadCentres_;
        aheadTasks_.push_back({&p, p.aheadFor, glm::determinant(glm::mat3(world)) < 0.0f, &p.ahead});
        g.aheadCulled = true;
      }
    }
    if (!aheadTasks_.empty()) cullPrimitives(aheadTasks_, aheadHalfViewport_, aheadCentres_);
    aheadTasks_.clear();
    aheadMs_ = any ? msSince(t0) : 0.0;
  };
  helper_.start(aheadJob_);
}

void Renderer::finishAhead() { helper_.finish(); }

void Renderer::setPose(const ModelPose& pose) {
  finishAhead();
  pose_ = pose;
  stats_ = {};
  stats_.aheadMs = std::exchange(aheadMs_, 0.0);
  computeWorld(pose_, world_);  // skinning needs the joints' world matrices
  poseSkins();
  for (std::size_t si = 0; si < streams_.size(); ++si) {
    GpuStream& g = streams_[si];
    const std::vector<float>& weights = meshWeights(pose.weights, g.mesh);
    const auto t0 = std::chrono::steady_clock::now();
    // Blended ahead for these weights, the blender has nothing to do but
    // the arrays still differ from the buffers.
    const bool fresh = g.blender->blend(weights, &helper_);
    const bool blended = std::exchange(g.aheadBlended, false) || fresh;
    // The job's culling holds for the positions it blended, up to the first
    // pose after it, and only if that pose blended nothing more.
    if (!std::exchange(g.aheadCulled, false) || fresh)
      for (GpuPrimitive& p : primitives_)
        if (p.stream == si) p.ahead.valid = false;
    const bool creased = g.amounts && g.amounts->update(weights);
    const bool skinned = g.skinner && (blended || !g.skinned || skinMoved_[std::size_t(g.skin)]);
    if (skinned) {
      g.skinner->skin(g.blender->positions(), g.blender->normals(), skinJoints_[std::size_t(g.skin)],
                      skinNormals_[std::size_t(g.skin)], &helper_);
      g.skinned = true;
    }
    stats_.blendMs += msSince(t0);
    const auto t1 = std::chrono::steady_clock::now();
    if (creased) uploadWrinkles(g);
    // What is drawn: skinned vertices, all of which may move with their
    // joints, or blended ones, of which only the range targets touch.
    const bool moved = g.skinner ? skinned : blended;
    const std::vector<glm::vec3>& pos = g.skinner ? g.skinner->positions() : g.blender->positions();
    const std::vector<glm::vec3>& nrm = g.skinner ? g.skinner->normals() : g.blender->normals();
    const std::uint32_t first = g.skinner ? 0 : g.blender->firstMoved();
    const std::uint32_t end = g.skinner ? std::uint32_t(pos.size()) : g.blender->endMoved();
    if (moved) g.bounds = boundsOf(pos), ++g.moves;
    if (moved && end > first) {
      stats_.uploadedVertices += int(end - first);
      const GLintptr offset = GLintptr(first) * 12;
      const GLsizeiptr size = GLsizeiptr(end - first) * 12;
      gl_.BindBuffer(GL_ARRAY_BUFFER, g.positions);
      gl_.BufferSubData(GL_ARRAY_BUFFER, offset, size, pos.data() + first);
      gl_.BindBuffer(GL_ARRAY_BUFFER, g.normals);
      gl_.BufferSubData(GL_ARRAY_BUFFER, offset, size, nrm.data() + first);
    }
    if (skinned && g.tangents) {
      const std::vector<glm::vec4>& t = g.skinner->tangents();
      gl_.BindBuffer(GL_ARRAY_BUFFER, g.tangents);
      gl_.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(t.size() * sizeof(glm::vec4)), t.data());
    }
    stats_.uploadMs += msSince(t1);
  }
  timer_->add(Stage::Blend, stats_.blendMs);
  timer_->add(Stage::Upload, stats_.uploadMs);
  timer_->start();
}

const glm::mat4& Renderer::instanceMatrix(std::size_t n, std::size_t si) const {
  static const glm::mat4 identity(1.0f);
  return streams_[si].skinner ? identity : world_[n];
}

glm::mat4 Renderer::partMatrix(const GpuPrimitive& p, std::size_t n) const {
  const GpuStream& g = streams_[p.stream];
  if (!g.skinner || p.mainJoint < 0) return world_[n];
  const std::vector<glm::mat4>& joints = skinJoints_[std::size_t(g.skin)];
  return std::size_t(p.mainJoint) < joints.size() ? joints[std::size_t(p.mainJoint)] : world_[n];
}

// The joint matrices of each skin a stream uses, once per pose however many
// streams share the skin.
void Renderer::poseSkins() {
  skinJoints_.resize(model_.skins.size());
  skinNormals_.resize(model_.skins.size());
  skinMoved_.assign(model_.skins.size(), 0);
  std::vector<char> done(model_.skins.size(), 0);
  for (const GpuStream& g : streams_) {
    if (!g.skinner || done[std::size_t(g.skin)]) continue;
    const auto k = std::size_t(g.skin);
    done[k] = 1;
    std::vector<glm::mat4> joints = model::jointMatrices(model_.skins[k], world_);
    if (joints == skinJoints_[k]) continue;
    skinJoints_[k] = std::move(joints);
    skinNormals_[k].resize(skinJoints_[k].size());
    for (std::size_t j = 0; j < skinJoints_[k].size(); ++j)
      skinNormals_[k][j] = glm::inverseTranspose(glm::mat3(skinJoints_[k][j]));
    skinMoved_[k] = 1;
  }
}

// The profile's node pose is relative to rest: translation adds, rotation
// follows the rest rotation. The walk itself is the model's.
void Renderer::computeWorld(const ModelPose& pose, std::vector<glm::mat4>& world) const {
  model_.worldMatrices(
      [&](std::size_t n) {
        const model::Node& node = model_.nodes[n];
        const glm::quat r = n < pose.rotation.size() ? pose.rotation[n] : glm::quat(1, 0, 0, 0);
        const glm::vec3 t = n < pose.translation.size() ? pose.translation[n] : glm::vec3(0);
        if (node.hasMatrix) return glm::translate(glm::mat4(1.0f), t) * node.matrix * glm::mat4_cast(r);
        return glm::translate(glm::mat4(1.0f), node.translation + t) * glm::mat4_cast(node.rotation * r) *
               glm::scale(glm::mat4(1.0f), node.scale);
      },
      world);
}

bool Renderer::ensureTargets(int w, int h, Antialiasing aa, std::string* error) {
  Targets& t = targets_;
  if (t.width != w || t.height != h) {
    deleteTargets();
    t.width = w;
    t.height = h;
  }
  if (aa == Antialiasing::Fxaa && !t.sceneFbo) {
    t.sceneColor = makeFrameTexture(gl_, w, h, GL_LINEAR);
    // Colour only: the scene is drawn in the target, this holds the filter's input.
    gl_.GenFramebuffers(1, &t.sceneFbo);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, t.sceneFbo);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.sceneColor, 0);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      *error = "cannot create a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer";
      gl_.DeleteFramebuffers(1, &t.sceneFbo);  // so the next frame tries again instead of using it
      gl_.DeleteTextures(1, &t.sceneColor);
      t.sceneFbo = t.sceneColor = 0;
      return false;
    }
  }
  if (aa == Antialiasing::Msaa4 && !t.msaa.fbo) {
    if (!makeColourDepthTarget(gl_, w, h, 4, t.msaa)) {
      *error = "cannot create a " + std::to_string(w) + "x" + std::to_string(h) + " multisampled framebuffer";
      freeColourDepthTarget(gl_, t.msaa);  // so the next frame tries again instead of using it
      return false;
    }
  }
  return true;
}

void Renderer::drawScene(const Camera& cam, int w, int h, unsigned target, unsigned backdrop,
                         const std::array<int, 4>* only) {
  const auto [x0, y0, x1, y1] = only ? *only : std::array<int, 4>{0, 0, w, h};
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, backdrop);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  gl_.BlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, target);
  timer_->mark(Stage::Backdrop);
  gl_.Viewport(0, 0, w, h);
  gl_.DepthMask(GL_TRUE);
  gl_.ClearDepth(1.0);
  // Whole, even with `only`: llvmpipe clears a whole frame tile by tile as
  // it rasterises, a part of one with a drawn pass (single-sampled frames
  // with the clear cut to the character ran at 0.85-0.98x).
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LEQUAL);
  gl_.Disable(GL_BLEND);
  setLights(cam);
  const std::vector<DrawItem> order = drawOrder(cam);
  timer_->mark(Stage::Setup);
  unsigned current = 0;  // the surface program in use, so a run of one variant binds it once
  for (std::size_t i = 0; i < order.size(); ++i) {
    drawPrimitive(order[i], current);
    // llvmpipe rasterises a scene only once it is flushed. Flush after the
    // skin (most of the character's pixels) so its threads shade it while
    // this thread bins the rest (rasteriser_threads.hpp).
    const bool lastSkin = order[i].pass == kSkinPass && i + 1 < order.size() && order[i + 1].pass != kSkinPass;
    if (lastSkin && skinFlush_) {
      gl_.Flush();
      ++stats_.skinFlushes;
    }
  }
  gl_.DepthMask(GL_TRUE);
  gl_.Disable(GL_BLEND);
  gl_.FrontFace(GL_CCW);
  gl_.BindVertexArray(0);
}

// Soft three-point lighting placed relative to the camera, so every view
// is lit like a portrait: warm key above left, cool fill right, rim behind.
void Renderer::setLights(const Camera& cam) {
  const glm::mat4 vp = cam.projection * cam.view;
  const glm::vec3 back = -cam.forward;
  const glm::vec3 dirs[3] = {glm::normalize(-0.7f * cam.right + 0.55f * cam.up + 0.55f * back),
                             glm::normalize(0.8f * cam.right + 0.05f * cam.up + 0.6f * back),
                             glm::normalize(0.45f * cam.right + 0.55f * cam.up - 0.7f * back)};
  const glm::vec3 colors[3] = {glm::vec3(1.0f, 0.95f, 0.88f) * 1.75f, glm::vec3(0.78f, 0.84f, 0.95f) * 0.42f,
                               glm::vec3(1.0f, 0.98f, 0.95f) * 0.9f};
  const glm::vec3 catchLight = glm::normalize(-0.3f * cam.right + 0.35f * cam.up + back);
  surfaces_.forEach([&](const SurfaceProgram& prog) {
    const int* L = prog.loc;
    gl_.UseProgram(prog.id);
    gl_.UniformMatrix4fv(L[kViewProjection], 1, GL_FALSE, glm::value_ptr(vp));
    gl_.Uniform3fv(L[kCameraPos], 1, glm::value_ptr(cam.position));
    gl_.Uniform3fv(L[kLightDir], 3, glm::value_ptr(dirs[0]));
    gl_.Uniform3fv(L[kLightColor], 3, glm::value_ptr(colors[0]));
    gl_.Uniform3f(L[kSky], 0.17f, 0.18f, 0.21f);
    gl_.Uniform3f(L[kGround], 0.085f, 0.07f, 0.06f);
    gl_.Uniform3fv(L[kCatchLight], 1, glm::value_ptr(catchLight));
  });
}

// Skin first (it hides the mouth interior and eyeball backs, so early depth
// tests skip their shading), other opaque parts, masked parts, then blended
// parts back to front; the backdrop is already in the frame (drawScene).
std::vector<Renderer::DrawItem> Renderer::drawOrder(const Camera& cam) const {
  std::vector<DrawItem> order;
  for (std::size_t i = 0; i < primitives_.size(); ++i) {
    const GpuPrimitive& p = primitives_[i];
    const model::Material* m = p.material >= 0 ? &model_.materials[std::size_t(p.material)] : nullptr;
    const bool blended = blendedOf(p, m);
    float depth = 0.0f;
    if (blended) {
      int node = -1;
      for (std::size_t n = 0; n < model_.nodes.size(); ++n)
        if (model_.nodes[n].mesh == int(p.mesh)) node = int(n);
      const glm::vec3 wc = node >= 0 ? glm::vec3(partMatrix(p, std::size_t(node)) * glm::vec4(p.center, 1.0f)) : p.center;
      depth = -glm::dot(wc - cam.position, cam.forward);  // farther first
    }
    const int pass = blended ? kBlendedPass : maskedPassOf(p, m) ? kMaskedPass : p.shading == Shading::Skin ? kSkinPass : kOpaquePass;
    order.push_back({pass, depth, i});
  }
  std::stable_sort(order.begin(), order.end(), [](const DrawItem& a, const DrawItem& b) {
    return a.pass != b.pass ? a.pass < b.pass : a.depth < b.depth;
  });
  return order;
}

// A calm, neutral backdrop over the whole bound framebuffer (ensureBackdrop:
// colour only, no depth).
void Renderer::drawBackdrop() {
  gl_.Disable(GL_CULL_FACE);
  gl_.UseProgram(background_);
  gl_.Uniform3f(uniform(background_, "uTop"), 0.66f, 0.675f, 0.69f);
  gl_.Uniform3f(uniform(background_, "uBottom"), 0.45f, 0.46f, 0.475f);
  gl_.BindVertexArray(emptyVao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
}

// The backdrop depends only on the frame's size: drawn once into a
// framebuffer of its own (multisampled like the MSAA target, for MSAA), then
// copied at the start of each frame (a memcpy on llvmpipe) instead of
// shading every uncovered pixel again.
bool Renderer::ensureBackdrop(int w, int h, bool multisampled, std::string* error) {
  unsigned& fbo = multisampled ? targets_.msaaBackdropFbo : targets_.backdropFbo;
  unsigned& color = multisampled ? targets_.msaaBackdropColor : targets_.backdropColor;
  if (fbo) return true;
  const std::string failed = "cannot create a " + std::to_string(w) + "x" + std::to_string(h) + " backdrop framebuffer";
  if (!makeColourTarget(gl_, w, h, multisampled ? 4 : 0, fbo, color)) {
    *error = failed;  // deleted, so the next frame tries again instead of copying from it
    return false;
  }
  gl_.Viewport(0, 0, w, h);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_BLEND);
  drawBackdrop();
  if (!multisampled) return true;
  unsigned& resolvedFbo = targets_.resolvedBackdropFbo;
  if (!makeColourTarget(gl_, w, h, 0, resolvedFbo, targets_.resolvedBackdropColor)) {
    *error = failed;
    gl_.DeleteFramebuffers(1, &fbo);  // both go, so the next frame makes both again
    gl_.DeleteRenderbuffers(1, &color);
    fbo = color = 0;
    return false;
  }
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolvedFbo);
  gl_.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  return true;
}

// One primitive: its program variant, material, culling and blending
// state, then one draw per node that shows its mesh. While the wrinkle map
// is active, only the triangles a wrinkle mask touches take its tap.
void Renderer::drawPrimitive(const DrawItem& item, unsigned& current) {
  const GpuPrimitive& p = primitives_[item.primitive];
  const model::Material* m = p.material >= 0 ? &model_.materials[std::size_t(p.material)] : nullptr;
  gl_.BindVertexArray(p.vao);
  if (m && m->doubleSided) gl_.Disable(GL_CULL_FACE);
  else gl_.Enable(GL_CULL_FACE);
  if (item.pass == kBlendedPass) {
    gl_.Enable(GL_BLEND);
    gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    gl_.DepthMask(GL_FALSE);
  } else {
    gl_.Disable(GL_BLEND);
    gl_.DepthMask(GL_TRUE);
  }
  const bool masked = item.pass == kMaskedPass;
  const bool wrinkleMap = bindWrinkleMap(p);
  const int split = wrinkleMap ? p.drawnWrinkleFirst : p.drawnCount;
  if (split > 0) drawRange(p, m, variantOf(p, m, masked, false), 0, split, current);
  if (split < p.drawnCount) drawRange(p, m, variantOf(p, m, masked, true), split, p.drawnCount - split, current);
  timer_->mark(stageOf(masked || item.pass == kBlendedPass, p.shading));
}

// Indices [first, first + count) of a primitive with one program variant.
void Renderer::drawRange(const GpuPrimitive& p, const model::Material* m, const SurfaceVariant& v, int first, int count,
                         unsigned& current) {
  const SurfaceProgram* prog = surfaces_.find(v);
  if (!prog) return;  // not prepared: cannot happen after init
  if (prog->id != current) {
    gl_.UseProgram(prog->id);
    current = prog->id;
  }
  setMaterial(prog->loc, p, m);
  drawInstances(prog->loc, p, first, count);
}

// The material's factors and textures (white where it has none) and the
// primitive's occlusion; glTF defaults for primitives without a material.
// Per-draw constants of the lighting (the specular exponent) are worked out
// here once instead of on every pixel.
void Renderer::setMaterial(const int* L, const GpuPrimitive& p, const model::Material* m) {
  gl_.Uniform4fv(L[kBaseColor], 1, glm::value_ptr(m ? m->baseColor : glm::vec4(0.8f, 0.8f, 0.8f, 1.0f)));
  gl_.ActiveTexture(GL_TEXTURE0 + kBaseUnit);
  const bool hasBase = m && m->baseColorTexture >= 0;
  gl_.BindTexture(GL_TEXTURE_2D, hasBase ? textures_[std::size_t(m->baseColorTexture)] : whiteTexture_);
  const bool hasNormal = m && m->normalTexture >= 0;
  gl_.ActiveTexture(GL_TEXTURE0 + kNormalUnit);
  gl_.BindTexture(GL_TEXTURE_2D, hasNormal ? textures_[std::size_t(m->normalTexture)] : whiteTexture_);
  gl_.Uniform1f(L[kNormalScale], m ? m->normalScale : 1.0f);
  const float rough = std::clamp(m ? m->roughness : 0.6f, 0.04f, 1.0f);
  const float shininess = 2.0f / (rough * rough * rough * rough) - 2.0f;
  gl_.Uniform1f(L[kShininess], shininess * 1.442695f);  // the shader raises 2, not e
  gl_.Uniform1f(L[kSpecularNorm], (shininess + 8.0f) / 25.13f);
  gl_.Uniform1f(L[kOcclusion], p.occlusion);
  gl_.Uniform3fv(L[kEmissive], 1, glm::value_ptr(m ? m->emissive : glm::vec3(0.0f)));
  gl_.Uniform1f(L[kAlphaCutoff], m ? m->alphaCutoff : 0.5f);
}

// The wrinkle map, on wrinkled skin while some vertex of its stream has an
// amount above 0 (the variant then takes its one tap).
bool Renderer::bindWrinkleMap(const GpuPrimitive& p) {
  const GpuStream& g = streams_[p.stream];
  if (!p.wrinkled || !g.amounts->active()) return false;
  gl_.ActiveTexture(GL_TEXTURE0 + kWrinkleUnit);
  gl_.BindTexture(GL_TEXTURE_2D, textures_[std::size_t(model_.meshes[p.mesh].wrinkleMap.texture)]);
  return true;
}

// The masked range of the amounts: a few kilobytes when a weight changes.
void Renderer::uploadWrinkles(GpuStream& g) {
  const std::uint32_t first = g.amounts->firstMasked(), end = g.amounts->endMasked();
  if (end <= first) return;
  gl_.BindBuffer(GL_ARRAY_BUFFER, g.wrinkles);
  gl_.BufferSubData(GL_ARRAY_BUFFER, GLintptr(first) * 4, GLsizeiptr(end - first) * 4, g.amounts->amounts().data() + first);
}

// Every node showing this mesh draws it with its own transform; a mirroring
// transform flips the winding.
void Renderer::drawInstances(const int* L, const GpuPrimitive& p, int first, int count) {
  for (std::size_t n = 0; n < model_.nodes.size(); ++n) {
    if (model_.nodes[n].mesh != int(p.mesh)) continue;
    const glm::mat4& world = instanceMatrix(n, p.stream);
    const glm::mat3 normal = glm::inverseTranspose(glm::mat3(world));
    gl_.FrontFace(glm::determinant(glm::mat3(world)) < 0.0f ? GL_CW : GL_CCW);
    gl_.UniformMatrix4fv(L[kModel], 1, GL_FALSE, glm::value_ptr(world));
    gl_.UniformMatrix3fv(L[kNormalMatrix], 1, GL_FALSE, glm::value_ptr(normal));
    if (p.mouth) gl_.Uniform4fv(L[kMouthDepth], 1, glm::value_ptr(mouthDepthPlane(p, partMatrix(p, n))));
    gl_.DrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(std::uintptr_t(first) * 4));
  }
}

// The mouth's depth (p.mouthDepth, set at start) along the model's forward
// axis (+z, as glTF faces), as a plane in world space giving 0 at the front
// and 1 at the back.
glm::vec4 Renderer::mouthDepthPlane(const GpuPrimitive& p, const glm::mat4& world) const {
  const float front = p.mouthDepth.x, back = p.mouthDepth.y;
  if (!(front > back)) return glm::vec4(0.0f);
  const glm::vec3 axis = glm::vec3(world * glm::vec4(0, 0, 1, 0));
  const float scale = glm::length(axis), range = (front - back) * scale;
  if (scale <= 0.0f || range <= 0.0f) return glm::vec4(0.0f);
  const glm::vec3 f = axis / scale;
  const glm::vec3 atFront = glm::vec3(world * glm::vec4(0, 0, front, 1));
  return glm::vec4(-f / range, glm::dot(f, atFront) / range);
}

// The corners of each stream's box (as blended this frame) as posed and
// seen: the pixels the model can cover, plus two for the filter's reach.
// Tighter than the rest bounds grown for motion, which filtered 1.8x the
// pixels at 720p; projecting every vertex instead cost 0.5 ms a frame.
std::array<int, 4> Renderer::screenRect(const Camera& camera, int w, int h) const {
  const glm::mat4 vp = camera.projection * camera.view;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (std::size_t n = 0; n < model_.nodes.size(); ++n) {
    if (model_.nodes[n].mesh < 0) continue;
    for (std::size_t si : meshStreams_[std::size_t(model_.nodes[n].mesh)]) {
      const glm::mat4 m = vp * instanceMatrix(n, si);
      const model::Bounds& b = streams_[si].bounds;
      if (b.empty) continue;
      for (int k = 0; k < 8; ++k) {
        const glm::vec4 q = m * glm::vec4(b.corner(k), 1.0f);
        if (q.w <= 1e-6f) return {0, 0, w, h};  // reaches behind the camera: filter everything
        x0 = std::min(x0, q.x / q.w), y0 = std::min(y0, q.y / q.w);
        x1 = std::max(x1, q.x / q.w), y1 = std::max(y1, q.y / q.w);
      }
    }
  }
  if (x0 > x1) return {0, 0, 0, 0};  // nothing to draw
  // Clamped to the screen first: a huge morph delta must not overflow the int.
  const auto toPixels = [](float ndc, int size) { return (std::clamp(ndc, -1.0f, 1.0f) * 0.5f + 0.5f) * float(size); };
  const int ix0 = std::clamp(int(std::floor(toPixels(x0, w))) - 2, 0, w), iy0 = std::clamp(int(std::floor(toPixels(y0, h))) - 2, 0, h);
  const int ix1 = std::clamp(int(std::ceil(toPixels(x1, w))) + 2, ix0, w), iy1 = std::clamp(int(std::ceil(toPixels(y1, h))) + 2, iy0, h);
  return {ix0, iy0, ix1, iy1};
}

// `rect` and the one pixel around it that FXAA reads, within the frame.
std::array<int, 4> Renderer::withFilterReach(const std::array<int, 4>& rect, int w, int h) {
  return {std::max(rect[0] - 1, 0), std::max(rect[1] - 1, 0), std::min(rect[2] + 1, w), std::min(rect[3] + 1, h)};
}

// drawImage culls too, then starts the ahead job (which must come after the
// cull and before the draw calls), so both go through drawFrame.
bool Renderer::draw(const Camera& camera, int w, int h, unsigned target, Antialiasing aa, std::string* error) {
  if (renderScale_ < 1.0f && w > 0 && h > 0) {
    const std::array<int, 2> scaled{std::max(1, int(std::lround(float(w) * renderScale_))),
                                    std::max(1, int(std::lround(float(h) * renderScale_)))};
    if (scaled[0] < w || scaled[1] < h) {
      const std::optional<bool> drawn = drawScaled(camera, w, h, scaled, target, aa, error);
      if (drawn) return *drawn;
      renderScale_ = 1.0f;  // no framebuffer for the smaller frame: every pixel, as the window drew before
    }
  }
  // The window's own framebuffer decides, though the frame is drawn in
  // windowFrame's when it can be: the safe side.
  if (w > 0 && h > 0) cullBackFaces(camera, w, h, singleSampled(aa, target));
  return drawFrame(camera, w, h, target, aa, error);
}

void Renderer::finish() { gl_.Finish(); }

void Renderer::setRenderScale(float scale) {
  renderScale_ = scale >= 1.0f || !(scale == scale) ? 1.0f : std::max(scale, kMinRenderScale);
}

// The camera frames by aspect and region, not by pixels, so the smaller
// frame shows what the full one would. The copy up is the window's copy
// (copyFrame) with bilinear filtering, at the blit's sampling coordinates;
// it costs what the plain copy does.
std::optional<bool> Renderer::drawScaled(const Camera& camera, int w, int h, std::array<int, 2> scaled,
                                         unsigned target, Antialiasing aa, std::string* error) {
  const auto [sw, sh] = scaled;
  std::string err;
  if (!ensureTargets(sw, sh, aa, &err)) {
    if (error) *error = err;
    return false;
  }
  const unsigned frame = windowFrame(sw, sh);
  if (!frame) return std::nullopt;
  cullBackFaces(camera, sw, sh, singleSampled(aa, frame));
  if (!drawFrame(camera, sw, sh, frame, aa, error)) return false;
  copyFrame(target, w, h, GL_LINEAR);
  if (const GLenum e = gl_.GetError(); e != GL_NO_ERROR) {
    if (error) *error = "OpenGL error " + std::to_string(e) + " while scaling the frame up to " + std::to_string(w) + "x" +
                        std::to_string(h);
    return false;
  }
  return true;
}

// The window's framebuffer has another pixel format than the renderer's
// (BGRX against RGBA), so on llvmpipe every copy into it - the backdrop,
// the filtered part - is a drawn quad instead of a memcpy (2.4 ms for the
// backdrop at 1280x720, against 0.17 ms). Its frames are drawn in one of
// the renderer's format and copied to it once.
unsigned Renderer::windowFrame(int w, int h) {
  Targets& t = targets_;
  if (t.frame.fbo || t.frameFailed) return t.frame.fbo;
  if (!makeColourDepthTarget(gl_, w, h, 0, t.frame, true) || gl_.GetError() != GL_NO_ERROR) {
    freeColourDepthTarget(gl_, t.frame);  // draw into the window itself, as before,
    t.frameFailed = true;                 // until the size changes
    // The failure is handled here: its GL errors must not fail the frame.
    for (int i = 0; i < 16 && gl_.GetError() != GL_NO_ERROR; ++i) continue;
  }
  return t.frame.fbo;
}

// A drawn copy, not a blit: into the window's BGRX framebuffer llvmpipe
// blits with a drawn pass of its own anyway, and this plainer one runs on
// its faster path (at 1280x720: 1.9-2.8 ms against 2.8-3.6, measured alone).
void Renderer::copyFrame(unsigned target, int w, int h, unsigned filter) {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, target);
  gl_.Viewport(0, 0, w, h);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_CULL_FACE);
  gl_.Disable(GL_BLEND);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.UseProgram(copy_);
  gl_.Uniform1i(uniform(copy_, "uImage"), 0);
  gl_.Uniform2f(uniform(copy_, "uInvSize"), 1.0f / float(w), 1.0f / float(h));
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, targets_.frame.colour);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filter));
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(filter));
  gl_.BindVertexArray(emptyVao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  gl_.BindVertexArray(0);
  gl_.BindTexture(GL_TEXTURE_2D, 0);  // no later pass into the frame can sample it by accident
}

bool Renderer::drawFrame(const Camera& camera, int w, int h, unsigned target, Antialiasing aa, std::string* error) {
  if (w <= 0 || h <= 0) {
    if (error) *error = "framebuffer size must be positive";
    return false;
  }
  if (target == 0 && aa != Antialiasing::Msaa4) {
    std::string err;
    if (!ensureTargets(w, h, aa, &err)) {
      if (error) *error = err;
      return false;
    }
    if (const unsigned frame = windowFrame(w, h)) {
      if (!drawFrame(camera, w, h, frame, aa, error)) return false;
      copyFrame(0, w, h, GL_NEAREST);
      if (const GLenum e = gl_.GetError(); e != GL_NO_ERROR) {
        if (error) *error = "OpenGL error " + std::to_string(e) + " while copying the frame to the window";
        return false;
      }
      return true;
    }
  }
  std::string err;
  if (!ensureTargets(w, h, aa, &err) || !ensureBackdrop(w, h, aa == Antialiasing::Msaa4, &err)) {
    if (error) *error = err;
    return false;
  }
  switch (aa) {
    case Antialiasing::None:
      drawScene(camera, w, h, target, targets_.backdropFbo);
      break;
    case Antialiasing::Msaa4: {
      // Outside the rectangle that holds the character every sample is the
      // backdrop's, so the resolved pixel is the resolved backdrop's: it is
      // copied there, and only the rectangle gets the backdrop's samples and
      // is resolved. llvmpipe resolves with a drawn pass over every pixel it
      // covers (8 ms a frame at 1280x720 on the project's machine).
      const std::array<int, 4> rect = msaaRect_ ? screenRect(camera, w, h) : std::array<int, 4>{0, 0, w, h};
      const auto [x0, y0, x1, y1] = rect;
      drawScene(camera, w, h, targets_.msaa.fbo, targets_.msaaBackdropFbo, &rect);
      gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, targets_.resolvedBackdropFbo);
      gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
      gl_.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, targets_.msaa.fbo);
      gl_.BlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      gl_.BindFramebuffer(GL_FRAMEBUFFER, target);
      break;
    }
    case Antialiasing::Fxaa: {
      // The backdrop is smooth: draw the frame straight into the target,
      // then filter only the part of the screen the character covers this
      // frame: in memory (filterInPlace), or by the GL pass, which copies
      // that part (plus the filter's one-pixel reach) and draws it filtered.
      drawScene(camera, w, h, target, targets_.backdropFbo);
      if (!gpuFxaa_) {
        filterInPlace(camera, w, h, target);
        break;
      }
      const std::array<int, 4> rect = screenRect(camera, w, h);
      const auto [x0, y0, x1, y1] = rect;
      const auto [cx0, cy0, cx1, cy1] = withFilterReach(rect, w, h);
      gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, target);
      gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, targets_.sceneFbo);
      gl_.BlitFramebuffer(cx0, cy0, cx1, cy1, cx0, cy0, cx1, cy1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      gl_.BindFramebuffer(GL_FRAMEBUFFER, target);
      gl_.Viewport(0, 0, w, h);
      gl_.Enable(GL_SCISSOR_TEST);
      gl_.Scissor(x0, y0, x1 - x0, y1 - y0);
      gl_.Disable(GL_DEPTH_TEST);
      gl_.Disable(GL_CULL_FACE);
      gl_.UseProgram(fxaa_);
      gl_.Uniform1i(uniform(fxaa_, "uImage"), 0);
      gl_.Uniform2i(uniform(fxaa_, "uSize"), w, h);
      gl_.ActiveTexture(GL_TEXTURE0);
      gl_.BindTexture(GL_TEXTURE_2D, targets_.sceneColor);
      gl_.BindVertexArray(emptyVao_);
      gl_.DrawArrays(GL_TRIANGLES, 0, 3);
      gl_.BindVertexArray(0);
      gl_.Disable(GL_SCISSOR_TEST);
      break;
    }
  }
  if (aa != Antialiasing::None) timer_->mark(Stage::Antialias);
  if (const GLenum e = gl_.GetError(); e != GL_NO_ERROR) {
    if (error) *error = "OpenGL error " + std::to_string(e) + " while drawing";
    return false;
  }
  return true;
}

void Renderer::drawOverlay(const std::uint8_t* rgba, int w, int h, int x, int y, int tw, int th, unsigned target) {
  if (w <= 0 || h <= 0) return;
  if (!overlayTexture_) {
    gl_.GenTextures(1, &overlayTexture_);
    gl_.BindTexture(GL_TEXTURE_2D, overlayTexture_);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, overlayTexture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, target);
  gl_.Viewport(x, th - y - h, w, h);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_CULL_FACE);
  gl_.Enable(GL_BLEND);
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  gl_.UseProgram(overlay_);
  gl_.Uniform1i(uniform(overlay_, "uImage"), 0);
  gl_.BindVertexArray(emptyVao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  gl_.BindVertexArray(0);
  gl_.Disable(GL_BLEND);
  gl_.Viewport(0, 0, tw, th);
}

// For a frame that stays in its framebuffer (the window's): the part the
// character covers and a one-pixel border are read back, filtered as
// drawImage's frames are, and the part is written back through the FXAA
// input texture with a same-format copy. On llvmpipe that costs a third of
// the GL pass, which shades the part again with five taps a pixel. The
// rows come bottom first; the filter is the same either way up (it adds
// north and south, east and west).
void Renderer::filterImage(image::Image& image, image::PixelRect rect) {
  imageFxaa_.begin(image, rect);
  helper_.run([this](int half) { imageFxaa_.snapshot(half, 2); });
  helper_.run([this](int half) { imageFxaa_.filter(half, 2); });
}

void Renderer::filterInPlace(const Camera& camera, int w, int h, unsigned target) {
  const std::array<int, 4> rect = screenRect(camera, w, h);
  const auto [x0, y0, x1, y1] = rect;
  if (x1 <= x0 || y1 <= y0) return;
  const auto [bx0, by0, bx1, by1] = withFilterReach(rect, w, h);
  region_.width = bx1 - bx0;
  region_.height = by1 - by0;
  region_.rgba.resize(std::size_t(region_.width) * std::size_t(region_.height) * 4);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, target);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(bx0, by0, region_.width, region_.height, GL_RGBA, GL_UNSIGNED_BYTE, region_.rgba.data());
  filterImage(region_, {x0 - bx0, y0 - by0, x1 - bx0, y1 - by0});
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, targets_.sceneColor);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexSubImage2D(GL_TEXTURE_2D, 0, bx0, by0, region_.width, region_.height, GL_RGBA, GL_UNSIGNED_BYTE,
                    region_.rgba.data());
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, targets_.sceneFbo);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  gl_.BlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, target);
}

bool Renderer::drawImage(const Camera& camera, int w, int h, unsigned target, Antialiasing aa, image::Image& out,
                         std::string* error, const ModelPose* next) {
  const bool filter = aa == Antialiasing::Fxaa;
  if (w > 0 && h > 0) cullBackFaces(camera, w, h, singleSampled(aa, target));
  if (next) blendAhead(*next, camera, w, h);
  if (!drawFrame(camera, w, h, target, filter ? Antialiasing::None : aa, error)) {
    finishAhead();  // the caller may change the model next
    return false;
  }
  out.width = w;
  out.height = h;
  readPixels(target, w, h, out.rgba);
  finishAhead();  // long done by now; the filter needs the helper
  if (filter) {
    const auto [x0, y0, x1, y1] = screenRect(camera, w, h);
    filterImage(out, {x0, h - y1, x1, h - y0});  // GL's rows go up, the image's down
    timer_->mark(Stage::Antialias);
  }
  return true;
}

void Renderer::readPixels(unsigned target, int w, int h, std::vector<std::uint8_t>& rgba) {
  rgba.resize(std::size_t(w) * std::size_t(h) * 4);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, target);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  // GL's first row is the bottom; images start at the top. Mesa can write
  // the rows top first itself (GL_MESA_pack_invert), saving a second pass.
  if (packInvert_ != 0) {
    gl_.PixelStorei(kPackInvertMesa, 1);
    gl_.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    gl_.PixelStorei(kPackInvertMesa, 0);
    if (packInvert_ == 1 || gl_.GetError() == GL_NO_ERROR) {
      packInvert_ = 1;
      timer_->mark(Stage::Readback);
      return;
    }
    packInvert_ = 0;  // not supported here: flip by hand from now on
  }
  gl_.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  const std::size_t row = std::size_t(w) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    std::uint8_t* a = rgba.data() + std::size_t(y) * row;
    std::uint8_t* b = rgba.data() + std::size_t(h - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  timer_->mark(Stage::Readback);
}

}  // namespace facsrig::render
