#include "session/frame_sink.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "session/png_directory_sink.hpp"

namespace facsrig::session {

namespace fs = std::filesystem;

std::string pngFrameName(std::uint64_t frame, std::uint64_t frameCount) {
  const int digits = std::max<int>(6, int(std::to_string(frameCount ? frameCount - 1 : 0).size()));
  std::string n = std::to_string(frame);
  return "frame_" + std::string(std::size_t(std::max(0, digits - int(n.size()))), '0') + n + ".png";
}

namespace {

// The shell-quoted form of an argument.
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class FfmpegSink : public FrameSink {
 public:
  FfmpegSink(std::FILE* pipe, std::string out, int w, int h) : pipe_(pipe), out_(std::move(out)), w_(w), h_(h) {}
  ~FfmpegSink() override {
    if (pipe_) ::pclose(pipe_);
  }
  bool write(const image::Image& frame, std::string* error) override {
    if (frame.width != w_ || frame.height != h_) {
      if (error) *error = out_ + ": frame size changed";
      return false;
    }
    if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size()) {
      if (error) *error = out_ + ": ffmpeg stopped reading frames (see its messages above)";
      return false;
    }
    return true;
  }
  bool finish(std::string* error) override {
    const int st = ::pclose(pipe_);
    pipe_ = nullptr;
    if (st != 0) {
      if (error) *error = out_ + ": ffmpeg failed (exit status " + std::to_string(WIFEXITED(st) ? WEXITSTATUS(st) : st) + ")";
      return false;
    }
    return true;
  }
  std::string describe() const override { return out_ + " (ffmpeg)"; }

 private:
  std::FILE* pipe_;
  std::string out_;
  int w_, h_;
};

}  // namespace

std::unique_ptr<FrameSink> makePngDirectorySink(const std::string& dir, std::uint64_t frameCount, std::string* error,
                                                bool overwrite) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    if (error) *error = dir + ": cannot create the output directory: " + (ec ? ec.message() : "not a directory");
    return nullptr;
  }
  if (!overwrite && fs::exists(fs::path(dir) / pngFrameName(0, frameCount))) {
    if (error) *error = dir + ": already holds " + pngFrameName(0, frameCount) + "; frames are never overwritten (use an empty directory, or --overwrite)";
    return nullptr;
  }
  return std::make_unique<PngDirectorySink>(dir, frameCount);
}

bool ffmpegAvailable() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / "ffmpeg").c_str(), X_OK) == 0) return true;
  return false;
}

std::unique_ptr<FrameSink> makeFfmpegSink(const std::string& outPath, int width, int height, double fps,
                                          std::string* error) {
  if (!ffmpegAvailable()) {
    if (error) *error = "--video needs ffmpeg, which is not installed (Debian: apt-get install ffmpeg); use --out DIR for PNG frames";
    return nullptr;
  }
  std::ostringstream cmd;
  cmd << "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s " << width << "x" << height
      << " -r " << fps << " -i - -an -pix_fmt yuv420p " << quote(outPath);
  std::FILE* p = ::popen(cmd.str().c_str(), "w");
  if (!p) {
    if (error) *error = std::string("cannot start ffmpeg: ") + std::strerror(errno);
    return nullptr;
  }
  return std::make_unique<FfmpegSink>(p, outPath, width, height);
}

}  // namespace facsrig::session
