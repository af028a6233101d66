// SPDX-License-Identifier: BSD-3-Clause
// §3.1 — FitNurbs: the input's cleaning, the paper's fixed count, and the tolerance mode's search
// for the fewest control points within the tolerance both ways (and its fallback). The pieces it
// uses are in NurbsSolve.cxx, NurbsTwoSided.cxx and NurbsKnots.cxx; the contract is in
// NurbsCurve.h.
#include "NurbsBasis.h"
#include "NurbsCurve.h"
#include "NurbsFitDetail.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace monocle
{
namespace
{
using namespace nurbs_detail;

// The chain without consecutive repeats (they carry no shape) nor a closed chain's repeated
// first point; throws NurbsError on bad parameters or too few distinct points.
Chain CleanInput(const double* xy, int count, bool closed, const NurbsFitParameters& parameters)
{
  if (parameters.Order < 2 || parameters.Order > MaximumOrder)
  {
    throw NurbsError("the order must be in [2, " + std::to_string(MaximumOrder) + "]");
  }
  if (!(parameters.Tolerance > 0) || !std::isfinite(parameters.Tolerance))
  {
    throw NurbsError("the tolerance must be positive");
  }
  if (!xy || count <= 0)
  {
    throw NurbsError("the chain is empty");
  }
  Chain input;
  for (int i = 0; i < count; ++i)
  {
    const double x = xy[2 * i], y = xy[2 * i + 1];
    if (!std::isfinite(x) || !std::isfinite(y))
    {
      throw NurbsError("chain point " + std::to_string(i) + " is not finite");
    }
    if (input.Size() && x == input.X.back() && y == input.Y.back())
    {
      continue;
    }
    input.X.push_back(x);
    input.Y.push_back(y);
  }
  if (closed && input.Size() > 1 && input.X.front() == input.X.back() &&
    input.Y.front() == input.Y.back())
  {
    input.X.pop_back();
    input.Y.pop_back();
  }
  if (input.Size() < 2)
  {
    throw NurbsError("a chain needs two distinct points to fit a curve (" + std::to_string(count) +
      " given, all equal)");
  }
  if (closed && input.Size() < 3)
  {
    throw NurbsError("a closed chain needs three distinct points");
  }
  return input;
}

// The input's own noise: the RMS distance of each input point from the chord of its two
// neighbours, / √1.5 (for independent noise of deviation σ that distance has variance 1.5 σ²).
double NoiseLevel(const Chain& input, bool closed)
{
  const int n = input.Size();
  double sum = 0;
  int terms = 0;
  for (int i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i)
  {
    const int a = (i + n - 1) % n, b = (i + 1) % n;
    const double dx = input.X[b] - input.X[a], dy = input.Y[b] - input.Y[a];
    const double l = std::hypot(dx, dy);
    if (l > 0)
    {
      const double cross = (input.X[i] - input.X[a]) * dy - (input.Y[i] - input.Y[a]) * dx;
      sum += cross * cross / (l * l);
      ++terms;
    }
  }
  return terms ? std::sqrt(sum / terms / 1.5) : 0.0;
}

// The paper (§3.1): the polygon's count, uniform knots, errors reported.
void FitFixedCount(const Chain& c, bool closed, const NurbsFitParameters& parameters, int order,
  int polygonCount, const std::vector<double>& unit, NurbsFitResult* result, std::vector<double>* e)
{
  const int p = order - 1;
  const int limit = std::min(parameters.MaximumControlPoints, c.Size());
  const int distinct = std::min(std::max(polygonCount, order), std::max(limit, order));
  const std::vector<double> knots = UniformKnots(order, distinct, closed);
  const double first = closed ? double(p) : knots[order - 1];
  const double span = closed ? double(distinct) : knots[distinct] - knots[order - 1];
  std::vector<double> s(unit.size());
  for (std::size_t i = 0; i < unit.size(); ++i)
  {
    s[i] = first + span * unit[i];
  }
  if (!closed)
  {
    s.back() = knots[distinct];
  }
  result->Curve = Solve(c, s, knots, order, distinct, closed, e);
  const double end = closed ? first + span : knots[distinct];
  result->CurveToPolylineError = CurveToPolyline(
    c, closed, s, knots, result->Curve.GetControlPoints(), order, end, *e, 0.0, false);
  SharpenLargest(result->Curve, c, s, end, e);
}

struct Candidate
{
  NurbsCurve Curve;
  std::vector<double> Errors;
  int Count = 0;
  std::vector<double> Params;
};

// A trial fit of the tolerance mode: the knots of breakpoints `tau`; true when within the
// tolerance both ways. With `failing`, every parameter where it is not (points and curve samples)
// is collected; with `start`, the trial is warm (see Warm).
struct TrialFit
{
  const Chain& C;
  const std::vector<double>& S; // the chain's normalised parameters, the last 1 when open
  int Order;
  bool Closed;
  double Tolerance;

  bool operator()(const std::vector<double>& tau, Candidate* out, std::vector<double>* failing,
    const std::vector<double>* start = nullptr) const
  {
    const Chain& c = this->C;
    const int order = this->Order;
    const bool closed = this->Closed;
    const double tolerance = this->Tolerance;
    const int N = closed ? int(tau.size()) : int(tau.size()) + order;
    const std::vector<double> knots = KnotsFromBreakpoints(tau, order, closed);
    std::vector<double> deviations;
    if (start)
    {
      return this->Warm(knots, N, *start, out);
    }
    NurbsCurve curve = Solve(c, this->S, knots, order, N, closed); // its deviations are not needed
    // one parameter correction (Hoschek): every inner point's parameter moves to its
    // projection on the curve (two Gauss–Newton steps), and the control points are refitted;
    // the chord-length parameters tie points to places along the curve that a curve within
    // the tolerance need not keep, and costs control points (about 6 % on the analytic chains)
    std::vector<double> sc = this->S;
    {
      CorrectParameters(c, knots, curve.GetControlPoints(), order, closed, &sc);
      curve = Solve(c, sc, knots, order, N, closed, &deviations);
    }
    bool within = true;
    for (int i = 0; i < c.Size() && (within || failing); ++i)
    {
      if (deviations[i] > tolerance && // (PointDistance returns it when it is not)
        PointDistance(curve, c, sc, i, deviations[i], tolerance, 1.0, failing ? 3 * tolerance : 0) >
          tolerance)
      {
        within = false;
        if (failing)
        {
          failing->push_back(sc[i]);
        }
      }
    }
    // the curve → polyline distance (an upper bound)
    if (within || failing)
    {
      within = CurveToPolyline(c, closed, sc, knots, curve.GetControlPoints(), order, 1.0,
                 deviations, tolerance, !failing, failing) <= tolerance &&
        within;
    }
    if (within && out)
    {
      out->Curve = std::move(curve);
      out->Errors = std::move(deviations);
      out->Count = N;
      out->Params = std::move(sc);
    }
    return within;
  }

  // The trial from `start`, the parameters of a curve already within the tolerance (the
  // projections of the points on it): one least-squares solve, no parameter correction —
  // a third of the cost of a trial from the chord-length parameters.
  bool Warm(
    const std::vector<double>& knots, int N, const std::vector<double>& start, Candidate* out) const
  {
    const Chain& c = this->C;
    const double tolerance = this->Tolerance;
    std::vector<double> deviations;
    NurbsCurve curve = Solve(c, start, knots, this->Order, N, this->Closed, &deviations);
    for (int i = 0; i < c.Size(); ++i)
    {
      if (deviations[i] > tolerance &&
        PointDistance(curve, c, start, i, deviations[i], tolerance, 1.0) > tolerance)
      {
        return false;
      }
    }
    if (CurveToPolyline(c, this->Closed, start, knots, curve.GetControlPoints(), this->Order, 1.0,
          deviations, tolerance, true) > tolerance)
    {
      return false;
    }
    if (out)
    {
      out->Curve = std::move(curve);
      out->Errors = std::move(deviations);
      out->Count = N;
      out->Params = start;
    }
    return true;
  }
};

// The new knots of one insertion round: in every span of breakpoints `tau` (count N) holding
// failing parameters, one at their mean, kept a quarter span from the span's ends; no more than
// the cap allows.
std::vector<double> KnotsForFailures(
  const std::vector<double>& tau, std::vector<double> failing, bool closed, int N, int cap)
{
  // the span of each failing parameter: breakpoints [0, τ…, 1] (closed: τ_0 = 0)
  std::vector<double> edges;
  if (!closed)
  {
    edges.push_back(0.0);
  }
  edges.insert(edges.end(), tau.begin(), tau.end());
  edges.push_back(1.0);
  std::vector<double> added;
  std::sort(failing.begin(), failing.end());
  std::size_t f = 0;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k)
  {
    const double a = edges[k], b = edges[k + 1];
    double sum = 0;
    int terms = 0;
    while (f < failing.size() && failing[f] < b)
    {
      if (failing[f] >= a)
      {
        sum += failing[f];
        ++terms;
      }
      ++f;
    }
    if (terms && N + int(added.size()) < cap)
    {
      const double w = b - a;
      added.push_back(std::min(b - 0.25 * w, std::max(a + 0.25 * w, sum / terms)));
    }
  }
  return added;
}

// 3. knot removal (after Tiller): each interior knot of the result in turn is taken out and the
// curve refitted, and kept out when the fit still holds — the insertion rounds put knots in
// every failing span at once, some of which the others made unneeded. At most eight trials, each
// screened warm first (TrialFit::Warm: from the parameters of the curve that holds, projections
// of the points on a curve that differs from the trial's only near the knot taken out, so one
// solve without a parameter correction, a third of a trial): most removals fail, and fail
// there; one that holds warm is fitted cold, so that a knot comes out with the same curve as
// without the screen. ≈ 10 % less time for the whole fit on the benchmark's sets, three control
// points more in 2411 (a removal that held only cold): measured, not asserted, RESULTS.md.
void RemoveKnots(const TrialFit& fit, Candidate* best)
{
  const int order = fit.Order, p = order - 1;
  const bool closed = fit.Closed;
  const std::vector<double>& U = best->Curve.GetKnots();
  std::vector<double> tau;
  if (closed)
  {
    tau.assign(U.begin() + p, U.begin() + p + best->Count);
  }
  else
  {
    tau.assign(U.begin() + order, U.begin() + best->Count);
  }
  const std::size_t first = closed ? 1 : 0; // a closed curve keeps τ_0 = 0
  int trials = 0;
  for (std::size_t k = first; k < tau.size() && trials < 8 && best->Count > order; ++trials)
  {
    std::vector<double> fewer = tau;
    fewer.erase(fewer.begin() + std::ptrdiff_t(k));
    Candidate candidate;
    if (fit(fewer, nullptr, nullptr, &best->Params) && fit(fewer, &candidate, nullptr))
    {
      tau.swap(fewer);
      *best = std::move(candidate);
    }
    else
    {
      ++k;
    }
  }
}

// The search of the tolerance mode (below the special case of a chain as short as the order);
// true when a curve within the cap held, in *best.
bool SearchKnots(const TrialFit& fit, const std::function<std::vector<double>(int)>& density,
  int dominantCount, int cap, Candidate* best)
{
  const int order = fit.Order;
  const bool closed = fit.Closed;
  bool found = false;
  // 1. error-driven knots (the refinement of Piegl and Tiller's error-bounded approximation):
  // from a fifth of the dominant points on the density's knots, a knot in every span where the
  // curve is beyond the tolerance (at the mean of the places where it is, kept a quarter span
  // from the span's ends), refitted until it holds or reaches the cap
  const int start = std::min(cap, std::max(order, dominantCount / 5));
  int lo = order - 1; // the density's count below which nothing was found to hold
  std::vector<double> tau = density(start);
  for (int round = 0; round < 200; ++round)
  {
    const int N = closed ? int(tau.size()) : int(tau.size()) + order;
    if (N > cap)
    {
      break;
    }
    std::vector<double> failing;
    Candidate candidate;
    if (fit(tau, &candidate, &failing))
    {
      *best = std::move(candidate);
      found = true;
      break;
    }
    if (round == 0)
    {
      lo = N;
    }
    const std::vector<double> added = KnotsForFailures(tau, std::move(failing), closed, N, cap);
    if (added.empty())
    {
      break;
    }
    tau.insert(tau.end(), added.begin(), added.end());
    std::sort(tau.begin(), tau.end());
  }
  if (!found)
  {
    // the cap itself, on the density's knots
    Candidate candidate;
    if (fit(density(cap), &candidate, nullptr))
    {
      *best = std::move(candidate);
      found = true;
    }
  }
  // 2. the density's knots alone may hold with fewer (a smooth curve, far above the noise):
  // bisection between the first count that failed and the count found
  int high = found ? best->Count : lo;
  while (found && high - lo > 1)
  {
    const int mid = (lo + high) / 2;
    Candidate candidate;
    if (fit(density(mid), &candidate, nullptr))
    {
      high = mid;
      *best = std::move(candidate);
    }
    else
    {
      lo = mid;
    }
  }
  if (found)
  {
    RemoveKnots(fit, best);
  }
  return found;
}

// No curve of the order within the cap (a chain noisier than the tolerance), or, at order 2, the
// dominant points themselves are fewer: the order-2 curve through the dominant points of
// Douglas–Peucker at the tolerance, within it both ways (see DouglasPeucker), knots at their own
// chord-length parameters. Reported: Result::Fallback (set by the caller).
void DominantPolygon(const Chain& input, std::vector<int> dominant, bool closed,
  NurbsParameterization parameterization, double polygonError, NurbsFitResult* result,
  std::vector<double>* e)
{
  Chain kept;
  for (int k : dominant)
  {
    kept.X.push_back(input.X[std::size_t(k)]);
    kept.Y.push_back(input.Y[std::size_t(k)]);
  }
  if (closed && kept.Size() < 3)
  {
    // a closed chain along a line and back: a third vertex, between the two
    const int k = dominant[1] / 2 > 0 ? dominant[1] / 2 : (dominant[1] + input.Size()) / 2;
    dominant.insert(dominant.begin() + (k < dominant[1] ? 1 : 2), k);
    kept = Chain();
    for (int j : dominant)
    {
      kept.X.push_back(input.X[std::size_t(j)]);
      kept.Y.push_back(input.Y[std::size_t(j)]);
    }
  }
  const int m = kept.Size();
  const std::vector<double> t = Parameters(kept, closed, parameterization, 0.0, 1.0);
  std::vector<double> control, U;
  for (int i = 0; i < m; ++i)
  {
    control.push_back(kept.X[i]);
    control.push_back(kept.Y[i]);
  }
  if (closed)
  {
    control.push_back(kept.X[0]); // the wrapped control point
    control.push_back(kept.Y[0]);
    U.push_back(t[m - 1] - 1.0);
    U.insert(U.end(), t.begin(), t.end());
    U.push_back(1.0);
    U.push_back(1.0 + t[1]);
  }
  else
  {
    U.push_back(t[0]);
    U.insert(U.end(), t.begin(), t.end());
    U.push_back(t[m - 1]);
  }
  result->Curve = NurbsCurve(2, 2, U, control, {}, closed);
  result->Order = 2;
  // every chain point's distance to the polygon: from Douglas–Peucker's chords
  e->assign(std::size_t(input.Size()), 0.0);
  for (std::size_t k = 0; k + 1 < dominant.size() + (closed ? 1 : 0); ++k)
  {
    const int a = dominant[k];
    const int b = k + 1 < dominant.size() ? dominant[k + 1] : input.Size();
    const int bb = b == input.Size() ? 0 : b;
    const double ax = input.X[a], ay = input.Y[a];
    const double dx = input.X[bb] - ax, dy = input.Y[bb] - ay;
    const double l2 = dx * dx + dy * dy;
    for (int i = a + 1; i < b; ++i)
    {
      const double tt = l2 > 0
        ? std::min(1.0, std::max(0.0, ((input.X[i] - ax) * dx + (input.Y[i] - ay) * dy) / l2))
        : 0;
      (*e)[std::size_t(i)] = std::hypot(input.X[i] - ax - tt * dx, input.Y[i] - ay - tt * dy);
    }
  }
  // the chords are within the dropped points' largest distance of the polyline (see
  // DouglasPeucker): that bound is the curve → polyline error
  result->CurveToPolylineError = polygonError;
}

// Tolerance mode: knots that follow the curve (a density from the dominant points) and the
// fewest control points whose curve is within the tolerance both ways; never more control
// points than input points. `where`: each input point's index in the densified chain c.
void FitTolerance(const Chain& input, const Chain& c, const std::vector<int>& where, bool closed,
  const NurbsFitParameters& parameters, int order, const std::vector<double>& unit,
  NurbsFitResult* result, std::vector<double>* e)
{
  const int p = order - 1;
  const double tolerance = parameters.Tolerance;
  double polygonError = 0;
  std::vector<int> dominant = DouglasPeucker(input, closed, tolerance, &polygonError);
  std::vector<double> q;
  for (int k : dominant)
  {
    q.push_back(unit[std::size_t(where[std::size_t(k)])]);
  }
  const int cap = std::max(order, std::min(parameters.MaximumControlPoints, input.Size() - 1));
  std::vector<double> s = unit;
  if (!closed)
  {
    s.back() = 1.0;
  }
  const TrialFit fit{ c, s, order, closed, tolerance };
  // the knot density: the dominant points' at order 2, a pilot fit's (uniform knots, half the
  // dominant points) at higher orders
  std::vector<double> sides = q, weights;
  if (order == 2 || order == c.Size())
  {
    weights = DominantDensity(&sides, order, closed);
  }
  else
  {
    const int pilotCount = std::min(cap, std::max(order + 1, int(dominant.size()) / 2));
    const int pilotSpans = closed ? pilotCount : pilotCount - p;
    std::vector<double> uniform;
    for (int k = closed ? 0 : 1; k < pilotSpans; ++k)
    {
      uniform.push_back(double(k) / pilotSpans);
    }
    const NurbsCurve pilot =
      Solve(c, s, KnotsFromBreakpoints(uniform, order, closed), order, pilotCount, closed);
    weights = PilotDensity(pilot, closed, &sides);
  }
  const std::function<std::vector<double>(int)> density = [&](int N)
  { return Equidistribute(sides, weights, closed, closed ? N : N - p); };
  Candidate best;
  bool found = false;
  int hi = -1; // holds
  if (order == c.Size())
  {
    found = fit(density(order), &best, nullptr);
    hi = order;
  }
  else
  {
    found = SearchKnots(fit, density, int(dominant.size()), cap, &best);
    hi = found ? best.Count : -1;
  }
  const bool polygonIsFewer = order == 2 && found && int(dominant.size()) < hi;
  if (!found || polygonIsFewer)
  {
    DominantPolygon(input, dominant, closed, parameters.Parameterization, polygonError, result, e);
    result->Fallback = !found;
  }
  else
  {
    result->Curve = std::move(best.Curve);
    *e = std::move(best.Errors);
    s = std::move(best.Params);
    // (the bound of CurveToPolyline takes the deviations at the chain's parameters)
    result->CurveToPolylineError = CurveToPolyline(c, closed, s, result->Curve.GetKnots(),
      result->Curve.GetControlPoints(), order, 1.0, *e, 0.0, false);
    SharpenLargest(result->Curve, c, s, 1.0, e);
  }
}
} // namespace

NurbsFitResult FitNurbs(
  const double* xy, int count, bool closed, const NurbsFitParameters& parameters)
{
  const Chain input = CleanInput(xy, count, closed, parameters);
  std::vector<int> where(input.Size());
  for (int i = 0; i < input.Size(); ++i)
  {
    where[i] = i;
  }
  // Below 0.1 px the polyline's own sides matter as much as its points (a pixel step of a
  // 40 px radius already bows 0.005 px from its chord): every side gets points at most ½ px
  // apart, so the least squares follow the polyline, not only its vertices.
  const Chain c = input.Size() > 2
    ? Densify(input, closed, &where,
        parameters.Mode == NurbsFitMode::Tolerance && parameters.Tolerance < 0.1)
    : input;
  NurbsFitResult result;
  const int order = std::min(parameters.Order, c.Size());
  result.Order = order;
  const double tolerance = parameters.Tolerance;
  result.NoiseLevel = NoiseLevel(input, closed);
  result.ToleranceBelowNoise = tolerance < result.NoiseLevel;

  // §3.1.1: the control-point count from a polygonal approximation at the tolerance.
  std::vector<cv::Point2f> polyline(c.Size());
  for (int i = 0; i < c.Size(); ++i)
  {
    polyline[i] = cv::Point2f(float(c.X[i]), float(c.Y[i]));
  }
  std::vector<cv::Point2f> polygon;
  cv::approxPolyDP(polyline, polygon, tolerance, closed);
  result.PolygonControlPoints = int(polygon.size());
  // the chain's normalised chord (or centripetal) parameters in [0, 1), computed once
  const std::vector<double> unit = Parameters(c, closed, parameters.Parameterization, 0.0, 1.0);
  std::vector<double> e;
  if (parameters.Mode == NurbsFitMode::FixedCount)
  {
    FitFixedCount(c, closed, parameters, order, int(polygon.size()), unit, &result, &e);
  }
  else
  {
    FitTolerance(input, c, where, closed, parameters, order, unit, &result, &e);
  }
  double sum = 0;
  result.MaxError = 0;
  for (double v : e)
  {
    result.MaxError = std::max(result.MaxError, v);
    sum += v * v;
  }
  result.RmsError = std::sqrt(sum / double(e.size()));
  result.HausdorffError = std::max(result.MaxError, result.CurveToPolylineError);
  result.WithinTolerance = result.HausdorffError <= tolerance;
  return result;
}

} // namespace monocle
