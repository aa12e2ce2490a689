#pragma once
// Disc positions kept through the loading phase, so that a crack map drawn after the run (its moments, the first
// crack or the peak, are known only then) shows the discs where they were at its moment rather than at the end.
// A frame is taken at every `stride`-th record point, and the latest point is kept as well; when there are more
// than `cap` frames, every other one is dropped and the stride doubles, so the frames cover the whole phase evenly,
// at most 2/cap of its record points apart: every point has one within 1/cap of the phase (256 frames: 0.4 %;
// memory 8 bytes a disc a frame, 27 MB at 13,000 discs). Positions are stored as float (a 0.1 µm step on a 60 mm
// specimen), enough for a picture.
#include <cmath>
#include <cstddef>
#include <vector>

#include "framework/particles.hpp"

namespace rockdem {

class PositionFrames {
 public:
  static constexpr size_t cap = 256;
  struct Frame {
    size_t point;  // the record point (the curve's index) it was taken at
    std::vector<float> xy;
  };

  void add(size_t point, const Particles& p) {
    latest_.point = point;
    latest_.xy.resize(2 * p.size());
    for (size_t i = 0; i < p.size(); ++i) latest_.xy[2 * i] = float(p.pos[i].x()), latest_.xy[2 * i + 1] = float(p.pos[i].y());
    if (point % stride_ != 0) return;
    frames_.push_back(latest_);
    if (frames_.size() <= cap) return;
    stride_ *= 2;
    std::vector<Frame> kept;
    for (Frame& g : frames_)
      if (g.point % stride_ == 0) kept.push_back(std::move(g));
    frames_ = std::move(kept);
  }

  // The frame nearest the record point, or null when there is none (or its disc count is not the scene's).
  const Frame* nearest(size_t point, size_t discs) const {
    const Frame* best = nullptr;
    auto consider = [&](const Frame& f) {
      if (f.xy.size() == 2 * discs && (!best || distance(f.point, point) < distance(best->point, point))) best = &f;
    };
    for (const Frame& f : frames_) consider(f);
    if (!latest_.xy.empty()) consider(latest_);
    return best;
  }

  size_t size() const { return frames_.size() + (latest_.xy.empty() || (!frames_.empty() && frames_.back().point == latest_.point) ? 0 : 1); }

 private:
  static size_t distance(size_t a, size_t b) { return a > b ? a - b : b - a; }
  std::vector<Frame> frames_;
  Frame latest_{0, {}};
  size_t stride_ = 1;
};

}  // namespace rockdem
