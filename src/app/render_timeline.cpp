#include "app/render_timeline.hpp"

#include <CLI/CLI.hpp>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/log.hpp"
#include "render/offscreen_renderer.hpp"
#include "session/performance.hpp"
#include "session/timeline_render.hpp"
#include "plugins/speech/timeline_speech_render.hpp"

namespace facsrig::app {

namespace {

// Writes every frame to all of its sinks (PNG directory and video).
class TeeSink : public session::FrameSink {
 public:
  void add(std::unique_ptr<session::FrameSink> s) { sinks_.push_back(std::move(s)); }
  bool write(const image::Image& f, std::string* error) override {
    for (auto& s : sinks_)
      if (!s->write(f, error)) return false;
    return true;
  }
  bool finish(std::string* error) override {
    bool ok = true;
    for (auto& s : sinks_) ok = s->finish(error) && ok;
    return ok;
  }
  std::string describe() const override {
    std::string d;
    for (const auto& s : sinks_) d += (d.empty() ? "" : " and ") + s->describe();
    return d;
  }

 private:
  std::vector<std::unique_ptr<session::FrameSink>> sinks_;
};

}  // namespace

void TimelineRenderOptions::add(CLI::App& sub) {
  sub.add_option("--timeline", timeline, "Render a timeline (CSV/JSON) frame by frame at --fps (frame k = time k/fps)");
  sub.add_option("--openface", openface, "Render an OpenFace 2.x output CSV frame by frame")->type_name("FILE.csv");
  sub.add_option("--confidence", confidence, "With --openface: rows below this confidence hold the last good values")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub.add_option("--video", video, "With --timeline/--openface: pipe the frames into ffmpeg to make this video (e.g. out.mp4)");
  sub.add_flag("--overwrite", overwrite, "Replace an existing --video file or frames in --out (refused otherwise)");
}

int renderTimelineJob(const TimelineRenderOptions& t, const core::ControllerConfig& config, bool idle, double fps,
                      const std::string& outDir, render::OffscreenRenderer& renderer) {
  if (!t.timeline.empty() && !t.openface.empty()) {
    std::cerr << "facsrig render: give --timeline or --openface, not both\n";
    return 2;
  }
  session::OpenFaceOptions o;
  o.minConfidence = t.confidence;
  const bool openface = !t.openface.empty();
  auto loaded = loadPerformance(openface ? t.openface : t.timeline, openface ? session::PerformanceKind::OpenFace : session::PerformanceKind::Timeline, o,
                                "facsrig render");
  if (auto* e = std::get_if<std::string>(&loaded)) {
    std::cerr << "facsrig render: " << *e << "\n";
    return 1;
  }
  session::Performance& p = std::get<session::Performance>(loaded);
  for (const auto& w : p.warnings) core::logWarn(w);
  if (openface) core::logInfo(describeOpenFace(p, t.confidence));
  session::Timeline timeline = std::move(p.timeline);
  core::AuController face(config);
  face.setSupported(renderer.profile().supportedChannels());
  if (!idle) {
    face.idle().setAllEnabled(false);
    face.idle().settle();  // frame 0 already still
  }
  if (!t.openface.empty()) {
    for (const auto& n : dropUnsupported(timeline, face)) core::logInfo("render: the face does not show " + n + "; left out");
  } else if (std::string err = checkTimeline(timeline, face); !err.empty()) {
    std::cerr << "facsrig render: " << err << "\n";
    return 1;
  }
  if (hasSayEvents(timeline))  // the voices too: plugins/speech/timeline_speech_render.cpp
    return plugins::speech::renderSpokenTimeline(std::move(timeline), face, fps,
                                {outDir, t.video, t.overwrite, std::uint64_t(std::max(0, t.maxFrames))}, renderer);
  session::TimelinePlayer player(std::move(timeline), config.tickHz);
  session::FrameStepper frames(face, player, fps);
  if (t.maxFrames > 0) frames.limit(std::uint64_t(t.maxFrames));

  std::string error;
  TeeSink sink;
  if (!outDir.empty()) {
    auto png = session::makePngDirectorySink(outDir, frames.frames(), &error, t.overwrite);
    if (!png) {
      std::cerr << "facsrig render: " << error << "\n";
      return 1;
    }
    sink.add(std::move(png));
  }
  if (!t.video.empty()) {
    // Refused before any frame is rendered, like a directory that holds frames.
    std::error_code ec;
    if (!t.overwrite && std::filesystem::exists(t.video, ec)) {
      std::cerr << "facsrig render: --video " << t.video << ": the file exists; it is not overwritten (--overwrite replaces it)\n";
      return 1;
    }
    std::signal(SIGPIPE, SIG_IGN);  // ffmpeg exiting early is an error message, not a crash
    auto video = session::makeFfmpegSink(t.video, renderer.options().width, renderer.options().height, fps, &error);
    if (!video) {
      std::cerr << "facsrig render: " << error << "\n";
      return 1;
    }
    sink.add(std::move(video));
  }
  session::ProgressBar progress(std::cerr, frames.frames(), "frames", session::stderrIsTerminal());
  const session::FrameRenderer draw = [&](const core::FaceState& s, const core::FaceState* next, image::Image& img, std::string* e) {
    return renderer.render(s, img, e, next);
  };
  session::TimelineRenderStats stats;
  if (!renderTimeline(frames, draw, sink, &progress, &stats, &error)) {
    std::cerr << "facsrig render: " << error << "\n";
    return 1;
  }
  core::logInfo("render: " + std::to_string(stats.frames) + " frames of " + (t.openface.empty() ? t.timeline : t.openface) +
          " at " + std::to_string(fps) + " fps to " + sink.describe() +
          (player.refused().empty() ? "" : " (" + std::to_string(player.refused().size()) + " rows refused)"));
  return 0;
}

}  // namespace facsrig::app
