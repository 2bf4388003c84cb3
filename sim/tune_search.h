#pragma once
// The search strategies of `hmp tune` (sim/controller_tuner.h) over the unit box [0, 1]^n (each
// tuned parameter scaled from its [lo, hi]): NLopt's derivative-free local optimisers and a grid.
//
//   bobyqa      NLopt LN_BOBYQA: quadratic trust-region models from 2n+1 points (n >= 2)
//   cobyla      NLopt LN_COBYLA: linear approximations in a trust region
//   neldermead  NLopt LN_NELDERMEAD: the simplex method
//   grid        every point of a regular grid, budget^(1/n) (at least 2) values per axis,
//               in lexicographic order, cut at the budget
// The NLopt optimisers start at x0 with a step of a quarter of the box and stop after `budget`
// evaluations or when a step shrinks below 1e-3 of the box (BOBYQA moves a start coordinate that
// lies within that first step of a bound onto bound + step: its first point may not be x0). All
// are deterministic: the same objective values give the same sequence of points, which is what
// lets `--resume` replay a run.

#include <functional>
#include <string>
#include <vector>

namespace hmp::sim {

enum class Optimizer { kBobyqa, kCobyla, kNelderMead, kGrid };

// "bobyqa", "cobyla", "neldermead" or "grid"; throws InputError listing them otherwise.
Optimizer ParseOptimizer(const std::string& name);
const char* ToString(Optimizer optimizer);

using UnitObjective = std::function<double(const std::vector<double>& x)>;

// Minimises `f` over [0, 1]^n from `x0` with at most `budget` calls. An exception thrown by `f`
// ends the search and is rethrown (NLopt would swallow its message). Throws InputError for an
// optimiser that cannot take n parameters (bobyqa needs two or more).
void Minimise(Optimizer optimizer, const std::vector<double>& x0, int budget,
              const UnitObjective& f);

// `points` values from 0 to 1 (one value: 0.5).
std::vector<double> Linspace(int points);

}  // namespace hmp::sim
