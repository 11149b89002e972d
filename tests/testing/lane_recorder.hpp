// lane_recorder.hpp: what the ensemble tests share: the paper's parameters at a coil angle (σ from
// its fit to model 2) and a swept-lane source that records every trajectory's strobe points and
// extrema for a fixed list of starts, each run for a fixed number of periods, and its counterpart
// for constant currents (ChunkRecorder).
//
//   test::Recorder r(starts, 2);  RunSweptLanes(k, &r, options);  use(r.strobe_[i], r.maxima_[i]);
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "core/ensemble/kernel.hpp"
#include "core/model/parameters.hpp"
#include "fits/sigma_fit.hpp"

namespace magpend::test {

inline PendulumParameters Params(double alpha) {
  PendulumParameters p = PaperParameters();
  p.alpha_rad = alpha;
  p.sigma_nm_per_a = FitSigmaToModel2(p, {}).sigma_nm_per_a;
  return p;
}

// The fixed list of starts both recorders hand out, and which start each lane holds.
template <class Start>
class LaneStarts {
 public:
  explicit LaneStarts(std::vector<Start> starts) : starts_(std::move(starts)) {}
  // The next start into `lane`, or false when none is left.
  bool Next(int lane, Start* start) {
    if (next_ >= starts_.size()) return false;
    if (lane_item_.size() <= std::size_t(lane)) lane_item_.resize(std::size_t(lane) + 1);
    lane_item_[std::size_t(lane)] = next_;
    *start = starts_[next_++];
    return true;
  }
  // The index in starts_ of the trajectory `lane` holds.
  [[nodiscard]] std::size_t Item(int lane) const { return lane_item_[std::size_t(lane)]; }
  std::vector<Start> starts_;

 private:
  std::size_t next_ = 0;
  std::vector<std::size_t> lane_item_;
};

class Recorder final : public SweptLaneSource, public LaneStarts<SweptLaneStart> {
 public:
  Recorder(std::vector<SweptLaneStart> starts, int periods)
      : LaneStarts(std::move(starts)),
        periods_(periods),
        strobe_(starts_.size()),
        maxima_(starts_.size()),
        minima_(starts_.size()) {}
  bool Load(int lane, SweptLaneStart* start) override { return Next(lane, start); }
  void OnExtremum(int lane, double theta, bool maximum) override {
    (maximum ? maxima_ : minima_)[Item(lane)].push_back(theta);
  }
  bool AfterPeriod(int lane, double theta, double velocity, double, double) override {
    auto& s = strobe_[Item(lane)];
    s.push_back({theta, velocity});
    return static_cast<int>(s.size()) == periods_;
  }
  int periods_;
  std::vector<std::vector<std::array<double, 2>>> strobe_;
  std::vector<std::vector<double>> maxima_, minima_;
};

// The same for RunLanes' sources (constant currents): every trajectory's state after each chunk.
class ChunkRecorder final : public LaneSource, public LaneStarts<LaneStart> {
 public:
  ChunkRecorder(std::vector<LaneStart> starts, int chunks)
      : LaneStarts(std::move(starts)), chunks_(chunks), states_(starts_.size()) {}
  bool Load(int lane, LaneStart* start) override { return Next(lane, start); }
  bool AfterChunk(int lane, double theta, double velocity, double, double) override {
    auto& s = states_[Item(lane)];
    s.push_back({theta, velocity});
    return static_cast<int>(s.size()) == chunks_;
  }
  int chunks_;
  std::vector<std::vector<std::array<double, 2>>> states_;
};

}  // namespace magpend::test
