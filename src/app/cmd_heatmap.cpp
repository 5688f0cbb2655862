// `facsrig heatmap FILE [FILE2] --out map.png`: AU activation maps of
// timelines or OpenFace CSVs (one row per AU, time along x, brighter =
// stronger), side by side, with the 2-D correlation coefficient of two inputs.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "session/activation_map_image.hpp"
#include "app/commands.hpp"
#include "core/log.hpp"
#include "session/performance.hpp"
#include "runtime/run_options.hpp"
#include "session/text_table.hpp"

namespace facsrig::app {
namespace {

struct HeatmapSettings {
  runtime::EngineOptions engine;
  std::vector<std::string> inputs;
  std::string out;
  std::string valuesCsv;
  double rate = 30.0;
  double confidence = 0.8;
  std::vector<std::string> aus;
};

std::optional<session::Timeline> load(const std::string& path, const HeatmapSettings& s, bool* openface) {
  session::OpenFaceOptions o;
  o.minConfidence = s.confidence;
  auto loaded = loadPerformance(path, session::PerformanceKind::Detect, o);
  if (auto* err = std::get_if<std::string>(&loaded)) {
    std::cerr << "facsrig heatmap: " << *err << "\n";
    return std::nullopt;
  }
  session::Performance& p = std::get<session::Performance>(loaded);
  for (const auto& w : p.warnings) core::logWarn(w);
  *openface = p.openface;
  return std::move(p.timeline);
}

bool writeValues(const std::string& path, const std::vector<session::ActivationMap>& maps, const std::vector<std::string>& names) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    std::cerr << "facsrig heatmap: " << path << ": cannot write\n";
    return false;
  }
  std::fprintf(f, "# facsrig activation map values: one row per input, AU and column; intensity 0-5\ninput,au,column,time,intensity\n");
  for (std::size_t m = 0; m < maps.size(); ++m)
    for (std::size_t r = 0; r < maps[m].aus.size(); ++r)
      for (std::size_t c = 0; c < maps[m].columns; ++c)
        std::fprintf(f, "%s,AU%d,%zu,%.6f,%.4f\n", names[m].c_str(), maps[m].aus[r], c,
                     maps[m].duration * double(c) / double(maps[m].columns), maps[m].at(r, c));
  return std::fclose(f) == 0;
}

int heatmap(HeatmapSettings& s) {
  if (!s.engine.applyLogLevel()) return 2;
  std::vector<session::Timeline> timelines;
  std::vector<std::string> titles;
  for (const std::string& path : s.inputs) {
    bool openface = false;
    auto t = load(path, s, &openface);
    if (!t) return 1;
    timelines.push_back(std::move(*t));
    titles.push_back(std::filesystem::path(path).filename().string() + (openface ? " (OpenFace)" : ""));
  }
  std::vector<int> aus;
  if (s.aus.empty()) {
    std::vector<const session::Timeline*> ptrs;
    for (const auto& t : timelines) ptrs.push_back(&t);
    aus = defaultMapAus(ptrs);
  } else {
    for (const std::string& key : s.aus) {
      auto ids = core::resolveAuKey(key.rfind("AU", 0) == 0 || key.rfind("au", 0) == 0 ? key : "AU" + key);
      if (!ids || (core::channel(ids->front()).side != core::Side::Both && ids->size() != 2)) {
        std::cerr << "facsrig heatmap: --aus: unknown AU \"" << key << "\" (give AU numbers; rows show both sides)\n";
        return 2;
      }
      aus.push_back(core::channel(ids->front()).code);
    }
  }
  core::ControllerConfig config;
  config.tickHz = s.engine.tickHz;
  config.seed = s.engine.seedOrRandom();
  config.defaultSpeed = s.engine.defaultSpeed;
  for (const auto& t : timelines)
    if (auto e = checkActivationMapSize(t, s.rate, aus.size()); !e.empty()) {
      std::cerr << "facsrig heatmap: " << e << "\n";
      return 1;
    }
  std::vector<session::ActivationMap> maps;
  for (const auto& t : timelines) maps.push_back(buildActivationMap(t, config, s.rate, aus));

  std::string caption;
  if (maps.size() == 2) {
    const auto r = correlation2d(maps[0], maps[1]);
    char buf[200];
    if (r)
      std::snprintf(buf, sizeof buf, "2-D correlation r = %.4f (Pearson over %zu AUs x %zu columns)", *r, aus.size(),
                    std::max(maps[0].columns, maps[1].columns));
    else
      std::snprintf(buf, sizeof buf, "2-D correlation undefined: a map is constant");
    caption = buf;
    std::cout << caption << "\n";
  }
  if (!s.valuesCsv.empty() && !writeValues(s.valuesCsv, maps, s.inputs)) return 1;
  std::vector<session::HeatmapPanel> panels;
  for (std::size_t i = 0; i < maps.size(); ++i) panels.push_back({&maps[i], titles[i]});
  std::string error;
  if (!writePng(drawHeatmaps(panels, caption), s.out, &error)) {
    std::cerr << "facsrig heatmap: " << error << "\n";
    return 1;
  }
  core::logInfo("heatmap: wrote " + s.out);
  return 0;
}

}  // namespace

CommandEntry addHeatmapCommand(CLI::App& app) {
  auto s = std::make_shared<HeatmapSettings>();
  CLI::App* sub = app.add_subcommand("heatmap", "Draw AU activation maps of timelines or OpenFace CSVs; two inputs: their 2-D correlation");
  sub->add_option("FILE", s->inputs, "One or two timelines or OpenFace CSVs (detected by their header)")->required()->expected(1, 2);
  sub->add_option("--out", s->out, "PNG to write")->required()->type_name("PNG");
  sub->add_option("--rate", s->rate, "Map columns per second (samples of the simulated face)")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  sub->add_option("--confidence", s->confidence, "OpenFace rows below this confidence hold the last good values")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--aus", s->aus, "AU rows to show, e.g. --aus 1,2,12 (default: OpenFACS's 18 plus any other active AU)")
      ->delimiter(',');
  sub->add_option("--values", s->valuesCsv, "Also write the map values as CSV (input, au, column, time, intensity)")
      ->type_name("FILE.csv");
  s->engine.add(*sub);
  return {sub, [s] { return heatmap(*s); }};
}

}  // namespace facsrig::app
