#include "tendril/time_function.hpp"

#include <algorithm>
#include <cmath>

#include "tendril/error.hpp"
#include "tendril/format.hpp"

namespace tendril {
namespace {

class Constant final : public TimeFunction {
 public:
  explicit Constant(double v) : v_(v) {}
  double value(double) const override { return v_; }
  double derivative(double) const override { return 0.0; }
  std::string describe() const override { return "constant " + format_number(v_, 10); }

 private:
  double v_;
};

class Linear final : public TimeFunction {
 public:
  Linear(double v0, double slope, double t0) : v0_(v0), k_(slope), t0_(t0) {}
  double value(double t) const override { return v0_ + k_ * (t - t0_); }
  double derivative(double) const override { return k_; }
  std::string describe() const override {
    return "linear " + format_number(v0_, 10) + " + " + format_number(k_, 10) + " (t - " + format_number(t0_, 10) + ")";
  }

 private:
  double v0_, k_, t0_;
};

class Exponential final : public TimeFunction {
 public:
  Exponential(double a, double rate, double t0, double offset) : a_(a), r_(rate), t0_(t0), c_(offset) {}
  double value(double t) const override { return c_ + a_ * std::exp(r_ * (t - t0_)); }
  double derivative(double t) const override { return r_ * a_ * std::exp(r_ * (t - t0_)); }
  std::string describe() const override {
    return "exponential " + (c_ != 0 ? format_number(c_, 10) + " + " : std::string()) + format_number(a_, 10) + " exp(" +
           format_number(r_, 10) + " (t - " + format_number(t0_, 10) + "))";
  }

 private:
  double a_, r_, t0_, c_;
};

// Piecewise linear through sorted points, constant beyond the ends. A ramp is a 2-point table.
class Table final : public TimeFunction {
 public:
  explicit Table(std::vector<std::pair<double, double>> p) : p_(std::move(p)) {}
  double value(double t) const override {
    if (t <= p_.front().first) return p_.front().second;
    if (t >= p_.back().first) return p_.back().second;
    const auto k = segment(t);
    const double w = (t - p_[k].first) / (p_[k + 1].first - p_[k].first);
    return (1 - w) * p_[k].second + w * p_[k + 1].second;
  }
  double derivative(double t) const override {
    if (t < p_.front().first || t >= p_.back().first || p_.size() < 2) return 0.0;
    const auto k = segment(t);
    return (p_[k + 1].second - p_[k].second) / (p_[k + 1].first - p_[k].first);
  }
  std::string describe() const override { return "table of " + std::to_string(p_.size()) + " points"; }

 private:
  std::size_t segment(double t) const {
    auto it = std::upper_bound(p_.begin(), p_.end(), t, [](double x, const auto& e) { return x < e.first; });
    return std::size_t(it - p_.begin()) - 1;
  }
  std::vector<std::pair<double, double>> p_;
};

}  // namespace

TimeFunctionPtr make_constant(double value) { return std::make_shared<Constant>(value); }
TimeFunctionPtr make_linear(double v0, double slope, double t0) { return std::make_shared<Linear>(v0, slope, t0); }
TimeFunctionPtr make_ramp(double t0, double t1, double v0, double v1) {
  if (!(t1 > t0)) throw Error("ramp: t1 must be greater than t0");
  return std::make_shared<Table>(std::vector<std::pair<double, double>>{{t0, v0}, {t1, v1}});
}
TimeFunctionPtr make_exponential(double a, double rate, double t0) { return std::make_shared<Exponential>(a, rate, t0, 0.0); }
TimeFunctionPtr make_exponential(double a, double rate, double t0, double offset) {
  return std::make_shared<Exponential>(a, rate, t0, offset);
}
TimeFunctionPtr make_table(std::vector<std::pair<double, double>> points) {
  if (points.empty()) throw Error("table: needs at least one point");
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!(points[i].first > points[i - 1].first)) throw Error("table: times must increase strictly");
  return std::make_shared<Table>(std::move(points));
}

}  // namespace tendril
