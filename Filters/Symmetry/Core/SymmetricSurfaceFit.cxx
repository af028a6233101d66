// SPDX-License-Identifier: BSD-3-Clause
// §4.2.3 of François & Medioni: a surface through the points of its curves whose depth is known,
// the points without a visible partner put onto it, and its refit with the occluded points the
// mirrors add. Beyond the paper: depth propagates from surface to surface (rounds), and the fit
// is weighted and robust.
#include "SymmetricSurfacesInternal.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

namespace monocle
{
namespace symmetry
{
namespace
{
/// The least-squares system of one surface in centred and scaled coordinates:
/// z − offset(x, y) = Σ c_k φ_k(x', y'), x' = (x − cx) / scale.
struct SurfaceSystem
{
  SurfaceSystem(const std::vector<Known>& known_, SurfaceModel model_, const Plane& plane_)
    : known(known_)
    , model(model_)
    , plane(plane_)
    , n(plane_.Normal())
  {
  }

  /// The design row φ and target of one point.
  void row(const Known& p, double* phi, double& target) const
  {
    const double x = (p.X - cx) / scale, y = (p.Y - cy) / scale;
    switch (model)
    {
      case SurfaceModel::Quadric:
        phi[0] = x * x, phi[1] = x * y, phi[2] = y * y, phi[3] = x, phi[4] = y, phi[5] = 1;
        target = p.Z;
        break;
      case SurfaceModel::Plane:
        phi[0] = x, phi[1] = y, phi[2] = 1;
        target = p.Z;
        break;
      case SurfaceModel::AcrossPlane:
        // z = cot α (s·p) + λ (s⊥·p) + c: the normal (−∂z/∂x, −∂z/∂y, 1) is ⟂ n
        phi[0] = across[0] * x + across[1] * y, phi[1] = 1;
        target = p.Z - cot * (plane.S[0] * p.X + plane.S[1] * p.Y);
        break;
      case SurfaceModel::Parallel:
        // n·X = d: z = (d − n_x x − n_y y) / n_z
        phi[0] = 1 / n[2];
        target = p.Z + (n[0] * p.X + n[1] * p.Y) / n[2];
        break;
    }
  }

  /// Centre, scale and the model's unknowns; the weights start at the points' own.
  void Frame()
  {
    for (const Known& p : known)
    {
      cx += p.X;
      cy += p.Y;
    }
    cx /= double(std::max<std::size_t>(1, known.size()));
    cy /= double(std::max<std::size_t>(1, known.size()));
    for (const Known& p : known)
    {
      scale = std::max(scale, std::max(std::fabs(p.X - cx), std::fabs(p.Y - cy)));
      total += p.W;
    }
    across = { -plane.S[1], plane.S[0] };
    cot = plane.CosA / plane.SinA;
    unknowns = model == SurfaceModel::Quadric ? 6
      : model == SurfaceModel::Plane          ? 3
      : model == SurfaceModel::AcrossPlane    ? 2
                                              : 1;
    weights.resize(known.size());
    for (std::size_t k = 0; k < known.size(); ++k)
    {
      weights[k] = known[k].W;
    }
  }

  /// Whether the points fix the model: enough of them, and spread off one image line (for
  /// AcrossPlane: off one line along s).
  bool Spread() const
  {
    bool ok = int(known.size()) >= unknowns && total > 0;
    if (ok && (model == SurfaceModel::Plane || model == SurfaceModel::Quadric))
    {
      // points on (or within a pixel of) one image line leave the tilt about that line to noise:
      // a fitted curve's wiggles would pass the rank test and give a silently wrong surface
      double sxx = 0, sxy = 0, syy = 0;
      for (const Known& p : known)
      {
        sxx += (p.X - cx) * (p.X - cx) / double(known.size());
        sxy += (p.X - cx) * (p.Y - cy) / double(known.size());
        syy += (p.Y - cy) * (p.Y - cy) / double(known.size());
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(
        (Eigen::Matrix2d() << sxx, sxy, sxy, syy).finished());
      const Eigen::Vector2d minorAxis = eigen.eigenvectors().col(0);
      const double major = std::sqrt(std::max(0.0, eigen.eigenvalues()[1]));
      double off = 0;
      for (const Known& p : known)
      {
        off = std::max(off, std::fabs(minorAxis[0] * (p.X - cx) + minorAxis[1] * (p.Y - cy)));
      }
      ok = off >= std::max(1.0, 0.02 * major);
    }
    if (ok && model == SurfaceModel::AcrossPlane)
    {
      double lo = 1e300, hi = -1e300;
      for (const Known& p : known)
      {
        const double u = across[0] * p.X + across[1] * p.Y;
        lo = std::min(lo, u);
        hi = std::max(hi, u);
      }
      ok = hi - lo >= 1.0;
    }
    return ok;
  }

  /// The weighted least-squares solution into c; false when rank-deficient or not finite.
  bool solve()
  {
    Eigen::MatrixXd A(long(known.size()), unknowns);
    Eigen::VectorXd z(long(known.size()));
    double phi[6], target = 0;
    for (std::size_t k = 0; k < known.size(); ++k)
    {
      row(known[k], phi, target);
      const double w = std::sqrt(weights[k]);
      for (int u = 0; u < unknowns; ++u)
      {
        A(long(k), u) = w * phi[u];
      }
      z[long(k)] = w * target;
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
    qr.setThreshold(1e-9);
    qr.compute(A);
    if (qr.rank() != unknowns)
    {
      return false;
    }
    c = qr.solve(z);
    return c.allFinite();
  }

  /// Tukey's biweight on the residuals, five reweightings (see FitSurface).
  void Reweight()
  {
    for (int iteration = 0; iteration < 5 && int(known.size()) > 2 * unknowns; ++iteration)
    {
      std::vector<double> r(known.size()), magnitude(known.size());
      double phi[6], target = 0;
      for (std::size_t k = 0; k < known.size(); ++k)
      {
        row(known[k], phi, target);
        double value = 0;
        for (int u = 0; u < unknowns; ++u)
        {
          value += phi[u] * c[u];
        }
        r[k] = target - value;
        magnitude[k] = std::fabs(r[k]);
      }
      // the median residual (nth_element: linear, the fits run for every surface and round)
      auto middle = magnitude.begin() + long(magnitude.size() / 2);
      std::nth_element(magnitude.begin(), middle, magnitude.end());
      const double median = *middle;
      const double sigma = 1.4826 * median;
      if (!(sigma > 1e-9 * scale))
      {
        break; // an exact fit: nothing to reject
      }
      const double cut = 4.685 * sigma;
      const std::vector<double> previous = weights;
      for (std::size_t k = 0; k < known.size(); ++k)
      {
        const double u = r[k] / cut;
        weights[k] = std::fabs(u) < 1 ? known[k].W * (1 - u * u) * (1 - u * u) : 0.0;
      }
      const Eigen::VectorXd kept = c;
      if (!solve())
      {
        weights = previous; // the inliers alone do not fix it: keep the last fit
        c = kept;
        break;
      }
    }
  }

  /// The solution back in image coordinates.
  SurfaceFit ToImage() const
  {
    SurfaceFit fit;
    switch (model)
    {
      case SurfaceModel::Quadric:
      {
        const double a = c[0] / (scale * scale), b = c[1] / (scale * scale);
        const double d = c[2] / (scale * scale), e = c[3] / scale, g = c[4] / scale;
        fit.C = { a, b, d, e - 2 * a * cx - b * cy, g - 2 * d * cy - b * cx,
          c[5] - e * cx - g * cy + a * cx * cx + b * cx * cy + d * cy * cy };
        break;
      }
      case SurfaceModel::Plane:
      {
        const double e = c[0] / scale, g = c[1] / scale;
        fit.C = { 0, 0, 0, e, g, c[2] - e * cx - g * cy };
        break;
      }
      case SurfaceModel::AcrossPlane:
      {
        const double l = c[0] / scale;
        fit.C = { 0, 0, 0, cot * plane.S[0] + l * across[0], cot * plane.S[1] + l * across[1],
          c[1] - l * (across[0] * cx + across[1] * cy) };
        break;
      }
      case SurfaceModel::Parallel:
        fit.C = { 0, 0, 0, -n[0] / n[2], -n[1] / n[2], c[0] / n[2] };
        break;
    }
    return fit;
  }

  const std::vector<Known>& known;
  const SurfaceModel model;
  const Plane& plane;
  const P3 n;
  double cx = 0, cy = 0, scale = 1, total = 0;
  P2 across{};
  double cot = 0;
  int unknowns = 1;
  std::vector<double> weights;
  Eigen::VectorXd c;
};
} // namespace

/// Weighted least squares (Eigen) through `known` in centred and scaled coordinates, then —
/// beyond the paper, for hand-placed corners — Tukey's biweight on the residuals (scale: 1.4826 ×
/// their median), five reweightings: a few points off the others' surface (the ends of
/// an edge drawn from a corner clicked a pixel off) stop pulling it. Refuses too few points, or
/// points that do not fix the model: within a pixel (or 2 % of their extent) of one image line
/// (for AcrossPlane: of one line along s), or a rank-deficient system.
SurfaceFit FitSurface(
  const std::vector<Known>& known, SurfaceModel model, const Plane& plane, int id, bool robust)
{
  if (model == SurfaceModel::Parallel)
  {
    if (known.empty())
    {
      throw SymmetryError("surface " + std::to_string(id) +
        " (parallel to the symmetry plane) has no point of known depth: it needs a symmetric "
        "curve whose partner is visible, a curve on the symmetry plane, or a curve or corner it "
        "shares with a surface whose depth is known");
    }
  }
  SurfaceSystem system(known, model, plane);
  system.Frame();
  const bool ok = system.Spread() && system.solve();
  if (!ok)
  {
    throw SymmetryError("surface " + std::to_string(id) + " has " + std::to_string(known.size()) +
      " points of known depth, not " +
      (model == SurfaceModel::Quadric          ? "six spread out"
          : model == SurfaceModel::AcrossPlane ? "two off one line along the symmetry direction"
                                               : "three off one line") +
      ": it needs symmetric curves whose partners are visible, a curve on the symmetry plane "
      "(its own partner), or curves and corners it shares with surfaces whose depth is known" +
      (model == SurfaceModel::Plane ? " (a side parallel to the symmetry plane: model parallel)"
                                    : ""));
  }
  if (robust)
  {
    system.Reweight();
  }
  return system.ToImage();
}

SurfaceModel Reconstruction::modelOf(std::size_t f) const
{
  return surfaces[f].Parallel ? SurfaceModel::Parallel
    : surfaces[f].Quadric     ? SurfaceModel::Quadric
    : across[f]               ? SurfaceModel::AcrossPlane
                              : SurfaceModel::Plane;
}

/// The depth the fitted surfaces other than `f` give a point of curve c (NaN: none).
double Reconstruction::neighbourDepth(int c, std::size_t f, const P2& p,
  const std::vector<SurfaceFit>& from, const std::vector<bool>& done) const
{
  double sum = 0;
  int count = 0;
  for (std::size_t g = 0; g < surfaces.size(); ++g)
  {
    if (g != f && done[g] && members[g].count(c))
    {
      sum += from[g].Depth(p[0], p[1]);
      ++count;
    }
  }
  return count ? sum / count : std::nan("");
}

/// The depth the fitted surfaces other than `f`, and the paired ends of curves not bounding `f`,
/// give a corner (NaN: none).
double Reconstruction::cornerDepth(int corner, std::size_t f, const std::vector<SurfaceFit>& from,
  const std::vector<bool>& done) const
{
  double sum = 0;
  int count = 0;
  const P2& x = cornerImage[std::size_t(corner)];
  for (std::size_t g = 0; g < surfaces.size(); ++g)
  {
    if (g != f && done[g] && surfaceCorners[g].count(corner))
    {
      sum += from[g].Depth(x[0], x[1]);
      ++count;
    }
  }
  for (int c : cornerCurves[std::size_t(corner)])
  {
    // a paired end of a curve that does not bound f
    const std::size_t k =
      cornerOf[std::size_t(c)][0] == corner ? 0 : depth[std::size_t(c)].size() - 1;
    if ((f >= surfaces.size() || !members[f].count(c)) &&
      source[std::size_t(c)][k] == SymmetricPoint::Paired)
    {
      sum += depth[std::size_t(c)][k];
      ++count;
    }
  }
  return count ? sum / count : std::nan("");
}

/// The points of known depth of surface f: its paired points, the points and corners its
/// neighbours fix, and withOccluded, the mirrors of its partners' unpaired points (§4.2.3).
std::vector<Known> Reconstruction::collect(std::size_t f, const std::vector<SurfaceFit>& from,
  const std::vector<bool>& done, bool withOccluded) const
{
  std::vector<Known> known;
  for (int c : surfaces[f].Curves)
  {
    for (std::size_t k = 0; k < samples[std::size_t(c)].Points.size(); ++k)
    {
      const P2& p = point(c, k);
      if (source[std::size_t(c)][k] == SymmetricPoint::Paired)
      {
        // a quadric needs its curvature evidence where the edges run along s (a barrel's
        // crown): it takes every paired point at full weight
        known.push_back({ p[0], p[1], depth[std::size_t(c)][k],
          surfaces[f].Quadric ? 1.0 : weight[std::size_t(c)][k] });
      }
      else
      {
        const double z = neighbourDepth(c, f, p, from, done);
        if (!std::isnan(z))
        {
          known.push_back({ p[0], p[1], z, 1.0 });
        }
      }
    }
    const int j = partnerOf(c);
    if (!withOccluded || !paired(c))
    {
      continue;
    }
    // the mirrors of the partner's points that have no visible partner (§4.2.3)
    for (std::size_t k = 0; k < samples[std::size_t(j)].Points.size(); ++k)
    {
      if (source[std::size_t(j)][k] != SymmetricPoint::Paired)
      {
        const P2& q = point(j, k);
        const double z = neighbourDepth(j, surfaces.size(), q, from, done);
        if (!std::isnan(z))
        {
          const P3 x = plane.Mirror({ q[0], q[1], z });
          known.push_back({ x[0], x[1], x[2], 1.0 });
        }
      }
    }
  }
  for (int corner : surfaceCorners[f])
  {
    const double z = cornerDepth(corner, f, from, done);
    if (!std::isnan(z))
    {
      const P2& x = cornerImage[std::size_t(corner)];
      known.push_back({ x[0], x[1], z, 1.0 });
    }
  }
  return known;
}

void Reconstruction::FitSurfaces()
{
  // §4.2.3 surfaces, beyond the paper's one surface at a time: depth propagates from surface to
  // surface through the curves and corners they share (a roof takes the eave's depths from the
  // wall under it), in rounds; every surface fitted in a round uses what the previous rounds
  // knew, so the order of the surfaces does not matter
  fits.assign(surfaces.size(), SurfaceFit{});
  fitted.assign(surfaces.size(), false);
  for (bool progress = true; progress;)
  {
    progress = false;
    const std::vector<SurfaceFit> before = fits;
    const std::vector<bool> doneBefore = fitted;
    for (std::size_t f = 0; f < surfaces.size(); ++f)
    {
      if (doneBefore[f])
      {
        continue;
      }
      try
      {
        fits[f] = FitSurface(collect(f, before, doneBefore, false), modelOf(f), plane,
          surfaces[f].Id, parameters.RobustFit);
        fitted[f] = true;
        progress = true;
      }
      catch (const SymmetryError&)
      {
        // not yet: perhaps after its neighbours
      }
    }
  }
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    if (!fitted[f])
    {
      // the error of the first surface that could not be fitted, in its own words
      FitSurface(
        collect(f, fits, fitted, false), modelOf(f), plane, surfaces[f].Id, parameters.RobustFit);
    }
  }
  {
    // refitted with the occluded points the mirrors add to their curves (§4.2.3)
    const std::vector<SurfaceFit> before = fits;
    for (std::size_t f = 0; f < surfaces.size(); ++f)
    {
      fits[f] = FitSurface(
        collect(f, before, fitted, true), modelOf(f), plane, surfaces[f].Id, parameters.RobustFit);
    }
  }
}

void Reconstruction::DepthsOnSurfaces()
{
  // every point without a visible partner: on its surfaces (the mean where a curve bounds several)
  for (int c = 0; c < n; ++c)
  {
    for (std::size_t k = 0; k < samples[std::size_t(c)].Points.size(); ++k)
    {
      if (source[std::size_t(c)][k] != SymmetricPoint::Paired)
      {
        const double z = neighbourDepth(c, surfaces.size(), point(c, k), fits, fitted);
        if (!std::isnan(z))
        {
          depth[std::size_t(c)][k] = z;
          source[std::size_t(c)][k] = SymmetricPoint::Surface;
        }
      }
    }
  }
}

void Reconstruction::BuildEdges()
{
  // the edges, with the occluded mirrors of the partner's unpaired points
  for (int i = 0; i < n; ++i)
  {
    SymmetricEdge edge;
    edge.Curve = i;
    for (std::size_t k = 0; k < samples[std::size_t(i)].Points.size(); ++k)
    {
      if (source[std::size_t(i)][k] >= 0)
      {
        const P2& p = point(i, k);
        edge.Points.push_back(
          { { p[0], p[1], depth[std::size_t(i)][k] }, p, source[std::size_t(i)][k] });
      }
    }
    if (edge.Points.empty())
    {
      throw SymmetryError("curve " + std::to_string(i) +
        " has no depth: no point has a visible partner and it bounds no surface");
    }
    const int j = partnerOf(i);
    if (paired(i))
    {
      for (std::size_t k = 0; k < samples[std::size_t(j)].Points.size(); ++k)
      {
        if (source[std::size_t(j)][k] == SymmetricPoint::Surface)
        {
          const P2& p = point(j, k);
          edge.Points.push_back({ plane.Mirror({ p[0], p[1], depth[std::size_t(j)][k] }), p,
            SymmetricPoint::Occluded });
        }
      }
    }
    result.Edges.push_back(std::move(edge));
  }
}
} // namespace symmetry
} // namespace monocle
