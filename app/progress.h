#pragma once
// Run progress for people: a one-line bar on a terminal (sim time, real-time factor, ETA),
// plain log lines every 10 % of the duration otherwise, nothing with --quiet.

#include <chrono>
#include <cstdio>
#include <string>

namespace auvsim {

enum class ProgressMode { kAuto, kQuiet };

class ProgressReporter {
 public:
  ProgressReporter(ProgressMode mode, double duration, std::FILE* out = stdout);
  void Update(double sim_time);
  void Finish(double sim_time);

 private:
  void Print(double sim_time, bool final);

  bool enabled_;
  bool terminal_;
  double duration_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  int last_decile_ = -1;
  double last_printed_ = -1.0;
};

}  // namespace auvsim
