#pragma once
// Scalar functions of time for anything that changes in time: loads, growth l(t), shrinking s(t),
// prescribed displacements. Scene syntax (docs/scene-format.md):
//   2.5                                          constant
//   {type: constant, value: 2.5}
//   {type: linear, value0: 0, slope: 1, t0: 0}   value0 + slope (t - t0)   (ramp)
//   {type: ramp, t0: 0, t1: 1, value0: 0, value1: 1}  linear between, constant outside
//   {type: exponential, amplitude: 1, rate: 0.1, t0: 0}  amplitude exp(rate (t - t0))
//   {type: table, points: [[t, v], ...]}        piecewise linear, constant beyond the ends
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace tendril {

class TimeFunction {
 public:
  virtual ~TimeFunction() = default;
  virtual double value(double t) const = 0;
  virtual double derivative(double t) const = 0;
  virtual std::string describe() const = 0;
};

using TimeFunctionPtr = std::shared_ptr<const TimeFunction>;

TimeFunctionPtr make_constant(double value);
TimeFunctionPtr make_linear(double value0, double slope, double t0 = 0.0);
TimeFunctionPtr make_ramp(double t0, double t1, double value0, double value1);
TimeFunctionPtr make_exponential(double amplitude, double rate, double t0 = 0.0);
// offset + amplitude exp(rate (t - t0)): e.g. a cavity whose radius less r shrinks exponentially.
TimeFunctionPtr make_exponential(double amplitude, double rate, double t0, double offset);
TimeFunctionPtr make_table(std::vector<std::pair<double, double>> points);

}  // namespace tendril
