// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NurbsCurve.h
 * @brief §3 of the paper: the NURBS curve every traced edge becomes, and its fitting.
 *
 * Numeric contract
 * ----------------
 * A NurbsCurve of order d (degree d − 1, 2 ≤ d ≤ N) has N control points of Dimension 2 or 3
 * coordinates, N weights (1 unless set) and N + d knots u_0 ≤ … ≤ u_{N+d−1} (the paper's
 * notation, §3.1). It is defined on [u_{d−1}, u_N]:
 *   P(u) = Σ w_k B_{k,d}(u) p_k / Σ w_k B_{k,d}(u)   (Cox–de Boor basis, de Boor evaluation).
 * A closed curve is stored unclamped and periodic: its last d − 1 control points repeat its first
 * d − 1 and its knots are periodic (u_{k+M} − u_k the same for every k, M the distinct control
 * points; uniform in the fit's FixedCount mode), so the curve and its first d − 2 derivatives
 * have no seam at u_{d−1} ≡ u_N.
 *
 * Fitting (§3.1): a chain of n points (pixels, in order) becomes a NURBS with unit weights. The
 * chain is a polyline: where consecutive points are more than 1.5 px apart (a drawn curve's
 * clicks) points at most 1 px apart (at most 32 per gap) are put along the segment between them
 * first (chains of two points excepted), so the curve follows the drawn segments, never only their
 * end points; the errors below are over those points too.
 *   1. the control-point count N is the vertex count of cv::approxPolyDP at Tolerance (§3.1.1),
 *      at least d (and at least d for a closed curve's distinct points);
 *   2. knots: open curves clamped uniform — u_0 = … = u_{d−1} = 0, u_k = k − d + 1, u_N = … =
 *      N − d + 1 (§3.1.2); closed curves periodic uniform u_k = k;
 *   3. parameters s_i by chord length (or centripetal, √ of the chord), mapped onto the whole
 *      domain [u_{d−1}, u_N]: s_i = u_{d−1} + (u_N − u_{d−1}) S_i / S_{n−1}. The paper prints
 *      the normaliser as the sum of all S_i, which does not make the parameters span the domain;
 *      the total length S_{n−1} does, and is what is implemented;
 *   4. control points by linear least squares, Σ_i |P(s_i) − c_i|², through a sparse banded
 *      normal matrix (Eigen's SimplicialLDLT), never a dense inverse. Open curves pass through
 *      their first and last chain points (§3.1.2: they are control points).
 * Tolerance mode (beyond the paper) bounds the two-sided (Hausdorff) distance between the curve
 * and the chain's polyline by Tolerance, and reports both halves:
 *   - points → curve (MaxError, RmsError): for every chain point an upper bound of its distance
 *     to the curve — |P(s_i) − c_i|, sharpened by Gauss–Newton steps towards its nearest curve
 *     point where it matters; never less than the true distance;
 *   - curve → polyline (CurveToPolylineError): per interval [s_i, s_{i+1}] between consecutive
 *     chain points, the smaller of a bound (max(e_i, e_{i+1}) + (s_{i+1} − s_i)² max|C''| / 8,
 *     orders ≥ 3, e the deviations |P(s) − c|) and the distance of samples at most 0.5 px apart
 *     along the polyline to its nearby segments; a fit is accepted with this at most
 *     0.99 Tolerance (1 % kept for what lies between samples);
 *   HausdorffError = max of the two; WithinTolerance says HausdorffError ≤ Tolerance.
 * The knots follow the curve: a pilot fit (uniform knots, half the dominant points — the
 * vertices of Douglas–Peucker at Tolerance) gives a knot density |C'''|^(1/3) (from the jumps of
 * C'' at its knots; at order 2, the dominant points' spacing). The search is (a) error-driven
 * knot insertion from a fifth of the dominant points on that density — a knot in every span
 * where the curve is beyond the tolerance, at the mean of its failing parameters — until the fit
 * holds, then (b) bisection for fewer control points on the density's knots alone, then (c) knot
 * removal: up to eight of the result's interior knots taken out in turn, each kept out when the
 * refit still holds. Every fit is least squares after one parameter correction (each inner
 * point's parameter moved to its projection on a first fit). Open curves have clamped knots in
 * [0, 1]; closed curves periodic knots (u_{k+M} = u_k + 1), so they have no seam. The count is
 * capped at MaximumControlPoints and at one less than the chain's input points: never more
 * control points than input points.
 * When no curve of the order within that cap holds the tolerance (a tolerance below the chain's
 * noise), the result is the order-2 polygon of the dominant points (Douglas–Peucker in double
 * precision with point-to-segment distances: every input point within Tolerance of it and, by
 * the continuity of the projection onto each side, every side within it of the polyline), with
 * Result::Fallback set and Result::Order 2; at order 2 that polygon is also taken when it has
 * fewer vertices than the fit found. NoiseLevel estimates the input's own noise: the RMS
 * distance of each input point to the chord of its two neighbours, / √1.5 (the deviation σ of
 * independent noise); ToleranceBelowNoise = Tolerance < NoiseLevel.
 * FixedCount mode is the paper's method alone (steps 1–4, uniform knots), with both halves of
 * its errors reported the same way (it does not bound them).
 *
 * Degenerate chains: fewer than two distinct points → NurbsError; fewer points than the order →
 * the order is lowered to the point count (two points give a straight segment, order 2) and
 * Result::Order says so; repeated consecutive points are dropped before fitting. Never NaN
 * control points: a singular system raises NurbsError.
 */
#ifndef monocle_NurbsCurve_h
#define monocle_NurbsCurve_h

#include <stdexcept>
#include <string>
#include <vector>

namespace monocle
{

class NurbsError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class NurbsCurve
{
public:
  NurbsCurve() = default;
  /// Throws NurbsError unless the sizes and knots are consistent (see the contract).
  NurbsCurve(int order, int dimension, std::vector<double> knots, std::vector<double> controlPoints,
    std::vector<double> weights = {}, bool closed = false);

  int GetOrder() const { return this->Order; }
  int GetDimension() const { return this->Dimension; }
  int GetNumberOfControlPoints() const { return int(this->Weights.size()); }
  bool IsClosed() const { return this->Closed; }
  const std::vector<double>& GetKnots() const { return this->Knots; }
  const std::vector<double>& GetControlPoints() const { return this->ControlPoints; }
  const std::vector<double>& GetWeights() const { return this->Weights; }
  /// The domain [u_{d−1}, u_N].
  double GetFirstParameter() const { return this->Knots[this->Order - 1]; }
  double GetLastParameter() const { return this->Knots[this->GetNumberOfControlPoints()]; }

  /// Position (derivatives = 0), first and second derivatives at u (clamped to the domain; a
  /// closed curve wraps u into it). `out` receives (derivatives + 1) × Dimension values.
  void Evaluate(double u, int derivatives, double* out) const;
  /// Convenience: the position at u (Dimension values).
  std::vector<double> Point(double u) const;

  /// Arc length between two parameters (Gauss–Legendre, 8 nodes per knot span).
  double ArcLength(double u0, double u1) const;
  double ArcLength() const
  {
    return this->ArcLength(this->GetFirstParameter(), this->GetLastParameter());
  }

  /// The parameter of the curve point nearest to `point` (Dimension values): every knot span is
  /// sampled on its own, both ends included (16 samples, plus one per unit of the span's
  /// control-polygon length, at most 4096), then Newton steps run on each side of every local
  /// minimum of a span's samples (kept between that sample and its neighbour), so a minimum at a
  /// knot where the curve has a corner is found too; *distance receives that distance.
  double ClosestParameter(const double* point, double* distance = nullptr) const;

  /// 2-D curves: every parameter where the curve crosses the line through `point` with
  /// `direction` (zero crossings of (P(u) − point) × direction, bracketed per span, refined by
  /// bisection to 1e-12 of the span), in increasing order.
  std::vector<double> IntersectLine(const double point[2], const double direction[2]) const;

private:
  int FindSpan(double u) const;
  double Wrap(double u) const;

  int Order = 2;
  int Dimension = 2;
  bool Closed = false;
  std::vector<double> Knots;
  std::vector<double> ControlPoints;
  std::vector<double> Weights;
};

/// How the control-point count is chosen.
enum class NurbsFitMode
{
  Tolerance = 0, ///< HausdorffError ≤ Tolerance with as few control points as found
  FixedCount = 1 ///< the paper: the polygonal-approximation count, errors reported
};

enum class NurbsParameterization
{
  ChordLength = 0,
  Centripetal = 1
};

struct NurbsFitParameters
{
  int Order = 3;          ///< d, 2..10 (the paper uses 3)
  double Tolerance = 0.5; ///< pixels (tolerance mode: bounds the two-sided distance)
  NurbsFitMode Mode = NurbsFitMode::Tolerance;
  NurbsParameterization Parameterization = NurbsParameterization::ChordLength;
  int MaximumControlPoints = 100000;
};

struct NurbsFitResult
{
  NurbsCurve Curve;
  double MaxError = 0; ///< points → curve: max distance of a chain point to the curve, pixels
  double RmsError = 0; ///< root-mean-square of those distances
  /// curve → polyline: max distance of a curve point to the chain's polyline (sampled, see the
  /// contract), pixels
  double CurveToPolylineError = 0;
  double HausdorffError = 0;    ///< max(MaxError, CurveToPolylineError): the two-sided distance
  bool WithinTolerance = false; ///< HausdorffError ≤ Tolerance
  int PolygonControlPoints = 0; ///< the paper's count (§3.1.1)
  int Order = 0;                ///< the order used (lowered for very short chains, 2 in a fallback)
  bool Fallback = false;        ///< tolerance mode: no curve of the order within the cap held
                                ///< the tolerance; the result is the order-2 dominant-point polygon
  double NoiseLevel = 0;        ///< the input's own noise estimate, pixels (see the contract)
  bool ToleranceBelowNoise = false; ///< Tolerance < NoiseLevel
};

/// §3: fits `xy` (count x y pairs, in chain order; closed if `closed`). Throws NurbsError.
NurbsFitResult FitNurbs(
  const double* xy, int count, bool closed, const NurbsFitParameters& parameters);

/**
 * §3.1.3 alone: the least-squares control points of an open, clamped curve of the given order
 * and knots (N + order values, N ≥ order) through `count` points at the given parameters (inside
 * the domain). The first and last points become the end control points. Throws NurbsError.
 */
NurbsCurve FitNurbsToParameters(
  const double* xy, const double* u, int count, const std::vector<double>& knots, int order);

} // namespace monocle

#endif
