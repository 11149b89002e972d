// progress.hpp: a progress bar with rate and ETA for long sweeps, on a terminal only.
//
// It draws on stderr when stderr is a TTY and neither CI nor MAGPEND_NO_PROGRESS is set in the
// environment; otherwise it is silent (logs and CI output stay clean). Add() is thread-safe and
// redraws at most five times a second; the destructor ends the line.
//
//   Progress bar("fig06a", cells.size(), "cells");
//   bar.Add(tile.size());          // from any worker thread
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace magpend {

class Progress {
 public:
  Progress(std::string label, std::size_t total, std::string unit);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void Add(std::size_t done);
  [[nodiscard]] bool enabled() const { return enabled_; }
  // True when progress would be drawn in this process (TTY, not CI).
  static bool Wanted();

 private:
  void Draw(bool final);
  std::string label_, unit_;
  std::size_t total_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace magpend
