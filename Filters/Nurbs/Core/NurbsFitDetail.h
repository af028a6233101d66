// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NurbsFitDetail.h
 * @brief Internal to Monocle::Core (not installed): the pieces of FitNurbs shared between its
 * files — NurbsSolve.cxx (parameters, least squares, densifying), NurbsTwoSided.cxx (the two
 * halves of the two-sided error, the parameter correction), NurbsKnots.cxx (dominant points,
 * knot densities, knot vectors) and NurbsFit.cxx (the search). The contract is in NurbsCurve.h;
 * each function's own is at its definition.
 */
#ifndef monocle_NurbsFitDetail_h
#define monocle_NurbsFitDetail_h

#include "NurbsCurve.h"

#include <vector>

namespace monocle
{
namespace nurbs_detail
{
struct Chain
{
  std::vector<double> X, Y;
  int Size() const { return int(X.size()); }
};

// NurbsSolve.cxx
std::vector<double> Parameters(
  const Chain& c, bool closed, NurbsParameterization kind, double first, double span);
NurbsCurve Solve(const Chain& c, const std::vector<double>& s, const std::vector<double>& knots,
  int order, int distinct, bool closed, std::vector<double>* deviations = nullptr);
std::vector<double> UniformKnots(int order, int distinct, bool closed);
Chain Densify(const Chain& c, bool closed, std::vector<int>* where, bool fine);

// NurbsTwoSided.cxx
double CurveToPolyline(const Chain& c, bool closed, const std::vector<double>& s,
  const std::vector<double>& knots, const std::vector<double>& control, int order, double end,
  const std::vector<double>& e, double limit, bool stop, std::vector<double>* failing = nullptr);
void CorrectParameters(const Chain& c, const std::vector<double>& knots,
  const std::vector<double>& control, int order, bool closed, std::vector<double>* parameters);
double PointDistance(const NurbsCurve& curve, const Chain& c, const std::vector<double>& s, int i,
  double deviation, double limit, double end, double giveUp = 0, int steps = 6);
void SharpenLargest(const NurbsCurve& curve, const Chain& c, const std::vector<double>& s,
  double end, std::vector<double>* e);

// NurbsKnots.cxx
std::vector<int> DouglasPeucker(const Chain& c, bool closed, double tolerance, double* error);
std::vector<double> Equidistribute(
  const std::vector<double>& q, const std::vector<double>& density, bool closed, int spans);
std::vector<double> DominantDensity(std::vector<double>* q, int order, bool closed);
std::vector<double> PilotDensity(const NurbsCurve& pilot, bool closed, std::vector<double>* q);
std::vector<double> KnotsFromBreakpoints(const std::vector<double>& tau, int order, bool closed);
} // namespace nurbs_detail
} // namespace monocle

#endif
