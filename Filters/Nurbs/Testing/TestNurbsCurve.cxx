// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §3 (Filters/Nurbs/Core/NurbsCurve.h): evaluation, geometry queries and fitting.
#include "NurbsCurve.h"
#include "NurbsIO.h"

#include <gtest/gtest.h>

#include "TestNurbsCurveHelpers.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

TEST(NurbsCurve, EvaluationEndsAndDerivatives)
{
  const NurbsCurve c = Known();
  EXPECT_EQ(c.GetNumberOfControlPoints(), 6);
  const auto p0 = c.Point(0), p1 = c.Point(4);
  EXPECT_DOUBLE_EQ(p0[0], 0);
  EXPECT_DOUBLE_EQ(p0[1], 0);
  EXPECT_DOUBLE_EQ(p1[0], 100);
  EXPECT_DOUBLE_EQ(p1[1], 10);
  // derivatives against central differences
  for (double u : { 0.3, 1.2, 1.7, 2.5, 3.9 }) // not at knots, where the second derivative jumps
  {
    double d[6], a[2], b[2];
    c.Evaluate(u, 2, d);
    const double h = 1e-5;
    c.Evaluate(u - h, 0, a);
    c.Evaluate(u + h, 0, b);
    EXPECT_NEAR(d[2], (b[0] - a[0]) / (2 * h), 1e-5);
    EXPECT_NEAR(d[3], (b[1] - a[1]) / (2 * h), 1e-5);
    double da[6], db[6];
    c.Evaluate(u - h, 1, da);
    c.Evaluate(u + h, 1, db);
    EXPECT_NEAR(d[4], (db[2] - da[2]) / (2 * h), 1e-4);
  }
  // a rational curve: a weighted quarter circle (order 3, weights 1, √2/2, 1) is exact
  const double w = std::sqrt(0.5);
  const NurbsCurve arc(3, 2, { 0, 0, 0, 1, 1, 1 }, { 1, 0, 1, 1, 0, 1 }, { 1, w, 1 });
  for (double u = 0; u <= 1; u += 0.125)
  {
    const auto p = arc.Point(u);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 1.0, 1e-12);
  }
  EXPECT_NEAR(arc.ArcLength(), M_PI / 2, 1e-6);
}

TEST(NurbsCurve, ClosestPointAndLineIntersection)
{
  const NurbsCurve c = Known();
  for (double u : { 0.4, 1.3, 2.2, 3.6 })
  {
    const auto p = c.Point(u);
    double d;
    const double found = c.ClosestParameter(p.data(), &d);
    EXPECT_NEAR(found, u, 1e-7);
    EXPECT_LT(d, 1e-9);
  }
  // the vertical line x = 50 meets the curve where x(u) = 50
  const double point[2] = { 50, 0 }, up[2] = { 0, 1 };
  const auto roots = c.IntersectLine(point, up);
  ASSERT_FALSE(roots.empty());
  for (double u : roots)
    EXPECT_NEAR(c.Point(u)[0], 50.0, 1e-8);
  const double zero[2] = { 0, 0 };
  EXPECT_THROW(c.IntersectLine(point, zero), NurbsError);
}

// A chain sampled from a known order-3 B-spline gives back its control points when the knots
// (and the sampling parameters) match.
TEST(NurbsCurve, KnownBSplineIsRecovered)
{
  const NurbsCurve c = Known();
  std::vector<double> xy, u;
  for (int i = 0; i <= 400; ++i)
  {
    const double t = 4.0 * i / 400;
    const auto p = c.Point(t);
    xy.push_back(p[0]);
    xy.push_back(p[1]);
    u.push_back(t);
  }
  const NurbsCurve fit = FitNurbsToParameters(xy.data(), u.data(), 401, c.GetKnots(), 3);
  ASSERT_EQ(fit.GetNumberOfControlPoints(), 6);
  for (std::size_t i = 0; i < 12; ++i)
    EXPECT_NEAR(fit.GetControlPoints()[i], c.GetControlPoints()[i], 1e-6) << i;
}

// Analytic curves at pixel density, clean and with ±0.3 px noise: always within tolerance.
TEST(NurbsCurve, ToleranceIsGuaranteedOnAnalyticCurves)
{
  using Case = AnalyticCase;
  const Case cases[] = {
    { "circle", [](double t) { return 100 + 40 * std::cos(t); },
      [](double t) { return 100 + 40 * std::sin(t); }, 0, 2 * M_PI - 0.02, true },
    { "ellipse", [](double t) { return 100 + 60 * std::cos(t); },
      [](double t) { return 100 + 25 * std::sin(t); }, 0, 2 * M_PI - 0.02, true },
    { "sine", [](double t) { return t; }, [](double t) { return 50 + 20 * std::sin(t / 15); }, 0,
      200, false },
    { "spiral", [](double t) { return 100 + (10 + 5 * t) * std::cos(t); },
      [](double t) { return 100 + (10 + 5 * t) * std::sin(t); }, 0, 4 * M_PI, false },
  };
  for (const Case& k : cases)
  {
    for (double noise : { 0.0, 0.3 })
    {
      const auto xy = Sampled(k.X, k.Y, k.T0, k.T1, 1.0, noise, 5);
      NurbsFitParameters p;
      p.Tolerance = 0.5;
      const NurbsFitResult r = FitNurbs(xy.data(), int(xy.size() / 2), k.Closed, p);
      EXPECT_LE(r.MaxError, 0.5) << k.Name << " noise " << noise;
      EXPECT_LE(WorstDistance(r.Curve, xy), 0.5 + 1e-9) << k.Name << " noise " << noise;
      EXPECT_LE(r.RmsError, r.MaxError);
      EXPECT_EQ(r.Curve.IsClosed(), k.Closed);
      EXPECT_LT(r.Curve.GetNumberOfControlPoints(), int(xy.size() / 2) / 3)
        << k.Name << ": compact";
      // the paper's fixed count, for comparison
      p.Mode = NurbsFitMode::FixedCount;
      const NurbsFitResult paper = FitNurbs(xy.data(), int(xy.size() / 2), k.Closed, p);
      std::cout << k.Name << " noise " << noise << ": " << xy.size() / 2 << " points; tolerance "
                << "mode " << r.Curve.GetNumberOfControlPoints() << " control points, max "
                << r.MaxError << " px; paper's count " << paper.Curve.GetNumberOfControlPoints()
                << ", max " << paper.MaxError << " px\n";
    }
  }
}

// Centripetal parameters (√ of the chord) keep the guarantee, on a chain with uneven spacing.
// A drawn curve (clicks, 4 to 12 px apart, zigzagging by a pixel: a cornice drawn on a château
// photo) is a polyline: the fit must follow it between the clicks too. Least squares on the clicks
// alone met the tolerance at every click and swung 37 px off between two of them (a knot put
// into a span that then held no click).
TEST(NurbsCurve, SparseDrawnPointsAreFollowedBetweenThem)
{
  const std::vector<double> xy = { 171.0, 161.5, 175.13, 161.46, 179.26, 161.42, 183.0, 163.6,
    186.87, 165.04, 191.0, 165.0, 202.86, 164.0, 214.64, 165.0, 226.44, 165.5, 238.21, 166.75,
    250.0, 167.5, 252.4, 167.6, 254.74, 169.2, 257.12, 169.8, 259.52, 169.9, 262.0, 168.0 };
  const int n = int(xy.size() / 2);
  const auto toPolyline = [&](const std::vector<double>& p)
  {
    double best = 1e300;
    for (int i = 0; i + 1 < n; ++i)
    {
      const double ax = xy[2 * i], ay = xy[2 * i + 1];
      const double dx = xy[2 * i + 2] - ax, dy = xy[2 * i + 3] - ay;
      const double t =
        std::clamp(((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      best = std::min(best, std::hypot(p[0] - ax - t * dx, p[1] - ay - t * dy));
    }
    return best;
  };
  for (double tolerance : { 0.3, 0.5, 1.0 })
  {
    monocle::NurbsFitParameters parameters;
    parameters.Tolerance = tolerance;
    const auto fit = monocle::FitNurbs(xy.data(), n, false, parameters);
    const auto& c = fit.Curve;
    double worst = 0;
    for (int k = 0; k <= 2000; ++k)
    {
      const double u =
        c.GetFirstParameter() + (c.GetLastParameter() - c.GetFirstParameter()) * k / 2000;
      worst = std::max(worst, toPolyline(c.Point(u)));
    }
    EXPECT_LE(worst, tolerance + 1e-6) << "tolerance " << tolerance;
    EXPECT_LE(fit.MaxError, tolerance + 1e-9);
  }
}

TEST(NurbsCurve, CentripetalParameterization)
{
  std::vector<double> xy;
  for (int i = 0; i < 300; ++i)
  {
    const double t = std::pow(i / 299.0, 2.0) * 3 * M_PI; // denser at the start
    xy.push_back(10 * t);
    xy.push_back(30 * std::sin(t));
  }
  NurbsFitParameters p;
  p.Parameterization = NurbsParameterization::Centripetal;
  const NurbsFitResult r = FitNurbs(xy.data(), 300, false, p);
  EXPECT_LE(r.MaxError, 0.5);
  EXPECT_LE(WorstDistance(r.Curve, xy), 0.5 + 1e-9);
  p.Parameterization = NurbsParameterization::ChordLength;
  const NurbsFitResult chord = FitNurbs(xy.data(), 300, false, p);
  EXPECT_LE(chord.MaxError, 0.5);
  EXPECT_NE(r.Curve.GetControlPoints(), chord.Curve.GetControlPoints());
}

TEST(NurbsCurve, ClosedCurvesHaveNoSeam)
{
  const auto xy = Sampled([](double t) { return 80 + 30 * std::cos(t); },
    [](double t) { return 60 + 45 * std::sin(t); }, 0, 2 * M_PI - 0.03, 1.0, 0.0, 1);
  for (int order : { 3, 4 })
  {
    NurbsFitParameters p;
    p.Order = order;
    const NurbsFitResult r = FitNurbs(xy.data(), int(xy.size() / 2), true, p);
    double a[6], b[6];
    r.Curve.Evaluate(r.Curve.GetFirstParameter(), 2, a);
    r.Curve.Evaluate(r.Curve.GetLastParameter() - 1e-12, 2, b);
    for (int d = 0; d < 2 * (order - 1); ++d) // value and the first d − 2 derivatives
      EXPECT_NEAR(a[d], b[d], 1e-6 * (1 + std::fabs(a[d]))) << "order " << order << " " << d;
    EXPECT_NEAR(
      r.Curve.ArcLength(), M_PI * (3 * (30 + 45) - std::sqrt((3 * 30 + 45) * (30 + 3 * 45))), 2.0);
  }
}

TEST(NurbsCurve, DegenerateChains)
{
  NurbsFitParameters p;
  const double one[2] = { 3, 4 };
  EXPECT_THROW(FitNurbs(one, 1, false, p), NurbsError);
  const double same[6] = { 3, 4, 3, 4, 3, 4 };
  EXPECT_THROW(FitNurbs(same, 3, false, p), NurbsError);
  EXPECT_THROW(FitNurbs(nullptr, 0, false, p), NurbsError);
  const double nan[4] = { 0, 0, std::nan(""), 1 };
  EXPECT_THROW(FitNurbs(nan, 2, false, p), NurbsError);
  // two points: a straight segment of order 2 through both
  const double two[4] = { 1, 1, 11, 6 };
  const NurbsFitResult line = FitNurbs(two, 2, false, p);
  EXPECT_EQ(line.Order, 2);
  EXPECT_NEAR(line.Curve.Point(line.Curve.GetLastParameter())[0], 11, 1e-12);
  EXPECT_NEAR(line.Curve.ArcLength(), std::hypot(10, 5), 1e-9);
  // repeated points are dropped; the result has finite control points
  const double repeated[10] = { 0, 0, 0, 0, 5, 1, 5, 1, 9, 4 };
  const NurbsFitResult r = FitNurbs(repeated, 5, false, p);
  for (double v : r.Curve.GetControlPoints())
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(r.Order, 3);
  // bad parameters and curves
  p.Order = 1;
  EXPECT_THROW(FitNurbs(two, 2, false, p), NurbsError);
  p = {};
  p.Tolerance = 0;
  EXPECT_THROW(FitNurbs(two, 2, false, p), NurbsError);
  EXPECT_THROW(NurbsCurve(3, 2, { 0, 0, 1 }, { 0, 0, 1, 1 }), NurbsError);
  EXPECT_THROW(
    NurbsCurve(3, 2, { 0, 0, 0, 1, 1, 1 }, { 0, 0, 1, 1, 2, 2 }, { 1, -1, 1 }), NurbsError);
  EXPECT_THROW(NurbsCurve(3, 4, { 0, 0, 0, 1, 1, 1 }, { 0, 0, 0, 0 }), NurbsError);
}
