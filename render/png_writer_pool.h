#pragma once
// Writes PNG frames on worker threads so PNG compression overlaps GL drawing. Bounded queue:
// Submit blocks when the workers fall behind, keeping memory flat.

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "render/image.h"

namespace auvsim {

class PngWriterPool {
 public:
  // One worker per hardware thread: PNG deflate (about a third of a frame's drawing time on
  // render_bench's scene) runs beside the drawing, whose thread waits on llvmpipe's own
  // threads most of the time.
  explicit PngWriterPool(int workers = DefaultWorkers(), size_t max_queued = 8);
  ~PngWriterPool();  // finishes the queue
  PngWriterPool(const PngWriterPool&) = delete;
  PngWriterPool& operator=(const PngWriterPool&) = delete;

  void Submit(Image image, std::filesystem::path file);
  // Waits for the queue to drain; returns the first write error (empty if none).
  std::string Finish();
  static int DefaultWorkers() {
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  }
  // Summed over workers (CPU-side cost, not wall time).
  double seconds_writing() const { return seconds_writing_; }

 private:
  void Run();

  const size_t max_queued_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<Image, std::filesystem::path>> queue_;
  bool stopping_ = false;
  std::string error_;
  double seconds_writing_ = 0.0;
  std::vector<std::thread> workers_;
};

}  // namespace auvsim
