#include "plugins/speech/speech_media.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <csignal>

#include "render/offscreen_renderer.hpp"

extern char** environ;

namespace facsrig::plugins::speech {

// Runs a program (no shell, so no quoting); false with *error unless it exits 0.
static bool runProgram(const std::vector<std::string>& args, std::string* error) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    *error = "cannot start " + args[0];
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    *error = args[0] + " failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) + ")";
    return false;
  }
  return true;
}

// Both sinks of one frame sequence (PNG directory and the silent video).
bool writeFrameToAll(std::vector<std::unique_ptr<session::FrameSink>>& sinks, const image::Image& img, std::string* error) {
  for (auto& s : sinks)
    if (!s->write(img, error)) return false;
  return true;
}

bool muxVoice(const std::string& silentVideo, const std::string& wav, const std::string& out, std::string* error) {
  return runProgram({"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-i", silentVideo, "-i", wav, "-map", "0:v",
                     "-map", "1:a", "-c:v", "copy", "-c:a", "aac", "-b:a", "96k", out},
                    error);
}

// The PNG directory and/or the silent video (muxed with the voice afterwards).
bool makeSpeechSinks(const std::string& outDir, const std::string& silentVideo, std::uint64_t frames, double fps,
                     const render::OffscreenRenderer& renderer, std::vector<std::unique_ptr<session::FrameSink>>& sinks,
                     std::string* error, bool overwrite) {
  if (!outDir.empty()) {
    auto png = session::makePngDirectorySink(outDir, frames, error, overwrite);
    if (!png) return false;
    sinks.push_back(std::move(png));
  }
  if (!silentVideo.empty()) {
    std::signal(SIGPIPE, SIG_IGN);  // ffmpeg exiting early is an error message, not a crash
    auto v = session::makeFfmpegSink(silentVideo, renderer.options().width, renderer.options().height, fps, error);
    if (!v) return false;
    sinks.push_back(std::move(v));
  }
  return true;
}

}  // namespace facsrig::plugins::speech
