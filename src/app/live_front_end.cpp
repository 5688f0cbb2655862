#include "app/live_front_end.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "runtime/assets.hpp"
#include "model/gltf_loader.hpp"
#include "app/live_window.hpp"
#include "core/log.hpp"
#include "render/pose_binding.hpp"
#include "render/renderer.hpp"
#include "app/profile_coverage.hpp"
#include "app/render_setup.hpp"
#include "render/sdl_window.hpp"

namespace facsrig::app {

namespace {

// --render-scale: a number in [0.25, 1], or -1 for "auto"; nullopt for anything else.
std::optional<float> parseRenderScale(const std::string& v) {
  if (v == "auto") return -1.0f;
  char* end = nullptr;
  const float s = std::strtof(v.c_str(), &end);
  if (!v.empty() && *end == 0 && s >= render::Renderer::kMinRenderScale && s <= 1.0f) return s;
  return std::nullopt;
}

}  // namespace

void LiveFrontEnd::addOptions(CLI::App& app) {
  app.add_flag("--headless", headless_, "No window even when a display is available");
  app.add_option("--model", model_, "The window's glTF character (default: the bundled head)");
  app.add_option("--aa", aa_, "Window antialiasing: none, fxaa or msaa")
      ->check(CLI::IsMember({"none", "fxaa", "msaa"}))
      ->capture_default_str();
  app.add_option("--render-scale", renderScale_,
                 "Draw the window's face at this share of its pixels across and down and scale it up: 0.25-1 "
                 "(0.75 shades 56 % of the pixels), or auto (0.5-1, lowered and raised to keep 60 fps). Frame "
                 "rate for sharpness on a slow machine; stills, sequences and the bench draw every pixel")
      ->check([](const std::string& v) {
        return parseRenderScale(v) ? std::string() : std::string("must be auto or a number from 0.25 to 1 (0.75)");
      })
      ->capture_default_str();
  app.add_flag("--overlay", overlay_, "Start with the overlay (H) shown");
  app.add_option("--window-size", size_, "The window's first size, WxH points (default 960x960)")
      ->check([](const std::string& v) {
        int w = 0, h = 0;
        char end = 0;
        return std::sscanf(v.c_str(), "%dx%d%c", &w, &h, &end) == 2 && w >= 64 && h >= 64 && w <= 16384 && h <= 16384
                   ? std::string()
                   : std::string("must be WxH, 64-16384 each (1280x720)");
      });
  app.add_option("--screenshot", screenshot_, "Write the window's last frame to this PNG on exit");
  appearanceOptions_.add(app);
}

std::optional<int> LiveFrontEnd::prepare(runtime::RigRuntime& rig, const std::string& who, const std::string& profileSpec) {
  if (headless_ || !(render::displayAvailable() || std::getenv("SDL_VIDEODRIVER"))) return std::nullopt;
  const std::string path = model_.empty() ? defaultModelPath() : model_;
  auto m = model::loadModel(path);
  if (auto* e = std::get_if<std::string>(&m)) {
    if (!model_.empty() || std::filesystem::exists(path)) {
      std::cerr << who << ": " << *e << "\n";
      return 1;
    }
    core::logInfo("no bundled head at " + path + "; running headless");
    return std::nullopt;
  }
  character_ = std::move(std::get<model::Model>(m));
  if (auto e = appearanceOptions_.apply(*character_, model_, appearance_)) {
    std::cerr << who << ": " << *e << "\n";
    return 1;
  }
  addAppearanceCommands(rig.api(), appearance_);
  const render::PoseBinding binding(*character_, rig.profile());
  if (!binding.problems().empty()) {
    // A generic profile (arkit, openfacs) drives what the character has.
    const ProfileCoverage cov = profileCoverage(binding, rig.profile());
    if (!isGenericProfile(profileSpec) || cov.nothing()) {
      std::cerr << who << ": "
                << (cov.nothing() ? nothingBoundMessage(binding.problems(), profileSpec, path)
                                  : bindingProblemsMessage(binding.problems()))
                << "\n";
      return 1;
    }
    core::logInfo(coverageSummary(cov, profileSpec, path));
  }
  return std::nullopt;
}

runtime::RigSession::FrontEnd LiveFrontEnd::frontEnd(double duration, std::function<bool()> done) {
  if (!character_) return {};
  return [this, duration, done = std::move(done)](runtime::RigRuntime& rig, const sigset_t& signals, std::string* error) {
    WindowSettings ws;
    ws.model = &*character_;
    ws.antialiasing = aa_;
    ws.renderScale = parseRenderScale(renderScale_).value_or(1.0f);  // checked when parsed
    ws.duration = duration;
    ws.screenshot = screenshot_;
    ws.overlay = overlay_;
    ws.done = done;
    ws.appearance = &appearance_;
    ws.width = 960;
    ws.height = 960;
    std::sscanf(size_.c_str(), "%dx%d", &ws.width, &ws.height);
    return runLiveWindow(rig, ws, signals, error);
  };
}

}  // namespace facsrig::app
