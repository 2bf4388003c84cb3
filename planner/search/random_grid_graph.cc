#include "planner/search/random_grid_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace hmp::planner {

namespace {
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

RandomGridGraph::RandomGridGraph(const RandomGridOptions& options, std::mt19937* rng)
    : options_(options) {
  if (options_.width < 1 || options_.height < 1 || options_.num_representations < 1 ||
      options_.num_representations > options_.width) {
    throw std::invalid_argument(
        "RandomGridGraph: need width, height >= 1 and 1 <= num_representations <= width");
  }
  std::bernoulli_distribution blocked(options_.obstacle_density);
  free_.resize(static_cast<std::size_t>(options_.width) * options_.height);
  for (char& cell : free_) cell = blocked(*rng) ? 0 : 1;
}

StateId RandomGridGraph::RandomFreeCell(std::mt19937* rng) const {
  std::uniform_int_distribution<StateId> cell(0, static_cast<StateId>(free_.size()) - 1);
  for (int attempt = 0; attempt < 1000000; ++attempt) {
    const StateId id = cell(*rng);
    if (free_[id]) return id;
  }
  throw std::runtime_error("RandomGridGraph: no free cell");
}

void RandomGridGraph::SetGoal(int x, int y, int radius) {
  goal_x_ = x;
  goal_y_ = y;
  goal_radius_ = radius;
}

double RandomGridGraph::EuclideanToGoal(StateId id) const {
  const double distance = std::hypot(X(id) - goal_x_, Y(id) - goal_y_);
  return std::max(0.0, distance - goal_radius_ * std::sqrt(2.0));
}

void RandomGridGraph::GetSuccessors(StateId id, std::vector<Successor>* successors) {
  const int x = X(id);
  const int y = Y(id);
  for (int dir = 0; dir < 8; ++dir) {
    const int nx = x + kDx[dir];
    const int ny = y + kDy[dir];
    if (!Free(nx, ny)) continue;
    const bool diagonal = kDx[dir] != 0 && kDy[dir] != 0;
    if (diagonal && (!Free(nx, y) || !Free(x, ny))) continue;
    successors->push_back(Successor{Id(nx, ny), diagonal ? std::sqrt(2.0) : 1.0, dir});
  }
}

double RandomGridGraph::PathCost(const std::vector<StateId>& path) const {
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  const StateId num_cells = static_cast<StateId>(free_.size());
  if (path.empty()) return kNaN;
  double cost = 0.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (path[k] < 0 || path[k] >= num_cells || !free_[path[k]]) return kNaN;
    if (k == 0) continue;
    const int x = X(path[k - 1]);
    const int y = Y(path[k - 1]);
    const int dx = X(path[k]) - x;
    const int dy = Y(path[k]) - y;
    if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return kNaN;
    const bool diagonal = dx != 0 && dy != 0;
    if (diagonal && (!Free(x + dx, y) || !Free(x, y + dy))) return kNaN;
    cost += diagonal ? std::sqrt(2.0) : 1.0;
  }
  return cost;
}

bool RandomGridGraph::IsGoal(StateId id) const {
  return free_[id] && std::abs(X(id) - goal_x_) <= goal_radius_ &&
         std::abs(Y(id) - goal_y_) <= goal_radius_;
}

}  // namespace hmp::planner
