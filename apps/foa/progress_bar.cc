#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace {

// Runs shorter than this show no bar at all.
constexpr double kQuietSeconds = 2.0;
constexpr int kBarWidth = 30;

}  // namespace

ProgressBar::ProgressBar(std::string label, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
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
  // The work before the first call (a resumed campaign's) took no time here.
  if (first_done_ < 0) first_done_ = unit_.empty() ? 0 : std::max(0LL, done - 1);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < kQuietSeconds && !drawn_) return;
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const int filled = static_cast<int>(fraction * kBarWidth);
  const double rate = static_cast<double>(done - first_done_) / std::max(elapsed, 1e-9);
  const double remaining = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kBarWidth, '.');
  char speed[64] = "";
  if (!unit_.empty()) std::snprintf(speed, sizeof speed, "  %.3g %s/s", rate, unit_.c_str());
  std::fprintf(stderr, "\r%s [%s] %lld/%lld%s  %.0f s left ", label_.c_str(), bar.c_str(), done,
               total, speed, remaining);
  std::fflush(stderr);
  drawn_ = true;
}
