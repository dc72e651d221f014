#pragma once

// A progress bar for long work: drawn on stderr when stderr is a terminal, silent otherwise (logs
// and CI stay clean). Thread-safe: workers may Advance concurrently.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace rpd::core {

class Progress {
 public:
  /// `total` units of work labelled `label`. `enabled` overrides the terminal detection.
  Progress(std::int64_t total, std::string label);
  Progress(std::int64_t total, std::string label, bool enabled, std::FILE* out);
  ~Progress();

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Marks `n` more units done; redraws at most every 100 ms.
  void Advance(std::int64_t n = 1);
  /// Draws the final state and ends the line (also done by the destructor).
  void Finish();

  /// Whether `out` is a terminal (where a bar is drawn by default).
  static bool IsTerminal(std::FILE* out);

  std::int64_t done() const { return done_.load(); }
  bool enabled() const { return enabled_; }

  /// The bar's text for `done` of `total` after `seconds`: "label [#####     ] 5/10 50% 1.2s".
  static std::string Render(const std::string& label, std::int64_t done, std::int64_t total,
                            double seconds, int width = 30);

 private:
  void Draw(bool final_line);

  std::int64_t total_;
  std::string label_;
  bool enabled_;
  std::FILE* out_;
  std::atomic<std::int64_t> done_{0};
  std::mutex mutex_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace rpd::core
