#include "planner/fullbody/tunnel.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace hmp::planner {

Tunnel::Tunnel(std::vector<Eigen::Vector2d> points, double radius)
    : points_(std::move(points)), radius_(radius) {
  if (points_.empty()) throw std::invalid_argument("a tunnel needs at least one path point");
  if (!(radius_ >= 0.0)) throw std::invalid_argument("a tunnel's radius must be >= 0");
}

double Tunnel::Distance(const Eigen::Vector2d& p) const {
  double best = (p - points_.front()).norm();
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const Eigen::Vector2d a = points_[i - 1], ab = points_[i] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

}  // namespace hmp::planner
