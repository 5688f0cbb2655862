#include "render/appearance.hpp"

#include <cmath>

namespace facsrig::render {

namespace {
float linear(int c) {
  const float x = float(c) / 255.0f;
  return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}
glm::vec3 hex(unsigned rgb) {
  return glm::vec3(linear(int(rgb >> 16) & 255), linear(int(rgb >> 8) & 255), linear(int(rgb) & 255));
}
}  // namespace

std::optional<unsigned> monkSwatch(int tone) {
  // Monk Skin Tone Scale (Ellis Monk, 2019; skintone.google), swatches 1-10.
  static const unsigned kSwatches[10] = {0xf6ede4, 0xf3e7db, 0xf7ead0, 0xeadaba, 0xd7bd96,
                                         0xa07e56, 0x825c43, 0x604134, 0x3a312a, 0x292420};
  if (tone < 1 || tone > 10) return std::nullopt;
  return kSwatches[tone - 1];
}

std::optional<glm::vec3> monkSkinTone(int tone) {
  const std::optional<unsigned> s = monkSwatch(tone);
  if (!s) return std::nullopt;
  return hex(*s) * 0.5f;
}

std::optional<glm::vec3> irisColour(std::string_view name) {
  // Multiplied by the iris texture's grey structure.
  if (name == "brown") return hex(0x6b4a2e);
  if (name == "hazel") return hex(0x8c7a45);
  if (name == "green") return hex(0x6f8a55);
  if (name == "blue") return hex(0x6f93b8);
  if (name == "grey" || name == "gray") return hex(0x9099a0);
  return std::nullopt;
}

const char* eyeColourNames() { return "brown|hazel|green|blue|grey"; }

int applySkinTone(model::Model& m, const glm::vec3& tone) {
  int n = 0;
  for (auto& mat : m.materials)
    if (mat.name == "skin" || mat.name == "lips" || mat.name == "skin_head") {
      mat.baseColor = glm::vec4(tone, mat.baseColor.a);
      ++n;
    }
  return n;
}

int applyIrisColour(model::Model& m, const glm::vec3& colour) {
  int n = 0;
  for (auto& mat : m.materials)
    if (mat.name == "iris") {
      mat.baseColor = glm::vec4(colour, mat.baseColor.a);
      ++n;
    }
  return n;
}

void AppearanceMailbox::post(AppearanceChange c) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!pending_) {
    pending_ = std::move(c);
    return;
  }
  // Later requests win, field by field.
  if (c.identity) pending_->identity = std::move(c.identity);
  if (c.skin) pending_->skin = c.skin;
  if (c.eyes) pending_->eyes = c.eyes;
}

std::optional<AppearanceChange> AppearanceMailbox::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<AppearanceChange> c = std::move(pending_);
  pending_.reset();
  return c;
}

std::optional<std::string> AppearanceRuntime::loadIdentities(const model::Model& m, const std::string& path) {
  auto modes = model::loadIdentityModes(path);
  if (auto* e = std::get_if<std::string>(&modes)) return *e;
  auto baker = model::IdentityBaker::create(m, std::move(std::get<model::IdentityModes>(modes)));
  if (auto* e = std::get_if<std::string>(&baker)) return *e;
  baker_.emplace(std::move(std::get<model::IdentityBaker>(baker)));
  return std::nullopt;
}

bool AppearanceRuntime::apply(model::Model& m, const AppearanceChange& c) const {
  if (c.skin) applySkinTone(m, *c.skin);
  if (c.eyes) applyIrisColour(m, *c.eyes);
  if (c.identity && baker_) {
    baker_->apply(m, *c.identity);
    return true;
  }
  return false;
}

bool AppearanceRuntime::update(model::Model& m) {
  auto c = box_.take();
  return c ? apply(m, *c) : false;
}

}  // namespace facsrig::render
