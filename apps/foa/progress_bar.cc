#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace {

// Runs shorter than this show no bar at all.
constexpr double kQuietSeconds = 2.0;
constexpr int kBarWidth = 30;

}  // namespace

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)),
      enabled_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputc('\n', stderr);
}

foa::simulation::ProgressCallback ProgressBar::Callback() {
  return [this](long long done, long long total) { Draw(done, total); };
}

void ProgressBar::Draw(long long done, long long total) {
  if (!enabled_ || total <= 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < kQuietSeconds && !drawn_) return;
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const int filled = static_cast<int>(fraction * kBarWidth);
  const double remaining = done > 0 ? elapsed * (1.0 / fraction - 1.0) : 0.0;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kBarWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %lld/%lld  %.0f s left ", label_.c_str(), bar.c_str(), done,
               total, remaining);
  std::fflush(stderr);
  drawn_ = true;
}
