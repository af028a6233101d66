// SPDX-License-Identifier: BSD-3-Clause
// §4.1.1 — smooth local symmetry. The contract is in SmoothLocalSymmetry.h.
#include "SmoothLocalSymmetry.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace monocle
{
namespace
{
struct Frame
{
  double P[2];
  double T[2]; // unit tangent
};

Frame At(const NurbsCurve& c, double s, double sign)
{
  double d[4];
  c.Evaluate(s, 1, d);
  Frame f;
  f.P[0] = d[0];
  f.P[1] = d[1];
  const double n = std::sqrt(d[2] * d[2] + d[3] * d[3]);
  f.T[0] = n > 0 ? sign * d[2] / n : 0.0;
  f.T[1] = n > 0 ? sign * d[3] / n : 0.0;
  return f;
}

// r·(t1 + t2): zero for a symmetric pair (tangents oriented the same way along the axis)
double Symmetry(const Frame& a, const Frame& b)
{
  return (b.P[0] - a.P[0]) * (a.T[0] + b.T[0]) + (b.P[1] - a.P[1]) * (a.T[1] + b.T[1]);
}

// Not a symmetry line: degenerate or nearly along a tangent.
bool Valid(const Frame& a, const Frame& b)
{
  const double rx = b.P[0] - a.P[0], ry = b.P[1] - a.P[1];
  const double r = std::sqrt(rx * rx + ry * ry);
  if (!(r > 1e-9))
  {
    return false;
  }
  const double limit = std::cos(10.0 * M_PI / 180.0);
  return std::fabs((rx * a.T[0] + ry * a.T[1]) / r) <= limit &&
    std::fabs((rx * b.T[0] + ry * b.T[1]) / r) <= limit;
}

struct Candidate
{
  double S1, S2; // curve parameters
  double U1, U2; // normalised to [0, 1], U2 along c1's direction
  double Length;
  double Centre[2];
  double Direction[2]; // unit vector of the symmetry line
};

/// The two limbs sampled at K + 1 evenly spaced parameters each, c2's tangents oriented along
/// c1's direction (sign2), with the samples' coordinates also as plain arrays for the scan.
struct LimbSamples
{
  const NurbsCurve& C1;
  const NurbsCurve& C2;
  double A1, B1, A2, B2; // parameter ranges
  bool Reversed;
  double Sign2;
  int K;
  std::vector<double> S1, S2;
  std::vector<Frame> F1, F2;
  std::vector<double> Px1, Py1, Tx1, Ty1, Px2, Py2, Tx2, Ty2;

  LimbSamples(const NurbsCurve& c1, const NurbsCurve& c2, int samples)
    : C1(c1)
    , C2(c2)
    , A1(c1.GetFirstParameter())
    , B1(c1.GetLastParameter())
    , A2(c2.GetFirstParameter())
    , B2(c2.GetLastParameter())
    , K(samples)
  {
    {
      const auto p = c1.Point(A1), q = c1.Point(B1), u = c2.Point(A2), v = c2.Point(B2);
      this->Reversed = (q[0] - p[0]) * (v[0] - u[0]) + (q[1] - p[1]) * (v[1] - u[1]) < 0;
    }
    this->Sign2 = this->Reversed ? -1.0 : 1.0;
    S1.resize(K + 1);
    S2.resize(K + 1);
    F1.resize(K + 1);
    F2.resize(K + 1);
    for (int i = 0; i <= K; ++i)
    {
      S1[i] = A1 + (B1 - A1) * i / K;
      S2[i] = A2 + (B2 - A2) * i / K;
      F1[i] = At(c1, S1[i], 1.0);
      F2[i] = At(c2, S2[i], this->Sign2);
    }
    for (auto* v : { &Px1, &Py1, &Tx1, &Ty1, &Px2, &Py2, &Tx2, &Ty2 })
    {
      v->resize(K + 1);
    }
    for (int i = 0; i <= K; ++i)
    {
      Px1[i] = F1[i].P[0];
      Py1[i] = F1[i].P[1];
      Tx1[i] = F1[i].T[0];
      Ty1[i] = F1[i].T[1];
      Px2[i] = F2[i].P[0];
      Py2[i] = F2[i].P[1];
      Tx2[i] = F2[i].T[0];
      Ty2[i] = F2[i].T[1];
    }
  }

  /// the symmetry line between c1(x1) and c2(x2), when it is one (Valid)
  void AddCandidate(double x1, double x2, std::vector<Candidate>& candidates) const
  {
    const Frame a = At(this->C1, x1, 1.0), b = At(this->C2, x2, this->Sign2);
    if (!Valid(a, b))
    {
      return;
    }
    Candidate c;
    c.S1 = x1;
    c.S2 = x2;
    c.U1 = (x1 - A1) / (B1 - A1);
    c.U2 = (x2 - A2) / (B2 - A2);
    if (this->Reversed)
    {
      c.U2 = 1.0 - c.U2;
    }
    c.Length = std::hypot(b.P[0] - a.P[0], b.P[1] - a.P[1]);
    c.Centre[0] = 0.5 * (a.P[0] + b.P[0]);
    c.Centre[1] = 0.5 * (a.P[1] + b.P[1]);
    c.Direction[0] = (b.P[0] - a.P[0]) / c.Length;
    c.Direction[1] = (b.P[1] - a.P[1]) / c.Length;
    candidates.push_back(c);
  }
};

/// Illinois regula falsi on g over [lo, hi] where g changes sign.
template <typename G>
double Root(const G& g, double lo, double hi, double glo, double ghi, double scale)
{
  int side = 0;
  for (int k = 0; k < 60 && hi - lo > 1e-10 * scale; ++k)
  {
    const double x = (lo * ghi - hi * glo) / (ghi - glo);
    const double gx = g(x);
    if ((gx < 0) == (glo < 0))
    {
      lo = x;
      glo = gx;
      if (side == -1)
      {
        ghi *= 0.5;
      }
      side = -1;
    }
    else
    {
      hi = x;
      ghi = gx;
      if (side == 1)
      {
        glo *= 0.5;
      }
      side = 1;
    }
    if (gx == 0)
    {
      return x;
    }
  }
  return 0.5 * (lo + hi);
}

/// Step 1 for one sample: the partners of sample i of c1 on c2 (pass 0) or of sample i of c2 on
/// c1 (pass 1). The function on the grid is computed first, in a loop without branches over the
/// frames' coordinates (issue 17: scanning it frame by frame was half of this function's time),
/// then scanned for sign changes, each refined to a root.
void PartnersOfSample(const LimbSamples& limbs, int i, int pass, std::vector<double>& values,
  std::vector<Candidate>& candidates)
{
  const int K = limbs.K;
  const Frame& fixed = pass == 0 ? limbs.F1[i] : limbs.F2[i];
  const std::vector<double>& grid = pass == 0 ? limbs.S2 : limbs.S1;
  const auto g = [&](double x)
  {
    return pass == 0 ? Symmetry(fixed, At(limbs.C2, x, limbs.Sign2))
                     : Symmetry(At(limbs.C1, x, 1.0), fixed);
  };
  // Symmetry(a, b) = (b.P − a.P)·(a.T + b.T), a the c1 frame, b the c2 frame, as written
  // there (the same rounding)
  const double fx = fixed.P[0], fy = fixed.P[1], ftx = fixed.T[0], fty = fixed.T[1];
  double* value = values.data();
  if (pass == 0)
  {
    const double *ox = limbs.Px2.data(), *oy = limbs.Py2.data(), *otx = limbs.Tx2.data(),
                 *oty = limbs.Ty2.data();
    for (int j = 0; j <= K; ++j)
    {
      value[j] = (ox[j] - fx) * (ftx + otx[j]) + (oy[j] - fy) * (fty + oty[j]);
    }
  }
  else
  {
    const double *ox = limbs.Px1.data(), *oy = limbs.Py1.data(), *otx = limbs.Tx1.data(),
                 *oty = limbs.Ty1.data();
    for (int j = 0; j <= K; ++j)
    {
      value[j] = (fx - ox[j]) * (otx[j] + ftx) + (fy - oy[j]) * (oty[j] + fty);
    }
  }
  for (int j = 1; j <= K; ++j)
  {
    const double previous = value[j - 1];
    // a sign change brackets a root; an exact zero is one, but a run of zeros (a limb
    // shrunk to a point: no tangent) is no symmetry at all and gives none
    if ((previous == 0 && value[j] != 0) || (previous != 0 && (previous < 0) != (value[j] < 0)))
    {
      const double x = previous == 0
        ? grid[j - 1]
        : Root(g, grid[j - 1], grid[j], previous, value[j], grid[K] - grid[0]);
      if (pass == 0)
      {
        limbs.AddCandidate(limbs.S1[i], x, candidates);
      }
      else
      {
        limbs.AddCandidate(x, limbs.S2[i], candidates);
      }
    }
  }
}

/// Step 1: every local symmetry, the partners of c1's samples on c2 and of c2's on c1.
std::vector<Candidate> LocalSymmetries(const LimbSamples& limbs)
{
  std::vector<Candidate> candidates;
  std::vector<double> values(limbs.K + 1);
  for (int i = 0; i <= limbs.K; ++i)
  {
    for (int pass = 0; pass < 2; ++pass)
    {
      PartnersOfSample(limbs, i, pass, values, candidates);
    }
  }
  return candidates;
}

/// Step 2: the longest, smoothest chain monotone in both parameters (dynamic programming); sorts
/// the candidates, returns the chain's indices into them in order.
std::vector<int> SmoothestChain(
  std::vector<Candidate>& candidates, const SymmetryParameters& parameters)
{
  std::sort(candidates.begin(), candidates.end(),
    [](const Candidate& a, const Candidate& b)
    { return a.U1 != b.U1 ? a.U1 < b.U1 : a.U2 < b.U2; });
  double mean = 0;
  for (const Candidate& c : candidates)
  {
    mean += c.Length;
  }
  mean /= candidates.size();
  const int M = int(candidates.size());
  std::vector<double> score(M, 0.0);
  std::vector<int> previous(M, -1);
  const double gap = parameters.MaximumGap;
  for (int i = 0; i < M; ++i)
  {
    const Candidate& c = candidates[i];
    for (int j = i - 1; j >= 0 && c.U1 - candidates[j].U1 <= gap; --j)
    {
      const Candidate& d = candidates[j];
      const double du1 = c.U1 - d.U1, du2 = c.U2 - d.U2;
      if (du2 < 0 || du2 > gap || (du1 == 0 && du2 == 0))
      {
        continue;
      }
      // A smooth axis may widen or narrow (a vase), but not faster than it advances: only the
      // part of the length change beyond the centres' step is penalised.
      const double sx = c.Centre[0] - d.Centre[0], sy = c.Centre[1] - d.Centre[1];
      const double step = std::sqrt(sx * sx + sy * sy);
      const double jump = std::max(0.0, std::fabs(c.Length - d.Length) - step);
      // the turn's penalty only lowers the gain: a link that cannot win without it is skipped
      // before its arc cosine (a third of the programme's time)
      const double bound = 0.5 * (du1 + du2) - parameters.Smoothness * (jump / mean);
      if (!(score[j] + bound > score[i]))
      {
        continue;
      }
      // ... and its symmetry lines turn smoothly: the turn between consecutive lines is
      // penalised too (it keeps stray local symmetries, which cover no more, out of the chain).
      const double turn = std::acos(std::min(
        1.0, std::fabs(c.Direction[0] * d.Direction[0] + c.Direction[1] * d.Direction[1])));
      // The turn's weight is small (0.1): an axis that bends by A radians loses 0.1 A of its
      // coverage of 1, while a stray pair, which adds no coverage, always loses.
      const double gain = 0.5 * (du1 + du2) - parameters.Smoothness * (jump / mean + 0.1 * turn);
      if (score[j] + gain > score[i])
      {
        score[i] = score[j] + gain;
        previous[i] = j;
      }
    }
  }
  int best = int(std::max_element(score.begin(), score.end()) - score.begin());
  std::vector<int> chain;
  for (int i = best; i >= 0; i = previous[i])
  {
    chain.push_back(i);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}
} // namespace

SymmetryAxis ComputeSmoothLocalSymmetry(
  const NurbsCurve& c1, const NurbsCurve& c2, const SymmetryParameters& parameters)
{
  if (c1.GetDimension() != 2 || c2.GetDimension() != 2)
  {
    throw SymmetryError("smooth local symmetry is computed between 2-D curves");
  }
  if (parameters.Samples < 8 || !(parameters.MaximumGap > 0) || !(parameters.Smoothness >= 0))
  {
    throw SymmetryError("Samples must be at least 8, MaximumGap positive, Smoothness >= 0");
  }
  const LimbSamples limbs(c1, c2, parameters.Samples);
  SymmetryAxis axis;
  axis.Reversed = limbs.Reversed;
  const int K = limbs.K;
  // 1. partners of the samples of c1 on c2, and of the samples of c2 on c1
  std::vector<Candidate> candidates = LocalSymmetries(limbs);
  axis.LocalSymmetries = int(candidates.size());
  if (candidates.size() > std::size_t(128) * std::size_t(K + 1))
  {
    throw SymmetryError("the limb edges are degenerate — a limb shrunk to a point, or both "
                        "running along each other — " +
      std::to_string(candidates.size()) + " local symmetries for " + std::to_string(K + 1) +
      " samples: they are not the two sides of one part");
  }
  if (candidates.empty())
  {
    throw SymmetryError("the two limb edges have no symmetry line: they do not overlap along any "
                        "common axis (trace both limbs over the same stretch of the object: add "
                        "clicks along the shorter one)");
  }
  // 2. the longest, smoothest chain monotone in both parameters
  const std::vector<int> chain = SmoothestChain(candidates, parameters);
  // 3. the symmetry lines
  for (int i : chain)
  {
    const Candidate& c = candidates[i];
    const Frame a = At(c1, c.S1, 1.0), b = At(c2, c.S2, limbs.Sign2);
    SymmetryLine line;
    line.S1 = c.S1;
    line.S2 = c.S2;
    for (int k = 0; k < 2; ++k)
    {
      line.P1[k] = a.P[k];
      line.P2[k] = b.P[k];
      line.Centre[k] = 0.5 * (a.P[k] + b.P[k]);
    }
    line.Length = c.Length;
    axis.Lines.push_back(line);
  }
  return axis;
}

} // namespace monocle
