// SPDX-License-Identifier: BSD-3-Clause
// §2.1 — voting by direct scatter: each token adds its stick field over its disc of radius
// R = ⌈3σ⌉. The contract is in Saliency.h.
#include "SaliencyInternal.h"

#include "WorkQueue.h"

#include <algorithm>
#include <cmath>

namespace monocle
{
namespace saliency
{
namespace
{
double Binomial(int n, int k)
{
  double r = 1.0;
  for (int i = 1; i <= k; ++i)
  {
    r = r * (n - k + i) / i;
  }
  return r;
}
} // namespace

// c_m of cos^{2n} ψ = Σ_{m=-n..n} c_m e^{i 2 m ψ}.
std::vector<double> HarmonicCoefficients(int n)
{
  std::vector<double> c(n + 2, 0.0); // index |m|, one extra zero for |m| = n+1
  const double scale = std::pow(0.25, n);
  for (int m = 0; m <= n; ++m)
  {
    c[m] = scale * Binomial(2 * n, n + m);
  }
  return c;
}

double Normalisation(double sigma)
{
  return 1.0 / (sigma * std::sqrt(2.0 * M_PI));
}

namespace
{
// ------------------------------------------------------------------ direct scatter
// One row dy of the voting disc, dx ∈ [−Half, Half], stored as separate arrays so that the
// scatter loop over dx is contiguous in memory (and vectorised).
struct DiscRow
{
  int Half = -1;
  std::vector<float> Weight;           // κ G(r), 0 at the origin (the self vote is separate)
  std::vector<float> Cos2Phi, Sin2Phi; // e^{2iφ}
};

std::vector<DiscRow> Disc(double sigma, int radius)
{
  const double kappa = Normalisation(sigma);
  std::vector<DiscRow> rows(2 * radius + 1);
  for (int dy = -radius; dy <= radius; ++dy)
  {
    DiscRow& row = rows[dy + radius];
    row.Half = static_cast<int>(std::floor(std::sqrt(double(radius) * radius - double(dy) * dy)));
    for (int dx = -row.Half; dx <= row.Half; ++dx)
    {
      const int r2 = dx * dx + dy * dy;
      const double phi2 = 2.0 * std::atan2(double(dy), double(dx));
      row.Weight.push_back(
        r2 == 0 ? 0.f : static_cast<float>(kappa * std::exp(-r2 / (2.0 * sigma * sigma))));
      row.Cos2Phi.push_back(static_cast<float>(std::cos(phi2)));
      row.Sin2Phi.push_back(static_cast<float>(std::sin(phi2)));
    }
  }
  return rows;
}

// Scatters one token's votes on one disc row, dx ∈ [d0, d1] (indices into the row arrays),
// into accumulators starting at the pixel of dx = d0. N is the angular exponent.
template <int N>
void ScatterRow(const SaliencyToken& t, const DiscRow& row, int d0, int d1, float c0, float c1,
  int n, float* __restrict u0, float* __restrict zr, float* __restrict zi)
{
  const float* __restrict g = row.Weight.data();
  const float* __restrict c2 = row.Cos2Phi.data();
  const float* __restrict s2 = row.Sin2Phi.data();
  const float cb = t.Cos2Beta, sb = t.Sin2Beta, stick = t.Stick, ball = t.Ball;
  for (int d = d0; d <= d1; ++d)
  {
    // q = e^{2i(φ−β)}; the stick strength is cos^{2n}(φ−β) = ((1 + Re q)/2)^n.
    const float qr = c2[d] * cb + s2[d] * sb;
    const float qi = s2[d] * cb - c2[d] * sb;
    const float h = 0.5f * (1.f + qr);
    float a = h;
    if (N == 2)
    {
      a = h * h;
    }
    else if (N == 4)
    {
      a = h * h;
      a *= a;
    }
    else if (N == 0) // any n
    {
      for (int e = 1; e < n; ++e)
      {
        a *= h;
      }
    }
    const float w = stick * g[d] * a;
    const float b = ball * g[d];
    // vote tangent 2φ − β: e^{i(4φ − 2β)} = e^{2iφ} q
    const float vr = c2[d] * qr - s2[d] * qi;
    const float vi = s2[d] * qr + c2[d] * qi;
    const int k = d - d0;
    u0[k] += w + b * c0;
    zr[k] += w * vr + b * c1 * c2[d];
    zi[k] += w * vi + b * c1 * s2[d];
  }
}
} // namespace

bool VoteDirect(const std::vector<SaliencyToken>& tokens, const PixelRegion& region,
  const SaliencyParameters& p, const SaliencyMaps& maps, const ProgressFunction& progress)
{
  const int radius = VotingRadius(p.Scale);
  const int n = p.AngularExponent;
  const auto c = HarmonicCoefficients(n);
  const float c0 = static_cast<float>(c[0]), c1 = static_cast<float>(c[1]);
  const float kappa = static_cast<float>(Normalisation(p.Scale));
  const auto disc = Disc(p.Scale, radius);
  const auto scatter = n == 1 ? &ScatterRow<1>
    : n == 2                  ? &ScatterRow<2>
    : n == 4                  ? &ScatterRow<4>
                              : &ScatterRow<0>;
  // Accumulate in place: Lambda1 ← u0, Lambda2 ← Re z, Orientation ← Im z.
  float* u0 = maps.Lambda1;
  float* zr = maps.Lambda2;
  float* zi = maps.Orientation;
  const std::size_t count = std::size_t(region.Width) * region.Height;
  std::fill(u0, u0 + count, 0.f);
  std::fill(zr, zr + count, 0.f);
  std::fill(zi, zi + count, 0.f);

  // Bands of rows: the layout depends only on the region, so any thread count sums every
  // pixel's votes in the same (token) order.
  constexpr int BandHeight = 16;
  const int bands = (region.Height + BandHeight - 1) / BandHeight;
  WorkQueue queue(p.NumberOfThreads, bands);
  return queue.Run(
    [&](int band)
    {
      const int by0 = region.Y0 + band * BandHeight;
      const int by1 = std::min(by0 + BandHeight, region.Y0 + region.Height);
      PixelRegion bandRegion{ region.X0, by0, region.Width, by1 - by0 };
      const auto near = TokensNear(tokens, bandRegion, radius);
      const int rx0 = region.X0, rx1 = region.X0 + region.Width;
      for (const SaliencyToken& t : near)
      {
        if (t.Y >= by0 && t.Y < by1 && t.X >= rx0 && t.X < rx1)
        {
          // self vote: the token's own tensor
          const std::size_t k = std::size_t(t.Y - region.Y0) * region.Width + (t.X - rx0);
          u0[k] += kappa * (t.Stick + t.Ball);
          zr[k] += kappa * t.Stick * t.Cos2Beta;
          zi[k] += kappa * t.Stick * t.Sin2Beta;
        }
        const int dyMin = std::max(-radius, by0 - t.Y);
        const int dyMax = std::min(radius, by1 - 1 - t.Y);
        for (int dy = dyMin; dy <= dyMax; ++dy)
        {
          const DiscRow& row = disc[dy + radius];
          // dx range clipped to the region; index d = dx + Half
          const int dx0 = std::max(-row.Half, rx0 - t.X);
          const int dx1 = std::min(row.Half, rx1 - 1 - t.X);
          if (dx0 > dx1)
          {
            continue;
          }
          const std::size_t k =
            std::size_t(t.Y + dy - region.Y0) * region.Width + (t.X + dx0 - rx0);
          scatter(t, row, dx0 + row.Half, dx1 + row.Half, c0, c1, n, u0 + k, zr + k, zi + k);
        }
      }
      for (int y = by0; y < by1; ++y)
      {
        const std::size_t row = std::size_t(y - region.Y0) * region.Width;
        EigenRow(u0 + row, zr + row, zi + row, 1, region.Width, maps, row);
      }
    },
    progress);
}
} // namespace saliency
} // namespace monocle
