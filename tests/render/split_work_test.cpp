// Work split with a helper thread (render/helper_thread): both halves run on
// every call, the second on the helper, and morph blending and skinning
// split that way give the same vertices to the bit as unsplit.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <random>
#include <thread>

#include "render/helper_thread.hpp"
#include "render/morph_blender.hpp"
#include "render/skinner.hpp"

using namespace facsrig;

namespace {

// `vertices` vertices, `targets` targets each moving a strictly increasing
// random subset of about `share` of them (seeded: the same every run).
model::VertexStream randomStream(std::size_t vertices, int targets, double share, bool sorted = true) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  model::VertexStream s;
  for (std::size_t v = 0; v < vertices; ++v) {
    s.positions.push_back({u(rng), u(rng), u(rng)});
    s.normals.push_back({u(rng), u(rng), u(rng)});
  }
  std::bernoulli_distribution take(share);
  for (int t = 0; t < targets; ++t) {
    model::MorphDelta d;
    for (std::uint32_t v = 0; v < vertices; ++v)
      if (take(rng)) {
        d.vertex.push_back(v);
        d.position.push_back({u(rng) * 0.01f, u(rng) * 0.01f, u(rng) * 0.01f});
        d.normal.push_back({u(rng) * 0.1f, u(rng) * 0.1f, u(rng) * 0.1f});
      }
    if (!sorted) std::reverse(d.vertex.begin(), d.vertex.end());
    s.targets.push_back(std::move(d));
  }
  return s;
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

}  // namespace

TEST(HelperThread, RunsBothHalvesOnEveryCallTheSecondOnTheHelper) {
  render::HelperThread helper;
  std::atomic<int> first{0}, second{0};
  std::atomic<bool> secondHere{false};
  const std::thread::id caller = std::this_thread::get_id();
  for (int i = 0; i < 2000; ++i)
    helper.run([&](int half) {
      if (half == 0) {
        ++first;
      } else {
        ++second;
        if (std::this_thread::get_id() == caller) secondHere = true;
      }
    });
  EXPECT_EQ(first, 2000);
  EXPECT_EQ(second, 2000);  // run() returned only after the helper's half each time
  EXPECT_FALSE(secondHere);
}

TEST(MorphBlender, SplitBlendGivesTheSameVerticesToTheBit) {
  const model::VertexStream s = randomStream(30000, 6, 0.3);  // ~54,000 deltas: split
  render::MorphBlender alone(s), split(s);
  render::HelperThread helper;
  for (const std::vector<float>& w : {std::vector<float>{0.5f, 1.0f, 0.25f, 0.0f, 0.7f, -0.3f},
                                      std::vector<float>{0.0f, 0.2f, 0.9f, 1.0f, 0.0f, 0.4f},  // restores first
                                      std::vector<float>{1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f}}) {
    ASSERT_TRUE(alone.blend(w));
    ASSERT_TRUE(split.blend(w, &helper));
    EXPECT_TRUE(sameBits(alone.positions(), split.positions()));
    EXPECT_TRUE(sameBits(alone.normals(), split.normals()));
    EXPECT_FALSE(sameBits(split.positions(), s.positions));  // it did move
  }
  // Back to zero weights: the rest pose exactly, in both halves.
  ASSERT_TRUE(split.blend(std::vector<float>(6, 0.0f), &helper));
  EXPECT_TRUE(sameBits(split.positions(), s.positions));
  EXPECT_TRUE(sameBits(split.normals(), s.normals));
}

TEST(MorphBlender, TargetsWhoseIndicesDoNotIncreaseStillBlendWhole) {
  // Out of order, the split point would mean nothing: the blender does not
  // split, and the result is the plain sum either way.
  const model::VertexStream s = randomStream(30000, 3, 0.4, false);
  render::MorphBlender alone(s), split(s);
  render::HelperThread helper;
  const std::vector<float> w{0.5f, 1.0f, 0.25f};
  alone.blend(w);
  split.blend(w, &helper);
  EXPECT_TRUE(sameBits(alone.positions(), split.positions()));
  glm::vec3 expected = s.positions[s.targets[0].vertex.back()];
  for (std::size_t t = 0; t < 3; ++t)
    for (std::size_t k = 0; k < s.targets[t].vertex.size(); ++k)
      if (s.targets[t].vertex[k] == s.targets[0].vertex.back()) expected += w[t] * s.targets[t].position[k];
  const glm::vec3 got = split.positions()[s.targets[0].vertex.back()];
  EXPECT_NEAR(glm::length(got - expected), 0.0f, 1e-6f);
}

TEST(Skinner, SplitSkinningGivesTheSameVerticesToTheBit) {
  model::VertexStream s = randomStream(10000, 0, 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (std::size_t v = 0; v < s.positions.size(); ++v) {
    s.joints.push_back({0, 1, 0, 0});
    const float a = u(rng);
    s.weights.push_back({a, 1.0f - a, 0, 0});
  }
  const std::vector<glm::mat4> joints{glm::mat4(1.0f), glm::mat4(glm::mat3(0.0f, 1.0f, 0.0f, -1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f))};
  const std::vector<glm::mat3> normals{glm::mat3(joints[0]), glm::mat3(joints[1])};
  render::Skinner alone(s), split(s);
  render::HelperThread helper;
  alone.skin(s.positions, s.normals, joints, normals);
  split.skin(s.positions, s.normals, joints, normals, &helper);
  EXPECT_TRUE(sameBits(alone.positions(), split.positions()));
  EXPECT_TRUE(sameBits(alone.normals(), split.normals()));
  EXPECT_FALSE(sameBits(split.positions(), s.positions));
}
