#include "planner/path/number_check.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace hmp {
namespace {

std::string Number(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

bool EndsWith(const std::string& s, const char* suffix) {
  const std::string t(suffix);
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

}  // namespace

std::string RangeText(double lo, double hi, const std::string& unit) {
  return "a finite number in [" + Number(lo) + ", " + Number(hi) + "]" +
         (unit.empty() ? "" : " " + unit);
}

double CheckRange(double value, double lo, double hi, const std::string& what,
                  const std::string& unit) {
  // Written so that a NaN fails: every comparison with it is false.
  if (!(std::isfinite(value) && value >= lo && value <= hi)) {
    throw NumberRangeError(what + " = " + Number(value) + ": must be " + RangeText(lo, hi, unit));
  }
  return value;
}

double ParseChecked(const std::string& text, double lo, double hi, const std::string& what,
                    const std::string& unit) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0') {
    throw NumberRangeError(what + " = '" + text + "': not a number; must be " +
                           RangeText(lo, hi, unit));
  }
  return CheckRange(value, lo, hi, what, unit);
}

bool ConfigKeyIsNonNegative(const std::string& key) {
  if (key.rfind("max_", 0) == 0 || key.rfind("min_", 0) == 0) return true;
  for (const char* suffix :
       {"_time", "_timeout", "_kp", "_kd", "_ki", "_gain", "_tolerance", "_retries", "_factor",
        "_margin", "_speed", "_fraction", "_waypoints", "_damping", "_distance", "_step",
        "_height", "_width"}) {
    if (EndsWith(key, suffix)) return true;
  }
  return false;
}

double CheckConfigNumber(const std::string& key, double value) {
  constexpr double kMagnitude = 1e6;
  return CheckRange(value, ConfigKeyIsNonNegative(key) ? 0.0 : -kMagnitude, kMagnitude, key);
}

}  // namespace hmp
