#pragma once
// The one checker of numbers where they enter hmp (CLI options, path JSON, YAML configs and
// starts): a NaN, an infinity or a value outside its accepted range is refused with a message
// that names the input and the range, before anything is computed with it (a NaN or a huge
// double converted to a lattice cell is undefined behaviour). Callers turn the exception into
// their own error type (sim::InputError -> exit 2, PathFormatError, a config's runtime_error).

#include <stdexcept>
#include <string>

namespace hmp {

// Thrown by the checks below; what() is "<what> = <value>: must be ..." and names the range.
class NumberRangeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The accepted range as text: "a finite number in [lo, hi] unit" (unit may be empty).
std::string RangeText(double lo, double hi, const std::string& unit = "");

// Returns `value` if it is finite and in [lo, hi]; else throws NumberRangeError naming `what`.
double CheckRange(double value, double lo, double hi, const std::string& what,
                  const std::string& unit = "");

// Parses `text` as one number (all of it) and checks it as CheckRange does; throws
// NumberRangeError naming `what` for text that is not a number.
double ParseChecked(const std::string& text, double lo, double hi, const std::string& what,
                    const std::string& unit = "");

// Controller configuration numbers (YAML): finite, |value| <= 1e6, and >= 0 for every key that
// names a duration, gain, tolerance, limit or count: a key ending in _time, _timeout, _kp, _kd,
// _ki, _gain, _tolerance, _retries, _factor, _margin, _speed, _fraction, _waypoints, _damping,
// _distance, _step, _height, _width, _kp (every servo gain), or starting with max_ / min_. Throws NumberRangeError naming `key`.
double CheckConfigNumber(const std::string& key, double value);
// Whether CheckConfigNumber requires `key`'s value to be >= 0.
bool ConfigKeyIsNonNegative(const std::string& key);

}  // namespace hmp
