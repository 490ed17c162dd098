#include "coupling/Waveform.hpp"

#include <gtest/gtest.h>

#include <cmath>

using tether::coupling::Waveform;

TEST(Waveform, InterpolatesLinearlyBetweenSamples) {
  Waveform w(2);
  const double start[] = {0.0, 10.0};
  const double mid[] = {1.0, 20.0};
  const double end[] = {3.0, 20.0};
  w.setConstant(start);
  w.append(0.5, mid);
  w.append(1.0, end);
  double out[2];
  w.sample(0.25, out);
  EXPECT_DOUBLE_EQ(out[0], 0.5);
  EXPECT_DOUBLE_EQ(out[1], 15.0);
  w.sample(0.75, out);
  EXPECT_DOUBLE_EQ(out[0], 2.0);
  w.sample(1.0, out);
  EXPECT_DOUBLE_EQ(out[0], 3.0);
  const int ids[] = {0};
  double one[2];
  w.sample(0.75, ids, 2, one);
  EXPECT_DOUBLE_EQ(one[0], 2.0);
  EXPECT_DOUBLE_EQ(one[1], 20.0);
}

TEST(Waveform, SingleSampleIsConstant) {
  Waveform w(1);
  const double v[] = {4.0};
  w.setConstant(v);
  double out[1];
  w.sample(0.7, out);
  EXPECT_DOUBLE_EQ(out[0], 4.0);
}

TEST(Waveform, NextWindowStartsFromTheLastSample) {
  Waveform w(1);
  const double a[] = {1.0}, b[] = {5.0};
  w.setConstant(a);
  w.append(1.0, b);
  w.moveToNextWindow();
  EXPECT_EQ(w.sampleCount(), 1);
  EXPECT_DOUBLE_EQ(w.values(0)[0], 5.0);
}

TEST(Waveform, RepeatedInstantOverwrites) {
  Waveform w(1);
  const double a[] = {1.0}, b[] = {2.0}, c[] = {3.0};
  w.setConstant(a);
  w.append(0.5, b);
  w.append(0.5, c);
  EXPECT_EQ(w.sampleCount(), 2);
  EXPECT_DOUBLE_EQ(w.last()[0], 3.0);
}

namespace {
// A waveform of one value sampled from f at the given normalised times.
template <class F> Waveform sampled(int degree, std::initializer_list<double> times, F f) {
  Waveform w(1);
  w.setDegree(degree);
  const double start[] = {f(*times.begin())};
  w.setConstant(start);
  for (double s : times)
    if (s > 0.0) {
      const double v[] = {f(s)};
      w.append(s, v);
    }
  return w;
}
double at(const Waveform& w, double s) {
  double out[1];
  w.sample(s, out);
  return out[0];
}
} // namespace

TEST(Waveform, DegreeZeroHoldsTheSampleAtOrAfterTheReadTime) {
  const Waveform w = sampled(0, {0.0, 0.25, 0.5, 1.0}, [](double s) { return 10.0 * s; });
  EXPECT_EQ(at(w, 0.0), 0.0);
  EXPECT_EQ(at(w, 0.1), 2.5);
  EXPECT_EQ(at(w, 0.25), 2.5);
  EXPECT_EQ(at(w, 0.26), 5.0);
  EXPECT_EQ(at(w, 0.9), 10.0);
  EXPECT_EQ(at(w, 1.0), 10.0);
}

// A spline of degree p reproduces every polynomial of degree <= p exactly: the polynomial lies in
// the spline space and the interpolant through the samples is unique.
TEST(Waveform, SplinesReproducePolynomialsOfTheirDegree) {
  const auto cubic = [](double s) { return 1.0 - 2.0 * s + 3.0 * s * s - 5.0 * s * s * s; };
  const auto quadratic = [](double s) { return 0.5 + 4.0 * s - 7.0 * s * s; };
  const Waveform w3 = sampled(3, {0.0, 0.1, 0.35, 0.4, 0.7, 0.85, 1.0}, cubic);
  const Waveform w2 = sampled(2, {0.0, 0.2, 0.3, 0.65, 1.0}, quadratic);
  for (double s = 0.0; s <= 1.0; s += 0.03125) {
    EXPECT_NEAR(at(w3, s), cubic(s), 1e-14) << "s = " << s;
    EXPECT_NEAR(at(w2, s), quadratic(s), 1e-14) << "s = " << s;
  }
}

TEST(Waveform, FewSamplesLowerTheDegreeToWhatTheyAllow) {
  // Degree 3 asked, 3 samples: the quadratic through them (Lagrange), not linear pieces.
  const auto quadratic = [](double s) { return 2.0 - s + 6.0 * s * s; };
  const Waveform w = sampled(3, {0.0, 0.4, 1.0}, quadratic);
  EXPECT_NEAR(at(w, 0.2), quadratic(0.2), 1e-14);
  EXPECT_NEAR(at(w, 0.75), quadratic(0.75), 1e-14);
  // Two samples: linear whatever the degree.
  const Waveform two = sampled(3, {0.0, 1.0}, quadratic);
  EXPECT_NEAR(at(two, 0.5), 0.5 * (quadratic(0.0) + quadratic(1.0)), 1e-15);
}

TEST(Waveform, SplineGoesThroughEverySampleAndSamplesVerticesAlike) {
  Waveform w(3);
  w.setDegree(2);
  const double a[] = {1.0, -2.0, 0.5}, b[] = {4.0, 0.0, -1.0}, c[] = {2.0, 3.0, 7.0},
               d[] = {-1.0, 1.0, 2.0};
  w.setConstant(a);
  w.append(0.3, b);
  w.append(0.6, c);
  w.append(1.0, d);
  double out[3];
  w.sample(0.6, out);
  EXPECT_EQ(out[2], 7.0);
  w.sample(0.45, out);
  const int ids[] = {2, 0};
  double some[2];
  w.sample(0.45, ids, 1, some);
  EXPECT_DOUBLE_EQ(some[0], out[2]);
  EXPECT_DOUBLE_EQ(some[1], out[0]);
  // Not the linear interpolant between the bracketing samples: the spline bends through all four.
  EXPECT_GT(std::abs(out[0] - 0.5 * (4.0 + 2.0)), 1e-3);
}
