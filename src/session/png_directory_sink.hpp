// The PNG directory sink, pipelined: write() copies the frame into a short
// queue and returns, so the next frame renders while an encoder thread
// encodes (image/png_encoder) and writes this one. Frames are written in order by
// one thread; the first failed file stops the sequence: its error (naming
// the file) is returned by the next write() or finish(), and no later frame
// is written.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "session/frame_sink.hpp"

namespace facsrig::session {

class PngDirectorySink : public FrameSink {
 public:
  // At most `queued` frames wait for the encoder (memory stays bounded).
  PngDirectorySink(std::string dir, std::uint64_t frameCount, std::size_t queued = 3);
  ~PngDirectorySink() override;
  PngDirectorySink(const PngDirectorySink&) = delete;
  PngDirectorySink& operator=(const PngDirectorySink&) = delete;

  bool write(const image::Image& frame, std::string* error) override;
  bool finish(std::string* error) override;
  std::string describe() const override;

 private:
  struct Job {
    std::uint64_t index = 0;
    image::Image image;
  };
  void encodeLoop();
  void stop();

  const std::string dir_;
  const std::uint64_t count_;
  const std::size_t queued_;
  std::uint64_t next_ = 0;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  std::vector<image::Image> spare_;  // recycled pixel buffers
  bool closing_ = false;
  std::string failure_;  // the first failed file's error
  std::thread encoder_;
};

}  // namespace facsrig::session
