#include "render/png_writer_pool.h"

#include <algorithm>
#include <chrono>
#include <exception>

namespace auvsim {

PngWriterPool::PngWriterPool(int workers, size_t max_queued) : max_queued_(max_queued) {
  for (int i = 0; i < std::max(1, workers); ++i) workers_.emplace_back([this] { Run(); });
}

PngWriterPool::~PngWriterPool() { Finish(); }

void PngWriterPool::Submit(Image image, std::filesystem::path file) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < max_queued_; });
  queue_.emplace_back(std::move(image), std::move(file));
  changed_.notify_all();
}

std::string PngWriterPool::Finish() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    changed_.notify_all();
  }
  for (std::thread& worker : workers_) {
    if (worker.joinable()) worker.join();
  }
  return error_;
}

void PngWriterPool::Run() {
  for (;;) {
    std::pair<Image, std::filesystem::path> job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      changed_.notify_all();
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      WritePng(job.first, job.second);
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      if (error_.empty()) error_ = e.what();
    }
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
    std::lock_guard lock(mutex_);
    seconds_writing_ += spent.count();
  }
}

}  // namespace auvsim
