// Renderer's back-face culling on the CPU (facing_cull.hpp says why and
// why no pixel changes): which primitives' index buffers get which
// triangles before a frame's draws, now or ahead on the helper.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "render/facing_cull.hpp"
#include "render/renderer.hpp"

namespace facsrig::render {

std::size_t Renderer::nodeOf(const GpuPrimitive& p) const {
  std::size_t n = 0;
  while (n + 1 < model_.nodes.size() && model_.nodes[n].mesh != int(p.mesh)) ++n;
  return n;
}

void Renderer::cullPrimitives(std::vector<CullTask>& tasks, glm::vec2 halfViewport, bool centres) {
  // Each half projects half of every stream's vertices, then keeps from half
  // of each run of triangles (plain, wrinkled) at the same place in the
  // output; the kept runs close up afterwards, in order. Two run()s for the
  // whole frame: a helper's wake-up costs more than a part's work. On the
  // helper's own job, run() does both halves there.
  std::vector<std::pair<std::size_t, const glm::mat4*>> streamsToProject;  // stream, clip (one node shows a stream)
  for (const CullTask& t : tasks)
    if (std::none_of(streamsToProject.begin(), streamsToProject.end(), [&](const auto& q) { return q.first == t.p->stream; }))
      streamsToProject.emplace_back(t.p->stream, &t.clip);
  for (const auto& [si, clip] : streamsToProject) {
    GpuStream& g = streams_[si];
    g.window.resize((g.skinner ? g.skinner->positions() : g.blender->positions()).size());
  }
  helper_.run([&](int half) {
    for (const auto& [si, clip] : streamsToProject) {
      GpuStream& g = streams_[si];
      const std::vector<glm::vec3>& pos = g.skinner ? g.skinner->positions() : g.blender->positions();
      const std::size_t a = half ? pos.size() / 2 : 0, b = half ? pos.size() : pos.size() / 2;
      projectForCulling(pos.data() + a, b - a, *clip, halfViewport, g.window.data() + a);
    }
  });
  for (CullTask& t : tasks) {
    const std::size_t plain = std::size_t(t.p->wrinkleFirst), all = std::size_t(t.p->count);
    t.cuts = {0, plain / 6 * 3, plain, plain + (all - plain) / 6 * 3, all};
    t.out->indices.resize(all);
  }
  const PixelCentres grid = pixelCentresOf(halfViewport);
  helper_.run([&](int half) {
    for (CullTask& t : tasks)
      for (int k = half; k < 4; k += 2)
        t.kept[std::size_t(k)] = keepFacing(streams_[t.p->stream].window.data(), t.p->allIndices.data() + t.cuts[std::size_t(k)],
                                            t.cuts[std::size_t(k) + 1] - t.cuts[std::size_t(k)], t.clockwiseFront,
                                            centres ? &grid : nullptr, t.out->indices.data() + t.cuts[std::size_t(k)]);
  });
  for (CullTask& t : tasks) {
    std::uint32_t* idx = t.out->indices.data();
    std::size_t n = t.kept[0];
    for (std::size_t k = 1; k < 4; ++k) {
      if (k == 2) t.out->wrinkleFirst = int(n);
      std::memmove(idx + n, idx + t.cuts[k], t.kept[k] * 4);
      n += t.kept[k];
    }
    t.out->indices.resize(n);
    t.out->valid = true;
  }
}

bool Renderer::singleSampled(Antialiasing aa, unsigned target) {
  if (aa == Antialiasing::Msaa4) return false;
  GLint samples = 1;
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  gl_.GetIntegerv(GL_SAMPLES, &samples);
  return samples == 0;
}

bool Renderer::projectionTrusted(const Camera& camera, glm::vec2 half, const std::vector<glm::mat4>& world) const {
  float reach = 0.0f, nearest = INFINITY;
  for (const GpuPrimitive& p : primitives_) {
    if (p.allIndices.empty()) continue;
    const GpuStream& g = streams_[p.stream];
    const std::size_t n = nodeOf(p);
    const glm::mat4 m = g.skinner || n >= world.size() ? glm::mat4(1.0f) : world[n];
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 wc = glm::vec3(m * glm::vec4(g.bounds.corner(k), 1.0f));
      reach = std::max(reach, glm::length(wc));
      nearest = std::min(nearest, glm::dot(wc - camera.position, camera.forward));
    }
  }
  reach += glm::length(camera.position);
  return projectionErrorPixels(camera.projection, half, reach, nearest) <= kTrustedProjectionError;
}

void Renderer::cullBackFaces(const Camera& camera, int w, int h, bool centres) {
  finishAhead();  // a job out rewrites the blended positions read here
  frameCentres_ = centres;
  const auto t0 = std::chrono::steady_clock::now();
  const glm::mat4 vp = camera.projection * camera.view;
  const glm::vec2 half(float(w) * 0.5f, float(h) * 0.5f);
  const bool culling = cpuCulling_ && projectionTrusted(camera, half, world_);
  std::vector<CullTask> tasks;
  std::vector<const Culled*> upload(primitives_.size(), nullptr);  // what an index buffer is to hold; null: it holds it
  if (culledNow_.size() < primitives_.size()) culledNow_.resize(primitives_.size());
  const auto whole = [&](std::size_t i) {
    if (primitives_[i].drawnCount == primitives_[i].count) return;
    culledNow_[i].indices = primitives_[i].allIndices;
    culledNow_[i].wrinkleFirst = primitives_[i].wrinkleFirst;
    upload[i] = &culledNow_[i];
  };
  for (std::size_t i = 0; i < primitives_.size(); ++i) {
    GpuPrimitive& p = primitives_[i];
    if (p.allIndices.empty()) continue;
    const GpuStream& g = streams_[p.stream];
    const glm::mat4& world = instanceMatrix(nodeOf(p), p.stream);
    const glm::mat4 clip = vp * world;
    if (!culling) {
      whole(i);
      p.culledMoves = ~std::uint64_t(0);
    } else if (clip != p.culledFor || half != p.culledSize || centres != p.culledCentres || g.moves != p.culledMoves) {
      if (p.ahead.valid && p.aheadFor == clip && p.aheadSize == half && p.aheadCentres == centres) {
        upload[i] = &p.ahead;  // blended and culled ahead, for this very view
      } else if (g.aheadBlended) {
        // Drawn again after blendAhead without a pose: the blender holds the
        // next pose's positions, not the buffers', so nothing can be judged.
        whole(i);
        p.culledMoves = ~std::uint64_t(0);
        continue;
      } else {
        tasks.push_back({&p, clip, glm::determinant(glm::mat3(world)) < 0.0f, &culledNow_[i]});
        upload[i] = &culledNow_[i];
      }
      p.culledFor = clip;
      p.culledSize = half;
      p.culledCentres = centres;
      p.culledMoves = g.moves;
    }
  }
  if (!tasks.empty()) cullPrimitives(tasks, half, centres);
  int culled = 0;
  for (std::size_t i = 0; i < primitives_.size(); ++i) {
    GpuPrimitive& p = primitives_[i];
    p.ahead.valid = false;
    if (const Culled* c = upload[i]) {
      gl_.BindVertexArray(p.vao);
      gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.indices);
      gl_.BufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, GLsizeiptr(c->indices.size() * 4), c->indices.data());
      gl_.BindVertexArray(0);
      p.drawnCount = int(c->indices.size());
      p.drawnWrinkleFirst = c->wrinkleFirst;
    }
    culled += (p.count - p.drawnCount) / 3;
  }
  stats_.cullMs = msSince(t0);
  stats_.culledTriangles = culled;
  timer_->mark(Stage::Cull);
}

}  // namespace facsrig::render
