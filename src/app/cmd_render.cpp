// `facsrig render`: headless stills and frame sequences of an expression.
// A still shows the AUs exactly at their targets (no approach dynamics, idle
// off unless --idle): the same command always writes the same PNG bytes.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/au_list.hpp"
#include "app/appearance_options.hpp"
#include "app/commands.hpp"
#include "session/frame_stepper.hpp"
#include "core/log.hpp"
#include "core/still_face.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/pose_binding.hpp"
#include "app/profile_coverage.hpp"
#include "session/progress_bar.hpp"
#include "app/render_setup.hpp"
#include "app/render_timeline.hpp"
#include "runtime/run_options.hpp"
#include "plugins/speech/speech_render.hpp"
#include "session/timeline_render.hpp"

namespace facsrig::app {
namespace {

struct RenderSettings {
  runtime::EngineOptions engine;
  AppearanceOptions appearance;
  std::string aus;
  std::string out;
  std::string size = "1024x1024";
  std::string camera = "front";
  std::string model;
  std::string aa = "fxaa";
  bool idle = false, noIdle = false;
  bool allowMissing = false;
  int frames = 0;
  double fps = 30.0;
  std::optional<double> speed;
  TimelineRenderOptions timeline;            // --timeline / --openface / --video (render_timeline.cpp)
  plugins::speech::SpeechRenderOptions say;  // --say / --voice / --rate (plugins/speech/speech_render.cpp)
};

int fail(int status, const std::string& message) {
  std::cerr << "facsrig render: " << message << "\n";
  return status;
}

// --size, --camera, --aa and --aus into renderer options and AU values; an
// exit status when one of them is wrong.
std::optional<int> readOptions(const RenderSettings& s, render::OffscreenOptions& o, std::vector<core::AuValue>& aus) {
  std::string error;
  if (!core::parseSize(s.size, o.width, o.height, &error)) return fail(2, "--size " + error);
  auto view = render::cameraViewByName(s.camera);
  if (!view) return fail(2, "--camera '" + s.camera + "': expected front, three-quarter or profile");
  o.camera = *view;
  auto aa = render::antialiasingByName(s.aa);
  if (!aa) return fail(2, "--aa '" + s.aa + "': expected none, fxaa or msaa");
  o.antialiasing = *aa;
  o.allowMissing = s.allowMissing;
  auto values = core::parseAuList(s.aus);
  if (auto* e = std::get_if<std::string>(&values)) return fail(2, "--aus " + *e);
  aus = std::get<std::vector<core::AuValue>>(values);
  if (s.out.empty() && (s.timeline.video.empty() || !(s.timeline.active() || s.say.active())))
    return fail(2, "--out is required (a .png file, or a directory with --frames)");
  return std::nullopt;
}

// The character with its appearance and profile, checked against the AUs
// asked for. A generic profile drives what the character has, said once; any
// other profile's missing targets are an error that names the way out.
struct PreparedRenderer {
  std::unique_ptr<render::OffscreenRenderer> renderer;
  core::RigProfile profile;
};
std::variant<PreparedRenderer, int> createRenderer(const RenderSettings& s, render::OffscreenOptions o,
                                                   const std::vector<core::AuValue>& aus) {
  auto loaded = loadCharacter(s.model, s.engine.profile);
  if (auto* e = std::get_if<std::string>(&loaded)) return fail(1, *e);
  auto& character = std::get<LoadedCharacter>(loaded);
  render::AppearanceRuntime appearance;
  if (auto e = s.appearance.apply(character.model, s.model, appearance)) return fail(1, *e);
  for (const core::AuValue& v : aus)
    if (!character.profile.supports(v.channel))
      return fail(1, "--aus: " + std::string(core::channel(v.channel).name) + " is not driven by the profile " +
                         character.profile.source());
  core::RigProfile profile = character.profile;
  const bool generic = isGenericProfile(s.engine.profile);
  if (const render::PoseBinding pre(character.model, character.profile); !pre.problems().empty()) {
    const ProfileCoverage cov = profileCoverage(pre, character.profile);
    if (generic && cov.nothing() && !s.allowMissing)
      return fail(1, nothingBoundMessage(pre.problems(), s.engine.profile, character.model.source));
    if (generic) {
      o.allowMissing = true;
      core::logInfo("render: " + coverageSummary(cov, s.engine.profile, character.model.source));
    } else if (!s.allowMissing) {
      return fail(1, bindingProblemsMessage(pre.problems()));
    }
  }
  auto created = render::OffscreenRenderer::create(std::move(character.model), std::move(character.profile), o);
  if (auto* e = std::get_if<std::string>(&created)) return fail(1, *e);
  auto renderer = std::move(std::get<std::unique_ptr<render::OffscreenRenderer>>(created));
  if (!generic)
    for (const auto& p : renderer->binding().problems()) core::logWarn("render: " + p + " (ignored: --allow-missing)");
  return PreparedRenderer{std::move(renderer), std::move(profile)};
}

// One PNG of the AUs at target; with --idle, as the face looks one second
// into a run with this seed.
int renderStill(const RenderSettings& s, const std::vector<core::AuValue>& aus, const core::RigProfile& profile,
                render::OffscreenRenderer& renderer) {
  core::FaceState state = core::stillFace(aus);
  if (s.idle) {
    core::ControllerConfig cc{s.engine.tickHz, s.engine.seedOrRandom(), 1.0};
    core::AuController c(cc);
    c.setSupported(profile.supportedChannels());
    c.apply(core::TargetRequest{aus, 1.0, false, core::kApiSource, std::nullopt});
    for (int t = 0; t < s.engine.tickHz; ++t) c.tick();
    state = c.snapshot();
  }
  image::Image image;
  std::string error;
  if (!renderer.render(state, image, &error)) return fail(1, error);
  if (!writePng(image, s.out, &error)) return fail(1, error);
  core::logInfo("render: wrote " + s.out + " (" + s.size + ", " +
          std::string(render::cameraViewName(*render::cameraViewByName(s.camera))) + ")");
  return 0;
}

// A sequence: the engine runs at its tick rate; frames sample it at --fps
// (the frame stepper and PNG sink of --timeline).
int renderSequence(const RenderSettings& s, const std::vector<core::AuValue>& aus, const core::RigProfile& profile,
                   render::OffscreenRenderer& renderer) {
  const std::uint64_t seed = s.engine.seedOrRandom();
  core::ControllerConfig cc{s.engine.tickHz, seed, s.engine.defaultSpeed};
  core::AuController c(cc);
  c.setSupported(profile.supportedChannels());
  const bool idle = !s.noIdle;
  if (!idle) c.idle().setAllEnabled(false);
  // Start at the expression (or approach it from neutral at --speed); a
  // 1 s pre-roll settles idle motion first, so frame 0 is already "alive".
  if (!s.speed) c.apply(core::TargetRequest{aus, 1.0, false, core::kApiSource, std::nullopt});
  for (int t = 0; t < s.engine.tickHz; ++t) c.tick();
  if (s.speed) c.apply(core::TargetRequest{aus, *s.speed, false, core::kApiSource, std::nullopt});
  session::TimelinePlayer nothing(session::Timeline{}, s.engine.tickHz);
  session::FrameStepper frames(c, nothing, s.fps, std::uint64_t(s.frames));
  std::string error;
  auto sink = session::makePngDirectorySink(s.out, frames.frames(), &error);
  if (!sink) return fail(1, error);
  session::ProgressBar progress(std::cerr, frames.frames(), "frames", session::stderrIsTerminal());
  const session::FrameRenderer draw = [&](const core::FaceState& st, const core::FaceState* next, image::Image& img, std::string* e) {
    return renderer.render(st, img, e, next);
  };
  if (!renderTimeline(frames, draw, *sink, &progress, nullptr, &error)) return fail(1, error);
  core::logInfo("render: wrote " + std::to_string(s.frames) + " frames to " + s.out + " at " + std::to_string(s.fps) +
          " fps, seed " + std::to_string(seed) + (idle ? "" : ", idle off"));
  return 0;
}

int runRender(RenderSettings& s) {
  if (!s.engine.applyLogLevel()) return 2;
  render::OffscreenOptions o;
  std::vector<core::AuValue> aus;
  if (auto status = readOptions(s, o, aus)) return *status;
  auto created = createRenderer(s, o, aus);
  if (auto* status = std::get_if<int>(&created)) return *status;
  auto& [rendererPtr, profile] = std::get<PreparedRenderer>(created);
  render::OffscreenRenderer& renderer = *rendererPtr;

  const core::ControllerConfig cc{s.engine.tickHz, s.engine.seedOrRandom(), s.engine.defaultSpeed};
  if (s.say.active()) {
    if (s.timeline.active()) return fail(2, "give --say or --timeline/--openface, not both");
    return renderSpeechJob(s.say, aus, cc, !s.noIdle, s.fps, s.out, s.timeline.video, renderer);
  }
  if (s.timeline.active()) {
    s.timeline.maxFrames = s.frames;  // --frames caps a timeline's frames
    return renderTimelineJob(s.timeline, cc, !s.noIdle, s.fps, s.out, renderer);
  }
  if (!s.timeline.video.empty()) return fail(2, "--video needs --timeline or --openface");
  return s.frames <= 0 ? renderStill(s, aus, profile, renderer) : renderSequence(s, aus, profile, renderer);
}

}  // namespace

CommandEntry addRenderCommand(CLI::App& app) {
  auto s = std::make_shared<RenderSettings>();
  CLI::App* sub = app.add_subcommand("render", "Render an expression headless to a PNG (or a PNG sequence)");
  s->engine.add(*sub);
  s->appearance.add(*sub);
  sub->add_option("--aus", s->aus, "AU intensities, e.g. AU1=3,AU2=3,AU5=3,AU26=3 (0-5 or A-E; AU12L for one side)");
  sub->add_option("--out", s->out, "Output PNG file; with --frames, a new directory for frame_000000.png, ...");
  sub->add_option("--size", s->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  sub->add_option("--camera", s->camera, "front, three-quarter or profile")->capture_default_str();
  sub->add_option("--model", s->model, "glTF 2.0 model (.glb or .gltf; default: the bundled head)");
  sub->add_option("--aa", s->aa, "Antialiasing: none, fxaa or msaa (4x)")->capture_default_str();
  sub->add_flag("--idle", s->idle, "Stills: show idle motion (as one second into a run with --seed)");
  sub->add_flag("--no-idle", s->noIdle, "Sequences: idle motion off (it runs by default)");
  sub->add_flag("--allow-missing", s->allowMissing, "Profile targets or nodes absent from the model drive nothing (warned) instead of failing");
  sub->add_option("--frames", s->frames, "Render a sequence of N frames with dynamics and idle motion; with --timeline/--openface, at most N frames")
      ->check(CLI::Range(0, 1000000));
  sub->add_option("--fps", s->fps, "Sequence frame rate")->check(CLI::Range(1.0, 1000.0))->capture_default_str();
  sub->add_option("--speed", s->speed,
                  "Sequences: start neutral and approach --aus at this speed (fraction per 1/60 s) instead of starting at it")
      ->check(CLI::Range(0.0, 1.0));
  s->timeline.add(*sub);
  s->say.add(*sub);
  return {sub, [s] { return runRender(*s); }};
}

}  // namespace facsrig::app
