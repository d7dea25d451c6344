// Time functions (core/src/time_function.cpp): values and derivatives against their closed
// forms, derivatives also against central finite differences, table ends, bad tables.
#include <gtest/gtest.h>

#include <cmath>

#include "tendril/error.hpp"
#include "tendril/time_function.hpp"

using namespace tendril;

namespace {

// Central difference with step h; its error is h^2/6 f''' (smooth pieces only).
double central_difference(const TimeFunction& f, double t, double h) { return (f.value(t + h) - f.value(t - h)) / (2 * h); }

void expect_derivative_matches_fd(const TimeFunction& f, double t, double scale) {
  const double h = 1e-5 * scale;
  EXPECT_NEAR(f.derivative(t), central_difference(f, t, h), 1e-7 * std::max(1.0, std::fabs(f.derivative(t))))
      << f.describe() << " at t = " << t;
}

}  // namespace

TEST(TimeFunction, Constant) {
  const auto f = make_constant(2.5);
  for (double t : {-10.0, 0.0, 3.0, 1e9}) {
    EXPECT_EQ(f->value(t), 2.5);
    EXPECT_EQ(f->derivative(t), 0.0);
  }
}

TEST(TimeFunction, Linear) {
  const auto f = make_linear(1.5, -0.25, 2.0);  // 1.5 - 0.25 (t - 2)
  for (double t : {-1.0, 0.0, 2.0, 7.5}) {
    EXPECT_DOUBLE_EQ(f->value(t), 1.5 - 0.25 * (t - 2.0));
    EXPECT_EQ(f->derivative(t), -0.25);
    expect_derivative_matches_fd(*f, t, 1.0);
  }
  EXPECT_DOUBLE_EQ(make_linear(0.0, 3.0)->value(2.0), 6.0);  // t0 defaults to 0
}

TEST(TimeFunction, RampIsLinearBetweenAndConstantOutside) {
  const auto f = make_ramp(1.0, 3.0, 2.0, 6.0);  // slope 2 on [1, 3]
  EXPECT_EQ(f->value(-5.0), 2.0);
  EXPECT_EQ(f->value(1.0), 2.0);
  EXPECT_DOUBLE_EQ(f->value(1.5), 3.0);
  EXPECT_DOUBLE_EQ(f->value(2.0), 4.0);
  EXPECT_EQ(f->value(3.0), 6.0);
  EXPECT_EQ(f->value(100.0), 6.0);
  EXPECT_EQ(f->derivative(0.5), 0.0);
  EXPECT_DOUBLE_EQ(f->derivative(2.0), 2.0);
  EXPECT_EQ(f->derivative(3.5), 0.0);
  for (double t : {0.0, 1.7, 2.9, 4.0}) expect_derivative_matches_fd(*f, t, 1.0);
}

TEST(TimeFunction, RampNeedsIncreasingTimes) {
  EXPECT_THROW(make_ramp(1.0, 1.0, 0.0, 1.0), Error);
  EXPECT_THROW(make_ramp(2.0, 1.0, 0.0, 1.0), Error);
}

TEST(TimeFunction, Exponential) {
  const auto f = make_exponential(0.5, 0.3, 1.0);  // 0.5 exp(0.3 (t - 1))
  for (double t : {-2.0, 0.0, 1.0, 4.0, 20.0}) {
    const double v = 0.5 * std::exp(0.3 * (t - 1.0));
    EXPECT_NEAR(f->value(t), v, 1e-15 * v);
    EXPECT_NEAR(f->derivative(t), 0.3 * v, 1e-15 * v);
    expect_derivative_matches_fd(*f, t, 1.0);
  }
  EXPECT_EQ(make_exponential(2.0, -1.0)->value(0.0), 2.0);
}

TEST(TimeFunction, ExponentialWithAnOffset) {
  // A cavity whose radius less r shrinks exponentially: R/R0 = 1/sigma + (1 - 1/sigma) exp(-t).
  const double sigma = 20, c = 1 / sigma, a = 1 - 1 / sigma;
  const auto f = make_exponential(a, -1.0, 0.0, c);
  for (double t : {0.0, 0.5, 1.0986, 3.0}) {
    const double v = c + a * std::exp(-t);
    EXPECT_NEAR(f->value(t), v, 1e-15 * v);
    EXPECT_NEAR(f->derivative(t), -a * std::exp(-t), 1e-15);
    expect_derivative_matches_fd(*f, t, 1.0);
  }
  EXPECT_EQ(f->value(0.0), 1.0);
  EXPECT_NE(f->describe().find("0.05 + "), std::string::npos) << f->describe();
}

TEST(TimeFunction, TableInterpolatesPiecewiseLinearly) {
  const auto f = make_table({{0.0, 1.0}, {1.0, 3.0}, {3.0, 2.0}, {4.0, 2.0}});
  EXPECT_EQ(f->value(0.0), 1.0);
  EXPECT_DOUBLE_EQ(f->value(0.25), 1.5);
  EXPECT_DOUBLE_EQ(f->value(1.0), 3.0);
  EXPECT_DOUBLE_EQ(f->value(2.0), 2.5);
  EXPECT_DOUBLE_EQ(f->value(3.5), 2.0);
  EXPECT_DOUBLE_EQ(f->derivative(0.5), 2.0);
  EXPECT_DOUBLE_EQ(f->derivative(2.0), -0.5);
  EXPECT_EQ(f->derivative(3.5), 0.0);
  for (double t : {0.3, 0.9, 1.4, 2.6, 3.2}) expect_derivative_matches_fd(*f, t, 1.0);
}

TEST(TimeFunction, TableIsConstantBeyondItsEnds) {
  const auto f = make_table({{1.0, -2.0}, {2.0, 4.0}});
  for (double t : {-1e6, 0.0, 0.999}) {
    EXPECT_EQ(f->value(t), -2.0);
    EXPECT_EQ(f->derivative(t), 0.0);
  }
  for (double t : {2.0, 2.001, 1e6}) {
    EXPECT_EQ(f->value(t), 4.0);
    EXPECT_EQ(f->derivative(t), 0.0);
  }
  // A single point is a constant.
  const auto one = make_table({{5.0, 7.0}});
  EXPECT_EQ(one->value(0.0), 7.0);
  EXPECT_EQ(one->value(9.0), 7.0);
  EXPECT_EQ(one->derivative(5.0), 0.0);
}

TEST(TimeFunction, TableRejectsTimesThatDoNotIncrease) {
  EXPECT_THROW(make_table({}), Error);
  EXPECT_THROW(make_table({{0.0, 1.0}, {0.0, 2.0}}), Error);
  EXPECT_THROW(make_table({{0.0, 1.0}, {2.0, 2.0}, {1.0, 0.0}}), Error);
}

TEST(TimeFunction, DescribeNamesTheKind) {
  EXPECT_NE(make_constant(1)->describe().find("constant"), std::string::npos);
  EXPECT_NE(make_linear(0, 1)->describe().find("linear"), std::string::npos);
  EXPECT_NE(make_exponential(1, 1)->describe().find("exp"), std::string::npos);
  EXPECT_NE(make_table({{0, 0}, {1, 1}})->describe().find("table"), std::string::npos);
}
