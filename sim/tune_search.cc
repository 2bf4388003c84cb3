#include "sim/tune_search.h"

#include <cmath>
#include <exception>
#include <nlopt.hpp>

#include "sim/mujoco_model.h"

namespace hmp::sim {
namespace {

constexpr double kInitialStep = 0.25;  // of the unit box
constexpr double kStepTolerance = 1e-3;

// What NLopt calls: f, with its exception kept for the caller.
struct Call {
  const UnitObjective* f;
  std::exception_ptr error;
};

double CallObjective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  Call* call = static_cast<Call*>(data);
  try {
    return (*call->f)(x);
  } catch (...) {
    call->error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

void MinimiseNlopt(nlopt::algorithm algorithm, const std::vector<double>& x0, int budget,
                   const UnitObjective& f) {
  const unsigned n = static_cast<unsigned>(x0.size());
  nlopt::opt opt(algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_initial_step(std::vector<double>(n, kInitialStep));
  opt.set_xtol_abs(kStepTolerance);
  opt.set_maxeval(budget);
  Call call{&f, nullptr};
  opt.set_min_objective(CallObjective, &call);
  std::vector<double> x = x0;
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {  // converged as far as doubles allow: done
  } catch (const std::invalid_argument& e) {
    if (!call.error) {
      throw InputError(std::string("NLopt refused the search (") + e.what() + ")");
    }
  } catch (const std::runtime_error&) {
    if (!call.error) throw;
  }
  if (call.error) std::rethrow_exception(call.error);
}

void MinimiseGrid(size_t n, int budget, const UnitObjective& f) {
  int per_axis = 2;
  while (std::pow(per_axis + 1, static_cast<double>(n)) <= budget + 1e-9) ++per_axis;
  const std::vector<double> axis = Linspace(per_axis);
  std::vector<int> index(n, 0);
  for (int evaluated = 0; evaluated < budget; ++evaluated) {
    std::vector<double> x(n);
    for (size_t k = 0; k < n; ++k) x[k] = axis[index[k]];
    f(x);
    size_t k = n;  // next grid point: the last axis counts fastest
    while (k > 0 && ++index[k - 1] == per_axis) index[--k] = 0;
    if (k == 0) return;  // every point done
  }
}

}  // namespace

Optimizer ParseOptimizer(const std::string& name) {
  if (name == "bobyqa") return Optimizer::kBobyqa;
  if (name == "cobyla") return Optimizer::kCobyla;
  if (name == "neldermead") return Optimizer::kNelderMead;
  if (name == "grid") return Optimizer::kGrid;
  throw InputError("--optimizer " + name + ": expected bobyqa, cobyla, neldermead or grid");
}

const char* ToString(Optimizer optimizer) {
  switch (optimizer) {
    case Optimizer::kBobyqa:
      return "bobyqa";
    case Optimizer::kCobyla:
      return "cobyla";
    case Optimizer::kNelderMead:
      return "neldermead";
    case Optimizer::kGrid:
      return "grid";
  }
  return "?";
}

std::vector<double> Linspace(int points) {
  if (points <= 1) return {0.5};
  std::vector<double> v(points);
  for (int i = 0; i < points; ++i) v[i] = static_cast<double>(i) / (points - 1);
  return v;
}

void Minimise(Optimizer optimizer, const std::vector<double>& x0, int budget,
              const UnitObjective& f) {
  if (budget <= 0 || x0.empty()) return;
  switch (optimizer) {
    case Optimizer::kGrid:
      return MinimiseGrid(x0.size(), budget, f);
    case Optimizer::kBobyqa:
      if (x0.size() < 2) {
        throw InputError(
            "--optimizer bobyqa needs at least 2 --params (its quadratic model); "
            "use neldermead, cobyla or grid for one");
      }
      return MinimiseNlopt(nlopt::LN_BOBYQA, x0, budget, f);
    case Optimizer::kCobyla:
      return MinimiseNlopt(nlopt::LN_COBYLA, x0, budget, f);
    case Optimizer::kNelderMead:
      return MinimiseNlopt(nlopt::LN_NELDERMEAD, x0, budget, f);
  }
}

}  // namespace hmp::sim
