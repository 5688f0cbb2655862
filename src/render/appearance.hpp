// How the default head looks beyond its shape: skin tone (the ten Monk Skin
// Tone Scale swatches, --skin 1..10), iris colour (--eyes), and the identity
// (--identity N, --identity-file F.json), plus a hand-over for switching any
// of them live from the API thread to the render thread.
#pragma once

#include <glm/vec3.hpp>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/identity.hpp"
#include "model/model.hpp"

namespace facsrig::render {

// Monk swatch 1..10 as sRGB 0xRRGGBB.
std::optional<unsigned> monkSwatch(int tone);
// Linear albedo factor of Monk swatch 1..10 (the swatch's sRGB colour,
// linearised, x 0.5 so the lit skin lands near the swatch).
std::optional<glm::vec3> monkSkinTone(int tone);
// brown, hazel, green, blue, grey (linear iris factor).
std::optional<glm::vec3> irisColour(std::string_view name);
const char* eyeColourNames();  // "brown|hazel|green|blue|grey"

// Sets the base colour factors of the skin materials (skin, lips, skin_head)
// and of the iris. Returns how many materials changed.
int applySkinTone(model::Model& m, const glm::vec3& tone);
int applyIrisColour(model::Model& m, const glm::vec3& colour);

// A pending appearance change, handed from the API (any thread) to the
// render loop, which applies it between frames.
struct AppearanceChange {
  std::optional<std::vector<float>> identity;  // weights
  std::optional<glm::vec3> skin, eyes;
};
class AppearanceMailbox {
 public:
  void post(AppearanceChange c);
  std::optional<AppearanceChange> take();

 private:
  std::mutex mutex_;
  std::optional<AppearanceChange> pending_;
};

// The render thread's side: owns the identity baker (identity.bin beside the
// model) and applies posted changes between frames.
class AppearanceRuntime {
 public:
  // Loads the identity modes; an error names the file.
  std::optional<std::string> loadIdentities(const model::Model& m, const std::string& identityPath);
  bool hasIdentities() const { return baker_.has_value(); }
  std::size_t modes() const { return baker_ ? baker_->modes() : 0; }
  // Applies a change now (the caller's thread must own the model). True when
  // the rest geometry changed (the renderer must re-upload it).
  bool apply(model::Model& m, const AppearanceChange& c) const;
  // Thread-safe: queue a change for update().
  void post(AppearanceChange c) { box_.post(std::move(c)); }
  // Render thread: applies the latest posted change; true when the geometry changed.
  bool update(model::Model& m);

 private:
  std::optional<model::IdentityBaker> baker_;
  AppearanceMailbox box_;
};

}  // namespace facsrig::render
