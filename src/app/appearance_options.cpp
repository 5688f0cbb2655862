#include "app/appearance_options.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/render_setup.hpp"

namespace facsrig::app {

void AppearanceOptions::add(CLI::App& app) {
  app.add_option("--identity", identity, "Face identity: 0 = ICT's generic face, N >= 1 a reproducible random face");
  app.add_option("--identity-file", identityFile, "Face identity from ICT-FaceKit coefficients (JSON with identity_coefficients)")
      ->type_name("FILE.json");
  app.add_option("--skin", skin, "Skin tone: Monk Skin Tone Scale swatch 1..10")->check(CLI::Range(1, 10));
  app.add_option("--eyes", eyes, std::string("Iris colour: ") + render::eyeColourNames())
      ->check(CLI::IsMember({"brown", "hazel", "green", "blue", "grey", "gray"}));
}

namespace {
std::string identityPathFor(const std::string& modelPath) {
  const std::filesystem::path p(modelPath.empty() ? defaultModelPath() : modelPath);
  return (p.parent_path() / "identity.bin").string();
}
}  // namespace

std::optional<std::string> AppearanceOptions::apply(model::Model& m, const std::string& modelPath,
                                                    render::AppearanceRuntime& rt) const {
  const std::string idPath = identityPathFor(modelPath);
  const bool wanted = identity.has_value() || !identityFile.empty();
  if (wanted || std::filesystem::exists(idPath)) {
    if (auto e = rt.loadIdentities(m, idPath); e && wanted) return "--identity: " + *e;
  }
  render::AppearanceChange c;
  if (identity && !identityFile.empty()) return "--identity and --identity-file: give one of them";
  if (identity) c.identity = model::drawIdentity(*identity, rt.modes());
  if (!identityFile.empty()) {
    auto w = model::loadIdentityCoefficients(identityFile, rt.modes());
    if (auto* e = std::get_if<std::string>(&w)) return "--identity-file: " + *e;
    c.identity = std::get<std::vector<float>>(w);
  }
  if (skin) c.skin = render::monkSkinTone(*skin);
  if (!eyes.empty()) c.eyes = render::irisColour(eyes);
  rt.apply(m, c);
  return std::nullopt;
}

void addAppearanceCommands(core::Api& api, render::AppearanceRuntime& rt) {
  using nlohmann::json;
  api.addCommand("identity", {"index", "file"}, [&rt](const json& m) {
    if (!rt.hasIdentities()) throw core::ParseError("identity: this model has no identity modes (identity.bin)");
    render::AppearanceChange c;
    if (m.contains("index")) {
      if (!m["index"].is_number_unsigned()) throw core::ParseError("/index: expected a whole number >= 0");
      c.identity = model::drawIdentity(m["index"].get<std::uint64_t>(), rt.modes());
    } else if (m.contains("file")) {
      if (!m["file"].is_string()) throw core::ParseError("/file: expected a file name");
      auto w = model::loadIdentityCoefficients(m["file"].get<std::string>(), rt.modes());
      if (auto* e = std::get_if<std::string>(&w)) throw core::ParseError("/file: " + *e);
      c.identity = std::get<std::vector<float>>(w);
    } else {
      throw core::ParseError("identity: give \"index\" or \"file\"");
    }
    rt.post(std::move(c));
    return json::object();
  });
  api.addCommand("appearance", {"skin", "eyes"}, [&rt](const json& m) {
    render::AppearanceChange c;
    if (m.contains("skin")) {
      if (!m["skin"].is_number_integer() || !render::monkSkinTone(m["skin"].get<int>()))
        throw core::ParseError("/skin: expected a Monk skin tone 1..10");
      c.skin = render::monkSkinTone(m["skin"].get<int>());
    }
    if (m.contains("eyes")) {
      if (!m["eyes"].is_string() || !render::irisColour(m["eyes"].get<std::string>()))
        throw core::ParseError(std::string("/eyes: expected ") + render::eyeColourNames());
      c.eyes = render::irisColour(m["eyes"].get<std::string>());
    }
    rt.post(std::move(c));
    return json::object();
  });
}

}  // namespace facsrig::app
