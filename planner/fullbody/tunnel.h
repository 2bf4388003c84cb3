#pragma once
// The tunnel of tracking (paper, Section "Planning with Adaptive Dimensionality"): the
// high-dimensional search may only visit states whose low-dimensional projection lies within
// radius w of the low-dimensional path it tracks. Here that path is the polyline through the
// phase-1 states' reference points (the feet midpoint, the crawl COM), and a state's projection
// is its COM on the ground, so the tunnel is a 2D corridor of half-width w around it.

#include <Eigen/Core>
#include <vector>

namespace hmp::planner {

class Tunnel {
 public:
  // `points`: the phase-1 reference points in path order (at least one); `radius`: w (m).
  Tunnel(std::vector<Eigen::Vector2d> points, double radius);

  // Distance (m) from p to the polyline.
  double Distance(const Eigen::Vector2d& p) const;
  bool Contains(const Eigen::Vector2d& p) const { return Distance(p) <= radius_; }
  double radius() const { return radius_; }

 private:
  std::vector<Eigen::Vector2d> points_;
  double radius_;
};

}  // namespace hmp::planner
