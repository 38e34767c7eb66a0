#include "app/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace auvsim {

ProgressReporter::ProgressReporter(ProgressMode mode, double duration, std::FILE* out)
    : enabled_(mode != ProgressMode::kQuiet),
      terminal_(isatty(fileno(out)) != 0),
      duration_(duration),
      out_(out),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void ProgressReporter::Update(double sim_time) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (terminal_) {
    if (now - last_print_ < std::chrono::milliseconds(100)) return;
    last_print_ = now;
    Print(sim_time, false);
    return;
  }
  const int decile = static_cast<int>(std::floor(10.0 * sim_time / duration_));
  if (decile > last_decile_) {
    last_decile_ = decile;
    Print(sim_time, false);
  }
}

void ProgressReporter::Finish(double sim_time) {
  if (!enabled_ || (!terminal_ && sim_time == last_printed_)) return;
  Print(sim_time, true);
}

void ProgressReporter::Print(double sim_time, bool final) {
  last_printed_ = sim_time;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rtf = wall > 0.0 ? sim_time / wall : 0.0;
  const double fraction = std::clamp(sim_time / duration_, 0.0, 1.0);
  const double eta = rtf > 0.0 ? (duration_ - sim_time) / rtf : 0.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(filled, '=');
    bar.resize(kWidth, ' ');
    std::fprintf(out_, "\r[%s] %7.1f/%.1f s  %7.0fx real time  ETA %5.1f s", bar.c_str(), sim_time,
                 duration_, rtf, final ? 0.0 : eta);
    if (final) std::fputc('\n', out_);
  } else {
    std::fprintf(out_, "progress: %.1f/%.1f s sim, %.0fx real time\n", sim_time, duration_, rtf);
  }
  std::fflush(out_);
}

}  // namespace auvsim
