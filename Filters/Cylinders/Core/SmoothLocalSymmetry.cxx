// SPDX-License-Identifier: BSD-3-Clause
// §4.1.1 — smooth local symmetry. The contract is in SmoothLocalSymmetry.h.
#include "SmoothLocalSymmetry.h"

#include <algorithm>
#include <cmath>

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
  const double a1 = c1.GetFirstParameter(), b1 = c1.GetLastParameter();
  const double a2 = c2.GetFirstParameter(), b2 = c2.GetLastParameter();
  SymmetryAxis axis;
  {
    const auto p = c1.Point(a1), q = c1.Point(b1), u = c2.Point(a2), v = c2.Point(b2);
    axis.Reversed = (q[0] - p[0]) * (v[0] - u[0]) + (q[1] - p[1]) * (v[1] - u[1]) < 0;
  }
  const double sign2 = axis.Reversed ? -1.0 : 1.0;
  const int K = parameters.Samples;
  std::vector<double> s1(K + 1), s2(K + 1);
  std::vector<Frame> f1(K + 1), f2(K + 1);
  for (int i = 0; i <= K; ++i)
  {
    s1[i] = a1 + (b1 - a1) * i / K;
    s2[i] = a2 + (b2 - a2) * i / K;
    f1[i] = At(c1, s1[i], 1.0);
    f2[i] = At(c2, s2[i], sign2);
  }
  std::vector<Candidate> candidates;
  const auto add = [&](double x1, double x2)
  {
    const Frame a = At(c1, x1, 1.0), b = At(c2, x2, sign2);
    if (!Valid(a, b))
    {
      return;
    }
    Candidate c;
    c.S1 = x1;
    c.S2 = x2;
    c.U1 = (x1 - a1) / (b1 - a1);
    c.U2 = (x2 - a2) / (b2 - a2);
    if (axis.Reversed)
    {
      c.U2 = 1.0 - c.U2;
    }
    c.Length = std::hypot(b.P[0] - a.P[0], b.P[1] - a.P[1]);
    c.Centre[0] = 0.5 * (a.P[0] + b.P[0]);
    c.Centre[1] = 0.5 * (a.P[1] + b.P[1]);
    c.Direction[0] = (b.P[0] - a.P[0]) / c.Length;
    c.Direction[1] = (b.P[1] - a.P[1]) / c.Length;
    candidates.push_back(c);
  };
  // Illinois regula falsi on g over [lo, hi] where g changes sign.
  const auto root = [](auto g, double lo, double hi, double glo, double ghi, double scale)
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
  };
  // 1. partners of the samples of c1 on c2, and of the samples of c2 on c1. The function on
  //    the grid is computed first, in a loop without branches over the frames' coordinates
  //    (issue 17: scanning it frame by frame was half of this function's time), then scanned.
  std::vector<double> px1(K + 1), py1(K + 1), tx1(K + 1), ty1(K + 1);
  std::vector<double> px2(K + 1), py2(K + 1), tx2(K + 1), ty2(K + 1), values(K + 1);
  for (int i = 0; i <= K; ++i)
  {
    px1[i] = f1[i].P[0];
    py1[i] = f1[i].P[1];
    tx1[i] = f1[i].T[0];
    ty1[i] = f1[i].T[1];
    px2[i] = f2[i].P[0];
    py2[i] = f2[i].P[1];
    tx2[i] = f2[i].T[0];
    ty2[i] = f2[i].T[1];
  }
  for (int i = 0; i <= K; ++i)
  {
    for (int pass = 0; pass < 2; ++pass)
    {
      const Frame& fixed = pass == 0 ? f1[i] : f2[i];
      const std::vector<double>& grid = pass == 0 ? s2 : s1;
      const auto g = [&](double x)
      { return pass == 0 ? Symmetry(fixed, At(c2, x, sign2)) : Symmetry(At(c1, x, 1.0), fixed); };
      // Symmetry(a, b) = (b.P − a.P)·(a.T + b.T), a the c1 frame, b the c2 frame, as written
      // there (the same rounding)
      const double fx = fixed.P[0], fy = fixed.P[1], ftx = fixed.T[0], fty = fixed.T[1];
      double* value = values.data();
      if (pass == 0)
      {
        const double *ox = px2.data(), *oy = py2.data(), *otx = tx2.data(), *oty = ty2.data();
        for (int j = 0; j <= K; ++j)
        {
          value[j] = (ox[j] - fx) * (ftx + otx[j]) + (oy[j] - fy) * (fty + oty[j]);
        }
      }
      else
      {
        const double *ox = px1.data(), *oy = py1.data(), *otx = tx1.data(), *oty = ty1.data();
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
            : root(g, grid[j - 1], grid[j], previous, value[j], grid[K] - grid[0]);
          if (pass == 0)
          {
            add(s1[i], x);
          }
          else
          {
            add(x, s2[i]);
          }
        }
      }
    }
  }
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
  // 2. the longest, smoothest chain monotone in both parameters (dynamic programming)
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
  // 3. the symmetry lines
  for (int i : chain)
  {
    const Candidate& c = candidates[i];
    const Frame a = At(c1, c.S1, 1.0), b = At(c2, c.S2, sign2);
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
