#include "session/png_directory_sink.hpp"

#include <filesystem>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace facsrig::session {

PngDirectorySink::PngDirectorySink(std::string dir, std::uint64_t frameCount, std::size_t queued)
    : dir_(std::move(dir)), count_(frameCount), queued_(std::max<std::size_t>(queued, 1)) {
  encoder_ = std::thread([this] { encodeLoop(); });
}

PngDirectorySink::~PngDirectorySink() { stop(); }

void PngDirectorySink::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (encoder_.joinable()) encoder_.join();
}

bool PngDirectorySink::write(const image::Image& frame, std::string* error) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.size() < queued_ || !failure_.empty(); });
  if (!failure_.empty() || closing_) {
    if (error) *error = failure_.empty() ? dir_ + ": the sink is finished" : failure_;
    return false;
  }
  Job job;
  job.index = next_++;
  if (!spare_.empty()) {
    job.image = std::move(spare_.back());
    spare_.pop_back();
  }
  job.image.width = frame.width;
  job.image.height = frame.height;
  job.image.rgba.assign(frame.rgba.begin(), frame.rgba.end());
  jobs_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
  return true;
}

void PngDirectorySink::encodeLoop() {
  // Below the renderer's threads: an encoder competing with llvmpipe's
  // rasterisers slows every frame, one waiting for the drawing thread's
  // single-core stretch costs nothing (offline 512x512: about +2 %,
  // docs/rendering.md, tenth round). Best effort: a failure changes nothing.
  setpriority(PRIO_PROCESS, id_t(syscall(SYS_gettid)), 10);
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !jobs_.empty() || closing_; });
    if (jobs_.empty()) return;  // closing and drained
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    lock.unlock();
    std::string e;
    const std::string path = (std::filesystem::path(dir_) / pngFrameName(job.index, count_)).string();
    const bool ok = writePng(job.image, path, &e);
    lock.lock();
    if (!ok) {
      failure_ = e + " (frames after it were not written)";
      jobs_.clear();  // nothing after a failed frame reaches the disk
    }
    spare_.push_back(std::move(job.image));
    changed_.notify_all();
    if (!ok) {
      changed_.wait(lock, [&] { return closing_; });
      return;
    }
  }
}

bool PngDirectorySink::finish(std::string* error) {
  stop();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!failure_.empty()) {
    if (error) *error = failure_;
    return false;
  }
  return true;
}

std::string PngDirectorySink::describe() const { return dir_ + "/" + pngFrameName(0, count_) + " ..."; }

}  // namespace facsrig::session
