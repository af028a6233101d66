// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §3 (Filters/Nurbs/Core/NurbsCurve.h, NurbsIO.h): file round trips and
// malformed files, random and huge chains, and the fit tolerance bound both ways.
#include "NurbsCurve.h"
#include "NurbsIO.h"
#include "TestNurbsCurveHelpers.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <random>
#include <vector>

TEST(NurbsCurve, OBJAndJSONRoundTrips)
{
  const double w = std::sqrt(0.5);
  std::vector<NurbsCurve> curves = { Known(),
    NurbsCurve(3, 2, { 0, 0, 0, 1, 1, 1 }, { 1, 0, 1, 1, 0, 1 }, { 1, w, 1 }),
    NurbsCurve(2, 3, { 0, 0, 1, 1 }, { 0, 0, 0, 1, 2, 3 }) };
  const auto xy = Sampled([](double t) { return 80 + 30 * std::cos(t); },
    [](double t) { return 60 + 45 * std::sin(t); }, 0, 2 * M_PI - 0.03, 1.0, 0.0, 1);
  curves.push_back(FitNurbs(xy.data(), int(xy.size() / 2), true, {}).Curve);
  for (int format = 0; format < 2; ++format)
  {
    const std::string text = format ? WriteNurbsJSON(curves) : WriteNurbsOBJ(curves);
    const std::vector<NurbsCurve> back = format ? ReadNurbsJSON(text) : ReadNurbsOBJ(text);
    ASSERT_EQ(back.size(), curves.size()) << text;
    for (std::size_t i = 0; i < curves.size(); ++i)
    {
      EXPECT_EQ(back[i].GetOrder(), curves[i].GetOrder());
      EXPECT_EQ(back[i].GetDimension(), curves[i].GetDimension());
      EXPECT_EQ(back[i].IsClosed(), curves[i].IsClosed());
      EXPECT_EQ(back[i].GetKnots(), curves[i].GetKnots());
      EXPECT_EQ(back[i].GetControlPoints(), curves[i].GetControlPoints());
      EXPECT_EQ(back[i].GetWeights(), curves[i].GetWeights());
    }
  }
  // the OBJ is plain free-form OBJ
  const std::string obj = WriteNurbsOBJ({ Known() });
  EXPECT_NE(obj.find("cstype bspline"), std::string::npos);
  EXPECT_NE(obj.find("deg 2"), std::string::npos);
  EXPECT_NE(obj.find("curv 0 4 1 2 3 4 5 6"), std::string::npos) << obj;
  EXPECT_NE(obj.find("parm u 0 0 0 1 2 3 4 4 4"), std::string::npos);
}

TEST(NurbsCurve, MalformedFilesAreRefused)
{
  const auto message = [](const auto& read, const std::string& text)
  {
    try
    {
      read(text);
    }
    catch (const NurbsError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto obj = [](const std::string& t) { return ReadNurbsOBJ(t); };
  const auto json = [](const std::string& t) { return ReadNurbsJSON(t); };
  EXPECT_NE(message(obj, "v 0 0\n").find("line 1"), std::string::npos);
  EXPECT_NE(
    message(obj, "v 0 0 0\nv 1 1 0\ncstype bezier\n").find("only B-spline"), std::string::npos);
  EXPECT_NE(message(obj, "v 0 0 0\ncstype bspline\ndeg 1\ncurv 0 1 1 7\n").find("vertex 7"),
    std::string::npos);
  EXPECT_NE(message(obj, "v 0 0 0\nv 1 1 0\ncstype bspline\ndeg 1\ncurv 0 1 1 2\nparm u 0 1\nend\n")
              .find("line 7"),
    std::string::npos); // too few knots: refused at its end
  EXPECT_NE(message(obj, "v 0 0 0\ncstype bspline\ndeg 1\n").find("no 'end'"), std::string::npos);
  EXPECT_NE(message(json, "{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(message(json, R"({"format": "x"})").find("'format'"), std::string::npos);
  EXPECT_NE(
    message(json, R"({"format": "monocle-nurbs", "version": 2, "curves": []})").find("version 2"),
    std::string::npos);
  EXPECT_NE(message(json, R"({"format": "monocle-nurbs", "version": 1, "curves": [{"order": 3}]})")
              .find("curves[0].dimension"),
    std::string::npos);
  EXPECT_NE(
    message(json,
      R"({"format": "monocle-nurbs", "version": 1, "curves": [{"order": 3, "dimension": 2, "knots": [0, 0, 0, 1, 1, 1], "controlPoints": [[0, 0], [1, 1]]}]})")
      .find("curves[0]"),
    std::string::npos);
  EXPECT_TRUE(ReadNurbsJSON(R"({"format": "monocle-nurbs", "version": 1, "curves": []})").empty());
}

// Random chains (random walks, repeated points, collinear runs, huge and tiny scales): FitNurbs
// returns finite curves within the tolerance it reports, or a NurbsError — never a crash or NaN.
TEST(NurbsCurve, RandomChainsNeverBreakTheFit)
{
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> length(1, 120), order(2, 6), coin(0, 3);
  int fitted = 0, refused = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const int n = length(random);
    const double scale = std::pow(10.0, unit(random) * 4);
    std::vector<double> xy;
    double x = 0, y = 0;
    for (int i = 0; i < n; ++i)
    {
      const int kind = coin(random);
      if (kind == 0 && i > 0)
      {
        // repeat the previous point
      }
      else if (kind == 1)
      {
        x += scale; // a collinear run
      }
      else
      {
        x += scale * unit(random);
        y += scale * unit(random);
      }
      xy.push_back(x);
      xy.push_back(y);
    }
    NurbsFitParameters p;
    p.Order = order(random);
    p.Tolerance = scale * std::pow(10.0, unit(random) * 2);
    p.Mode = coin(random) == 0 ? NurbsFitMode::FixedCount : NurbsFitMode::Tolerance;
    const bool closed = coin(random) == 0;
    try
    {
      const NurbsFitResult r = FitNurbs(xy.data(), n, closed, p);
      for (double v : r.Curve.GetControlPoints())
        ASSERT_TRUE(std::isfinite(v)) << "trial " << trial;
      ASSERT_TRUE(std::isfinite(r.MaxError) && std::isfinite(r.RmsError));
      if (p.Mode == NurbsFitMode::Tolerance)
      {
        EXPECT_LE(r.MaxError, p.Tolerance * (1 + 1e-9))
          << "trial " << trial << ", " << n << " points, order " << p.Order;
        // independently, for a few chain points: the nearest curve point is within the bound
        for (int i = 0; i < n; i += std::max(1, n / 5))
        {
          double d;
          r.Curve.ClosestParameter(&xy[2 * i], &d);
          EXPECT_LE(d, p.Tolerance * (1 + 1e-6) + 1e-9 * scale)
            << "trial " << trial << " closed " << closed << " order " << r.Order << " n " << n
            << " N " << r.Curve.GetNumberOfControlPoints() << " point " << i;
        }
      }
      ++fitted;
    }
    catch (const NurbsError&)
    {
      ++refused;
    }
  }
  EXPECT_GT(fitted, 200);
  std::cout << fitted << " random chains fitted, " << refused << " refused\n";
}

// Found by FuzzNurbsFit: a closed six-point zigzag fitted at order 2 gives a curve sweeping far
// between its points; ClosestParameter's 16 samples per control point stepped over the branch
// through the last point and reported 4.3 px for a point on the curve. Now spans are sampled by
// their control polygon's length, and the answer matches a brute-force search.
// Also found by FuzzNurbsFit: on an order-2 fit, the nearest point just before a vertex (a knot
// where the derivative jumps) was missed by Newton steps taken with the next segment's direction;
// now each side of a sampled minimum gets its own bracket.
// And again: on an order-2 fit with centripetal parameters, a chain point 0.1 % of a segment
// before a vertex lay between the segment's last sample and the knot while the samples kept
// falling past the knot, so no sampled minimum was near it (0.09 px reported for a point on the
// curve). Now every span is sampled with both its ends, and a minimum at the end counts.
void ExpectClosestMatchesBruteForce(const double* xy, int n, bool closed, double tolerance,
  NurbsParameterization parameterization = NurbsParameterization::ChordLength)
{
  NurbsFitParameters p;
  p.Order = 2;
  p.Tolerance = tolerance;
  p.Parameterization = parameterization;
  const auto fit = FitNurbs(xy, n, closed, p);
  for (int k = 0; k < n; ++k)
  {
    double d = 0;
    fit.Curve.ClosestParameter(&xy[2 * k], &d);
    double brute = 1e9;
    const double a = fit.Curve.GetFirstParameter(), b = fit.Curve.GetLastParameter();
    for (int s = 0; s <= 100000; ++s)
    {
      const auto q = fit.Curve.Point(a + (b - a) * s / 100000);
      brute = std::min(brute, std::hypot(q[0] - xy[2 * k], q[1] - xy[2 * k + 1]));
    }
    EXPECT_LE(d, brute + 1e-6) << "point " << k;
    EXPECT_LE(d, p.Tolerance + 1e-6) << "point " << k;
  }
}

TEST(NurbsCurve, ClosestPointOnAFarSweepingSpan)
{
  const double zigzag[] = { -1, -1, -2, -2, -3, -3, -4, -7, -6, -11, -8, -15 };
  ExpectClosestMatchesBruteForce(zigzag, 6, true, 0.23);
  const double hooks[] = { 0, -1, -3, -2, -5, -4, -9, -4, -9, -6, -5, -6, -9, -8 };
  ExpectClosestMatchesBruteForce(hooks, 7, false, 0.05);
  const double corner[] = { -1, -2, 3, -6, 7, -2, 4, -5, 1, -6, 0, -6, 0, -6 };
  ExpectClosestMatchesBruteForce(corner, 7, false, 0.05, NurbsParameterization::Centripetal);
}

// Resource limits (docs/RELIABILITY.md): a chain at the scene's cap of 10⁶ points — a wavy closed
// outline — goes through the polygonal approximation (§3.1.1, cv::approxPolyDP: iterative, no
// recursion) and the fit in bounded memory and time, and meets its tolerance.
TEST(NurbsCurve, AMillionPointChainIsFitted)
{
  const int n = 1000000;
  std::vector<double> xy(2 * std::size_t(n));
  for (int i = 0; i < n; ++i)
  {
    const double t = 2 * 3.14159265358979 * i / n;
    const double r = 2000 + 40 * std::sin(7 * t) + 0.3 * std::sin(1013 * t);
    xy[2 * std::size_t(i)] = 2500 + r * std::cos(t);
    xy[2 * std::size_t(i) + 1] = 2500 + r * std::sin(t);
  }
  NurbsFitParameters p;
  p.Tolerance = 0.5;
  for (bool closed : { false, true })
  {
    const auto start = std::chrono::steady_clock::now();
    const auto fit = FitNurbs(xy.data(), n, closed, p);
    const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << (closed ? "closed" : "open") << ": " << fit.Curve.GetNumberOfControlPoints()
              << " control points, max error " << fit.MaxError << " px, " << s << " s\n";
    EXPECT_LE(fit.MaxError, p.Tolerance);
    EXPECT_GT(fit.Curve.GetNumberOfControlPoints(), 10);
  }
}

namespace
{
// The curve → polyline half of the Hausdorff distance, measured independently of the fit: the
// curve sampled densely (64 samples per knot span, 8 per chain point at least), each sample's
// distance to every segment of the chain's polyline.
double CurveToPolyline(const NurbsCurve& curve, const std::vector<double>& xy, bool closed)
{
  const int n = int(xy.size() / 2);
  const int segments = closed ? n : n - 1;
  const double a = curve.GetFirstParameter(), b = curve.GetLastParameter();
  const int spans = curve.GetNumberOfControlPoints() - curve.GetOrder() + 1;
  const int samples = std::max(64 * spans, 8 * n);
  double worst = 0;
  for (int k = 0; k <= samples; ++k)
  {
    const auto p = curve.Point(a + (b - a) * k / samples);
    double best = 1e300;
    for (int i = 0; i < segments; ++i)
    {
      const int j = (i + 1) % n;
      const double ax = xy[2 * i], ay = xy[2 * i + 1];
      const double dx = xy[2 * j] - ax, dy = xy[2 * j + 1] - ay;
      const double l2 = dx * dx + dy * dy;
      const double t =
        l2 > 0 ? std::clamp(((p[0] - ax) * dx + (p[1] - ay) * dy) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, std::hypot(p[0] - ax - t * dx, p[1] - ay - t * dy));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

double PolylineLength(const std::vector<double>& xy, bool closed)
{
  const int n = int(xy.size() / 2);
  double length = 0;
  for (int i = 0; i < (closed ? n : n - 1); ++i)
  {
    const int j = (i + 1) % n;
    length += std::hypot(xy[2 * j] - xy[2 * i], xy[2 * j + 1] - xy[2 * i + 1]);
  }
  return length;
}

// Pixel-quantized samples of a curve (rounded to pixels, consecutive repeats dropped).
std::vector<double> Pixels(const std::vector<double>& xy)
{
  std::vector<double> out;
  for (std::size_t i = 0; i < xy.size(); i += 2)
  {
    const double x = std::round(xy[i]), y = std::round(xy[i + 1]);
    if (out.empty() || x != out[out.size() - 2] || y != out.back())
    {
      out.push_back(x);
      out.push_back(y);
    }
  }
  return out;
}
} // namespace

// Issue 20: the tolerance bounds the two-sided distance. Closed and open curves, clean (exact
// sub-pixel samples 1 px apart), noisy (±0.3 px) and pixel-quantized, at tolerances from 1 px down
// to 0.005 px: every chain point within the tolerance of the curve, the curve never farther than
// the tolerance from the chain's polyline (both measured here, independently of the fit), fewer
// control points than input points, and below 0.1 px an arc length within 1 % of the polyline's.
TEST(NurbsCurve, TheToleranceBoundsBothWays)
{
  using Case = AnalyticCase;
  const Case cases[] = {
    { "ellipse", [](double t) { return 100 + 60 * std::cos(t); },
      [](double t) { return 100 + 40 * std::sin(t); }, 0, 2 * M_PI - 0.02, true },
    { "sine", [](double t) { return t; }, [](double t) { return 50 + 12 * std::sin(t / 25); }, 0,
      250, false },
    { "spiral", [](double t) { return 100 + (30 + 4 * t) * std::cos(t); },
      [](double t) { return 100 + (30 + 4 * t) * std::sin(t); }, 0, 2 * M_PI, false },
  };
  int fallbacks = 0, fits = 0;
  for (const Case& k : cases)
  {
    for (int kind = 0; kind < 3; ++kind) // clean, noisy, pixels
    {
      std::vector<double> xy = Sampled(k.X, k.Y, k.T0, k.T1, 1.0, kind == 1 ? 0.3 : 0.0, 7);
      if (kind == 2)
        xy = Pixels(xy);
      const int n = int(xy.size() / 2);
      const double length = PolylineLength(xy, k.Closed);
      for (double tolerance : { 1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005 })
      {
        NurbsFitParameters p;
        p.Tolerance = tolerance;
        const NurbsFitResult r = FitNurbs(xy.data(), n, k.Closed, p);
        const std::string what = std::string(k.Name) +
          (kind == 0      ? " clean"
              : kind == 1 ? " noisy"
                          : " pixels") +
          " at " + std::to_string(tolerance) + " px";
        const double toCurve = WorstDistance(r.Curve, xy);
        const double toPolyline = CurveToPolyline(r.Curve, xy, k.Closed);
        EXPECT_LE(toCurve, tolerance + 1e-9) << what;
        EXPECT_LE(toPolyline, tolerance + 1e-9) << what;
        EXPECT_LE(r.HausdorffError, tolerance) << what;
        EXPECT_TRUE(r.WithinTolerance) << what;
        // the reported halves are upper bounds of what is measured here (up to sampling)
        EXPECT_GE(r.MaxError, toCurve - 1e-9) << what;
        EXPECT_GE(r.CurveToPolylineError, toPolyline - 1e-9) << what;
        EXPECT_LT(r.Curve.GetNumberOfControlPoints(), n) << what;
        EXPECT_EQ(r.Curve.IsClosed(), k.Closed) << what;
        if (tolerance < 0.1)
        {
          EXPECT_NEAR(r.Curve.ArcLength(), length, 0.01 * length) << what;
        }
        fallbacks += r.Fallback;
        ++fits;
        std::cout << what << ": " << n << " points, " << r.Curve.GetNumberOfControlPoints()
                  << " control points (order " << r.Order << (r.Fallback ? ", fallback" : "")
                  << "), points→curve " << toCurve << ", curve→polyline " << toPolyline
                  << ", noise " << r.NoiseLevel << "\n";
      }
    }
  }
  std::cout << fallbacks << " of " << fits << " fits fell back to the dominant-point polygon\n";
}

// Issue 20's report: a closed outline of 95 points (209 px long) fitted at 0.01 px got 215 control
// points, a reported MaxError of 0.00996 and a curve 396 px long that looped 13.8 px off the
// outline between the points. The same kind of outline here (a digital circle of radius 33, its
// pixels in angle order): fewer control points than points, within the tolerance both ways, no
// loops (arc length within 1 %), and the fallback said.
TEST(NurbsCurve, ATightToleranceGivesNoLoops)
{
  std::vector<double> outline;
  // a digital disk's boundary, traced in angle order
  for (int k = 0; k < 4000; ++k)
  {
    const double t = 2 * M_PI * k / 4000;
    outline.push_back(60 + 33.3 * std::cos(t));
    outline.push_back(60 + 33.3 * std::sin(t));
  }
  outline = Pixels(outline);
  if (outline[0] == outline[outline.size() - 2] && outline[1] == outline.back())
  {
    outline.pop_back();
    outline.pop_back();
  }
  const int n = int(outline.size() / 2);
  const double length = PolylineLength(outline, true);
  std::cout << "outline: " << n << " points, " << length << " px long\n";
  for (double tolerance : { 0.05, 0.01 })
  {
    NurbsFitParameters p;
    p.Tolerance = tolerance;
    const NurbsFitResult r = FitNurbs(outline.data(), n, true, p);
    EXPECT_LT(r.Curve.GetNumberOfControlPoints(), n) << tolerance;
    EXPECT_LE(CurveToPolyline(r.Curve, outline, true), tolerance + 1e-9) << tolerance;
    EXPECT_LE(WorstDistance(r.Curve, outline), tolerance + 1e-9) << tolerance;
    EXPECT_NEAR(r.Curve.ArcLength(), length, 0.01 * length) << tolerance;
    EXPECT_TRUE(r.Curve.IsClosed());
    // pixel steps: no smooth curve follows them within 0.01 px, and the result says so
    EXPECT_TRUE(r.Fallback) << tolerance;
    EXPECT_EQ(r.Order, 2);
    EXPECT_TRUE(r.ToleranceBelowNoise) << r.NoiseLevel;
  }
}

// The paper's fixed count stays, and its errors are reported both ways (it bounds neither).
TEST(NurbsCurve, FixedCountReportsBothErrors)
{
  const auto xy = Sampled([](double t) { return t; },
    [](double t) { return 50 + 20 * std::sin(t / 15); }, 0, 200, 1.0, 0.3, 3);
  NurbsFitParameters p;
  p.Mode = NurbsFitMode::FixedCount;
  p.Tolerance = 0.5;
  const NurbsFitResult r = FitNurbs(xy.data(), int(xy.size() / 2), false, p);
  EXPECT_EQ(r.Curve.GetNumberOfControlPoints(), r.PolygonControlPoints);
  const double toPolyline = CurveToPolyline(r.Curve, xy, false);
  EXPECT_GE(r.MaxError, WorstDistance(r.Curve, xy) - 1e-9);
  EXPECT_GE(r.CurveToPolylineError, toPolyline - 1e-9);
  EXPECT_DOUBLE_EQ(r.HausdorffError, std::max(r.MaxError, r.CurveToPolylineError));
  EXPECT_EQ(r.WithinTolerance, r.HausdorffError <= 0.5);
  EXPECT_FALSE(r.Fallback);
}
