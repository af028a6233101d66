// SPDX-License-Identifier: BSD-3-Clause
// What the §3 Core tests (TestNurbsCurve*.cxx) share: a known B-spline, sampled analytic
// curves, the worst distance of points to a fitted curve, and the analytic test cases.
#ifndef monocle_TestNurbsCurveHelpers_h
#define monocle_TestNurbsCurveHelpers_h

#include "NurbsCurve.h"
#include "NurbsIO.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <random>
#include <vector>

using namespace monocle;

namespace
{
// A clamped cubic-order (d = 3) curve with six control points.
inline NurbsCurve Known()
{
  return NurbsCurve(
    3, 2, { 0, 0, 0, 1, 2, 3, 4, 4, 4 }, { 0, 0, 10, 30, 40, 0, 60, 20, 80, 40, 100, 10 });
}

// Every chain point within `tolerance` of the curve, measured independently (nearest point).
inline double WorstDistance(const NurbsCurve& curve, const std::vector<double>& xy)
{
  double worst = 0;
  for (std::size_t i = 0; i < xy.size(); i += 2)
  {
    double d;
    curve.ClosestParameter(&xy[i], &d);
    worst = std::max(worst, d);
  }
  return worst;
}

inline std::vector<double> Sampled(double (*x)(double), double (*y)(double), double t0, double t1,
  double step, double noise, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-noise, noise);
  std::vector<double> xy;
  // about one point per pixel of arc length
  double t = t0;
  while (t <= t1)
  {
    xy.push_back(x(t) + (noise > 0 ? jitter(random) : 0));
    xy.push_back(y(t) + (noise > 0 ? jitter(random) : 0));
    const double h = 1e-4;
    const double speed = std::hypot(x(t + h) - x(t), y(t + h) - y(t)) / h;
    t += step / std::max(speed, 1e-9);
  }
  return xy;
}
} // namespace

namespace
{
// An analytic plane curve (X(t), Y(t)) for t in [T0, T1], named, closed or open.
struct AnalyticCase
{
  const char* Name;
  double (*X)(double);
  double (*Y)(double);
  double T0, T1;
  bool Closed;
};
} // namespace

#endif
