// Work split with a helper thread (render/helper_thread): both halves run on
// every call, whoever runs them; nested and concurrent calls and exceptions
// lose nothing; a started job runs in the background until finish(); and morph blending and skinning split that way give the same
// vertices to the bit as a plain sum worked out here.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <functional>
#include <random>
#include <stdexcept>
#include <thread>

#include "render/helper_thread.hpp"
#include "render/morph_blender.hpp"
#include "render/skinner.hpp"

using namespace facsrig;

namespace {

// `vertices` vertices, `targets` targets each moving a random subset of about
// `share` of them, in increasing order unless `sorted` is false (seeded: the
// same every run).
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

// The blend as its definition says: rest plus each target's weighted deltas,
// targets in order (the order the blender adds them, so the bits agree).
void referenceBlend(const model::VertexStream& s, const std::vector<float>& w, std::vector<glm::vec3>& pos,
                    std::vector<glm::vec3>& nrm) {
  pos = s.positions;
  nrm = s.normals;
  for (std::size_t t = 0; t < s.targets.size(); ++t) {
    const float wt = t < w.size() ? w[t] : 0.0f;
    if (wt == 0.0f) continue;
    const model::MorphDelta& d = s.targets[t];
    for (std::size_t k = 0; k < d.vertex.size(); ++k) {
      pos[d.vertex[k]] += wt * d.position[k];
      if (!d.normal.empty()) nrm[d.vertex[k]] += wt * d.normal[k];
    }
  }
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

}  // namespace

TEST(HelperThread, RunsBothHalvesOnEveryCall) {
  render::HelperThread helper;
  std::atomic<int> first{0}, second{0};
  for (int i = 0; i < 2000; ++i) helper.run([&](int half) { ++(half == 0 ? first : second); });
  EXPECT_EQ(first, 2000);
  EXPECT_EQ(second, 2000);  // run() returned only after half 1 each time (often run here: half 0 is short)
}

TEST(HelperThread, TheHelperRunsHalfOneAlongsideHalfZero) {
  // Half 0 waits for half 1 to start: only a second thread can get it going.
  // (The wait gives up after 10 s so that a broken helper fails instead of hanging.)
  render::HelperThread helper;
  const std::thread::id caller = std::this_thread::get_id();
  for (int i = 0; i < 20; ++i) {
    std::atomic<bool> started{false}, elsewhere{false};
    helper.run([&](int half) {
      if (half == 1) {
        elsewhere = std::this_thread::get_id() != caller;
        started = true;
        return;
      }
      const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (!started && std::chrono::steady_clock::now() < giveUp) std::this_thread::yield();
    });
    EXPECT_TRUE(started);
    EXPECT_TRUE(elsewhere);
  }
}

TEST(HelperThread, NestedAndConcurrentCallsLoseNoHalf) {
  render::HelperThread helper;
  std::atomic<int> outer{0}, inner{0};
  for (int i = 0; i < 500; ++i)
    helper.run([&](int half) {
      ++outer;
      helper.run([&](int) { ++inner; });  // from either half: runs where it is called
      (void)half;
    });
  EXPECT_EQ(outer, 1000);
  EXPECT_EQ(inner, 2000);
  std::atomic<int> count{0};
  auto caller = [&] {
    for (int i = 0; i < 5000; ++i) helper.run([&](int) { ++count; });
  };
  std::thread a(caller), b(caller);
  a.join();
  b.join();
  EXPECT_EQ(count, 20000);
}

TEST(HelperThread, AnExceptionReachesTheCallerAfterBothHalves) {
  render::HelperThread helper;
  for (int thrower : {0, 1}) {
    std::atomic<int> finished{0};
    EXPECT_THROW(helper.run([&](int half) {
      if (half == thrower) throw std::runtime_error("half failed");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      ++finished;
    }),
                 std::runtime_error);
    EXPECT_EQ(finished, 1) << "the other half of " << thrower << " had finished before run() threw";
  }
  std::atomic<int> after{0};
  helper.run([&](int) { ++after; });  // still usable
  EXPECT_EQ(after, 2);
}

// start() / finish(): one job in the background (Renderer::blendAhead).
TEST(HelperThread, AStartedJobRunsOnTheHelperWhileTheCallerGoesOn) {
  render::HelperThread helper;
  const std::thread::id caller = std::this_thread::get_id();
  for (int i = 0; i < 20; ++i) {
    std::atomic<bool> started{false}, release{false}, elsewhere{false};
    std::function<void()> job = [&] {
      elsewhere = std::this_thread::get_id() != caller;
      started = true;
      const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (!release && std::chrono::steady_clock::now() < giveUp) std::this_thread::yield();
    };
    helper.start(job);
    // The caller goes on: the job can only start (and be released) elsewhere.
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!started && std::chrono::steady_clock::now() < giveUp) std::this_thread::yield();
    release = true;
    helper.finish();
    EXPECT_TRUE(started);
    EXPECT_TRUE(elsewhere);
  }
}

TEST(HelperThread, FinishWaitsRethrowsAndLeavesTheHelperUsable) {
  render::HelperThread helper;
  helper.finish();  // nothing out: nothing to do
  std::atomic<int> done{0};
  std::function<void()> slow = [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ++done;
  };
  helper.start(slow);
  helper.finish();
  EXPECT_EQ(done, 1);
  helper.start(slow);
  helper.start(slow);  // finishes the first before it posts the second
  EXPECT_GE(done, 2);
  // While a job is out, run() does both of its halves itself.
  std::atomic<int> halves{0}, elsewhere{0};
  const std::thread::id caller = std::this_thread::get_id();
  helper.run([&](int) {
    ++halves;
    elsewhere += std::this_thread::get_id() != caller;
  });
  EXPECT_EQ(halves, 2);
  EXPECT_EQ(elsewhere, 0);
  helper.finish();
  EXPECT_EQ(done, 3);
  std::function<void()> failing = [] { throw std::runtime_error("job failed"); };
  helper.start(failing);
  EXPECT_THROW(helper.finish(), std::runtime_error);
  helper.finish();  // taken: nothing left
  helper.run([&](int) { ++halves; });
  EXPECT_EQ(halves, 4);
  {
    render::HelperThread gone;
    gone.start(slow);
  }  // the destructor waits for the job
  EXPECT_EQ(done, 4);
  // Started from inside a half of run(), the job runs there and then.
  std::atomic<int> inlineRuns{0};
  std::function<void()> tiny = [&] { ++inlineRuns; };
  helper.run([&](int half) {
    if (half == 0) {
      helper.start(tiny);
      EXPECT_EQ(inlineRuns, 1);
    }
  });
  helper.finish();
  EXPECT_EQ(inlineRuns, 1);
}

TEST(MorphBlender, SplitBlendIsThePlainSumToTheBit) {
  model::VertexStream s = randomStream(30000, 6, 0.3);  // ~54,000 deltas: split
  // A target without normal deltas, and one with a vertex listed twice.
  s.targets[4].normal.clear();
  s.targets[5].vertex.insert(s.targets[5].vertex.begin() + 100, s.targets[5].vertex[100]);
  s.targets[5].position.insert(s.targets[5].position.begin() + 100, glm::vec3(0.003f, -0.002f, 0.001f));
  s.targets[5].normal.insert(s.targets[5].normal.begin() + 100, glm::vec3(0.01f, 0.0f, 0.0f));
  render::MorphBlender split(s);
  ASSERT_TRUE(split.splits());
  render::HelperThread helper;
  std::vector<glm::vec3> pos, nrm;
  for (const std::vector<float>& w : {std::vector<float>{0.5f, 1.0f, 0.25f, 0.0f, 0.7f, -0.3f},
                                      std::vector<float>{0.0f, 0.2f, 0.9f, 1.0f, 0.0f, 0.4f},  // restores first
                                      std::vector<float>{1.0f, 0.5f},  // the rest count as 0
                                      std::vector<float>{1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 9.0f}}) {
    ASSERT_TRUE(split.blend(w, &helper));
    referenceBlend(s, w, pos, nrm);
    EXPECT_TRUE(sameBits(split.positions(), pos));
    EXPECT_TRUE(sameBits(split.normals(), nrm));
  }
  // Back to zero weights: the rest pose exactly; again: nothing to do.
  ASSERT_TRUE(split.blend(std::vector<float>(6, 0.0f), &helper));
  EXPECT_TRUE(sameBits(split.positions(), s.positions));
  EXPECT_TRUE(sameBits(split.normals(), s.normals));
  EXPECT_FALSE(split.blend({}, &helper));
  ASSERT_TRUE(split.blend({0.0f, 0.0f, 0.6f}, &helper));
  referenceBlend(s, {0.0f, 0.0f, 0.6f}, pos, nrm);
  EXPECT_TRUE(sameBits(split.positions(), pos));
}

TEST(MorphBlender, SmallOrUnorderedStreamsBlendUnsplit) {
  render::HelperThread helper;
  std::vector<glm::vec3> pos, nrm;
  // Out of order, the split point would mean nothing; small, it would not pay.
  for (const model::VertexStream& s : {randomStream(30000, 3, 0.4, false), randomStream(2000, 3, 0.5)}) {
    render::MorphBlender b(s);
    EXPECT_FALSE(b.splits());
    const std::vector<float> w{0.5f, 1.0f, 0.25f};
    ASSERT_TRUE(b.blend(w, &helper));
    referenceBlend(s, w, pos, nrm);
    EXPECT_TRUE(sameBits(b.positions(), pos));
    EXPECT_TRUE(sameBits(b.normals(), nrm));
  }
  const model::VertexStream none = randomStream(100, 0, 0.0);  // no targets at all
  render::MorphBlender b(none);
  EXPECT_FALSE(b.splits());
  EXPECT_FALSE(b.blend({1.0f}, &helper));
  EXPECT_TRUE(sameBits(b.positions(), none.positions));
}

TEST(Skinner, SplitSkinningGivesTheSameVerticesToTheBit) {
  // Around the size where the skinner starts splitting, and an odd count.
  for (std::size_t n : {4095u, 4096u, 10001u}) {
    model::VertexStream s = randomStream(n, 0, 0.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (std::size_t v = 0; v < s.positions.size(); ++v) {
      s.joints.push_back({0, 1, 0, 0});
      const float a = u(rng);
      s.weights.push_back({a, 1.0f - a, 0, 0});
    }
    const std::vector<glm::mat4> joints{
        glm::mat4(1.0f), glm::mat4(glm::mat3(0.0f, 1.0f, 0.0f, -1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f))};
    const std::vector<glm::mat3> normals{glm::mat3(joints[0]), glm::mat3(joints[1])};
    render::Skinner alone(s), split(s);
    render::HelperThread helper;
    alone.skin(s.positions, s.normals, joints, normals);
    split.skin(s.positions, s.normals, joints, normals, &helper);
    EXPECT_TRUE(sameBits(alone.positions(), split.positions())) << n;
    EXPECT_TRUE(sameBits(alone.normals(), split.normals())) << n;
    EXPECT_FALSE(sameBits(split.positions(), s.positions)) << n;
    // The last vertex moved too (the second half reached the end).
    EXPECT_NE(split.positions().back(), s.positions.back()) << n;
  }
}
