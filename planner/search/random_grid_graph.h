#pragma once

// A random 8-connected 2D grid with obstacles: the fixture on which the searches are tested and
// benchmarked without any robot model. Cells are split into vertical bands, one representation
// per band, so multi-representation searches (MR-MHA*) can be exercised on it.

#include <random>
#include <vector>

#include "planner/search/graph.h"

namespace hmp::planner {

struct RandomGridOptions {
  int width = 64;
  int height = 64;
  double obstacle_density = 0.25;  // probability that a cell is blocked
  int num_representations = 1;     // vertical bands of equal width
};

class RandomGridGraph final : public Graph {
 public:
  // Every cell is a state, id = y * width + x. Obstacles drawn from `rng`.
  RandomGridGraph(const RandomGridOptions& options, std::mt19937* rng);

  int width() const { return options_.width; }
  int height() const { return options_.height; }
  StateId Id(int x, int y) const { return y * options_.width + x; }
  int X(StateId id) const { return id % options_.width; }
  int Y(StateId id) const { return id / options_.width; }
  bool Free(int x, int y) const {
    return x >= 0 && y >= 0 && x < options_.width && y < options_.height && free_[Id(x, y)] != 0;
  }
  void SetFree(int x, int y, bool free) { free_[Id(x, y)] = free ? 1 : 0; }

  // A uniformly drawn free cell.
  StateId RandomFreeCell(std::mt19937* rng) const;
  // Goal: the free cells within Chebyshev distance `radius` of (x, y).
  void SetGoal(int x, int y, int radius);

  // Euclidean distance to the goal region, consistent and admissible for this graph.
  double EuclideanToGoal(StateId id) const;

  // Cost of `path` if it is a non-empty chain of this graph's edges, else NaN. For tests.
  double PathCost(const std::vector<StateId>& path) const;

  int NumRepresentations() const override { return options_.num_representations; }
  RepresentationId Representation(StateId id) const override {
    return X(id) * options_.num_representations / options_.width;
  }
  // 8 neighbours, costs 1 and sqrt(2), no cutting of blocked corners; action = direction 0..7.
  void GetSuccessors(StateId id, std::vector<Successor>* successors) override;
  bool IsGoal(StateId id) const override;

 private:
  RandomGridOptions options_;
  std::vector<char> free_;
  int goal_x_ = 0;
  int goal_y_ = 0;
  int goal_radius_ = 0;
};

}  // namespace hmp::planner
