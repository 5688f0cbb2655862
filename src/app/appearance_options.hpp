// --identity, --identity-file, --skin and --eyes (on facsrig, render and
// play), and the API commands that change them live. The work is in
// src/render/appearance and src/model/identity; this is the glue.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/api.hpp"
#include "render/appearance.hpp"
#include "model/model.hpp"
#include "runtime/cli_fwd.hpp"

namespace facsrig::app {

struct AppearanceOptions {
  std::optional<std::uint64_t> identity;
  std::string identityFile;
  std::optional<int> skin;
  std::string eyes;

  void add(CLI::App& app);
  // Applies the options to a freshly loaded model (identity.bin beside
  // `modelPath`, or beside the bundled head). Errors name the option and file.
  std::optional<std::string> apply(model::Model& m, const std::string& modelPath, render::AppearanceRuntime& rt) const;
};

// {"cmd":"identity","index":N} or {"cmd":"identity","file":"F.json"}, and
// {"cmd":"appearance","skin":1..10,"eyes":"blue"}: validated on the API
// thread, applied by the render loop between frames (rt.update()).
void addAppearanceCommands(core::Api& api, render::AppearanceRuntime& rt);

}  // namespace facsrig::app
