#include "framework/core/progress.h"

#include <unistd.h>

#include <algorithm>

#include <fmt/format.h>

namespace rpd::core {

bool Progress::IsTerminal(std::FILE* out) { return isatty(fileno(out)) != 0; }

Progress::Progress(std::int64_t total, std::string label)
    : Progress(total, std::move(label), IsTerminal(stderr), stderr) {}

Progress::Progress(std::int64_t total, std::string label, bool enabled, std::FILE* out)
    : total_(std::max<std::int64_t>(total, 0)),
      label_(std::move(label)),
      enabled_(enabled),
      out_(out),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

Progress::~Progress() { Finish(); }

std::string Progress::Render(const std::string& label, std::int64_t done, std::int64_t total,
                             double seconds, int width) {
  const double fraction =
      total > 0 ? std::clamp(static_cast<double>(done) / static_cast<double>(total), 0.0, 1.0)
                : 1.0;
  const int filled = static_cast<int>(fraction * width);
  return fmt::format("{} [{}{}] {}/{} {:.0f}% {:.1f}s", label, std::string(filled, '#'),
                     std::string(width - filled, ' '), done, total, 100.0 * fraction, seconds);
}

void Progress::Advance(std::int64_t n) {
  done_ += n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (now - last_draw_ < std::chrono::milliseconds(100) && done_.load() < total_) return;
  last_draw_ = now;
  Draw(false);
}

void Progress::Finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  Draw(true);
}

void Progress::Draw(bool final_line) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string line = Render(label_, done_.load(), total_, seconds);
  std::fprintf(out_, "\r%s%s", line.c_str(), final_line ? "\n" : "");
  std::fflush(out_);
}

}  // namespace rpd::core
