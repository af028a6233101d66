// SPDX-License-Identifier: BSD-3-Clause
// §2.1 — tensor-voting saliency: the parameters, the choice of voting method and the whole
// computation. The contract is in Saliency.h; the steps are SaliencyTokens.cxx (the tokens),
// SaliencyVoteDirect.cxx and SaliencyVoteFourier.cxx (the two ways of voting) and
// SaliencyEigen.cxx (the maps from the voted tensors).
#include "Saliency.h"

#include "SaliencyInternal.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace monocle
{
using namespace saliency;

namespace
{
void CheckRegion(const PixelRegion& r)
{
  if (r.Width <= 0 || r.Height <= 0)
  {
    throw SaliencyError("the output region is empty");
  }
}

void CheckMaps(const SaliencyMaps& m)
{
  if (!m.Lambda1 || !m.Lambda2 || !m.Orientation || !m.CurveSaliency || !m.JunctionSaliency)
  {
    throw SaliencyError("an output map is missing");
  }
}
} // namespace

namespace saliency
{
// Tokens whose votes can reach `region`: inside region ⊕ R. `tokens` is sorted by (Y, X).
std::vector<SaliencyToken> TokensNear(
  const std::vector<SaliencyToken>& tokens, const PixelRegion& region, int radius)
{
  std::vector<SaliencyToken> near;
  const int y0 = region.Y0 - radius, y1 = region.Y0 + region.Height + radius;
  const int x0 = region.X0 - radius, x1 = region.X0 + region.Width + radius;
  auto first = std::lower_bound(
    tokens.begin(), tokens.end(), y0, [](const SaliencyToken& t, int y) { return t.Y < y; });
  for (auto it = first; it != tokens.end() && it->Y < y1; ++it)
  {
    if (it->X >= x0 && it->X < x1)
    {
      near.push_back(*it);
    }
  }
  return near;
}
} // namespace saliency

int VotingRadius(double scale)
{
  return static_cast<int>(std::ceil(3.0 * scale));
}

// A pixel's maps depend on the tokens within this many pixels: the votes', and with
// TokenTangentWeight the tokens' tangents (TangentSpread), whichever reaches farther.
int FieldRadius(const SaliencyParameters& p)
{
  const int votes = VotingRadius(p.Scale);
  return p.TokenTangentWeight > 0.0 ? std::max(votes, TangentSpread) : votes;
}

int InputMargin(const SaliencyParameters& parameters)
{
  return FieldRadius(parameters) + DetectorSupport +
    (parameters.DerivativeScale > 0.0 ? DerivativeRadius(parameters.DerivativeScale) : 0);
}

bool IsLocalDetector(const SaliencyParameters& parameters)
{
  return parameters.LowThreshold == parameters.HighThreshold;
}

void ValidateParameters(const SaliencyParameters& p)
{
  if (!(p.Scale >= 0.5 && p.Scale <= 200.0))
  {
    throw SaliencyError(
      "Scale (sigma) must be in [0.5, 200] pixels, got " + std::to_string(p.Scale));
  }
  if (!(p.LowThreshold >= 0.0) || !std::isfinite(p.HighThreshold) ||
    p.LowThreshold > p.HighThreshold)
  {
    throw SaliencyError("edge thresholds must satisfy 0 <= LowThreshold <= HighThreshold, got " +
      std::to_string(p.LowThreshold) + " and " + std::to_string(p.HighThreshold));
  }
  if (!(p.DerivativeScale >= 0.0 && p.DerivativeScale <= 20.0))
  {
    throw SaliencyError(
      "DerivativeScale must be in [0, 20] pixels, got " + std::to_string(p.DerivativeScale));
  }
  if (!(p.TokenTangentWeight >= 0.0 && p.TokenTangentWeight <= 1000.0))
  {
    throw SaliencyError(
      "TokenTangentWeight must be in [0, 1000], got " + std::to_string(p.TokenTangentWeight));
  }
  if (!(p.ContrastReference >= 0.0) || !std::isfinite(p.ContrastReference))
  {
    throw SaliencyError(
      "ContrastReference must be finite and >= 0, got " + std::to_string(p.ContrastReference));
  }
  if (p.AngularExponent < 1 || p.AngularExponent > 8)
  {
    throw SaliencyError(
      "AngularExponent must be in [1, 8], got " + std::to_string(p.AngularExponent));
  }
  if (p.NumberOfThreads < 0)
  {
    throw SaliencyError("NumberOfThreads must be >= 0");
  }
}

std::size_t ReplaceNonFinite(float* grey, std::size_t count)
{
  std::size_t bad = 0;
  for (std::size_t i = 0; i < count; ++i)
  {
    if (!std::isfinite(grey[i]))
    {
      grey[i] = 0.f;
      ++bad;
    }
  }
  return bad;
}

VotingMethod ChooseVotingMethod(
  std::size_t tokens, const PixelRegion& region, double scale, int angularExponent)
{
  // Cost model fitted to Testing/Benchmarks (one thread, 2.1 GHz): the direct scatter costs
  // ~1 ns per token and disc pixel; the Fourier path ~6.5 ns per FFT cell and harmonic (n + 2
  // of them: transforms and spectral products), 5 with AVX2. Both share the edge detector and
  // the eigen pass, so they are left out.
  const int radius = VotingRadius(scale);
  const double disc = M_PI * radius * radius;
  const double direct = 1.0e-9 * double(tokens) * disc;
  const TilePlan plan = PlanTiles(region, radius, angularExponent);
  const double cells = double(plan.FFTW) * plan.FFTH * plan.CountX * plan.CountY;
  const double perCell = std::string(FourierInstructionSet()) == "AVX2" ? 5e-9 : 6.5e-9;
  const double fourier = cells * perCell * (angularExponent + 2);
  return direct <= fourier ? VotingMethod::Direct : VotingMethod::Fourier;
}

const char* VotingMethodName(VotingMethod method)
{
  switch (method)
  {
    case VotingMethod::Direct:
      return "Direct";
    case VotingMethod::Fourier:
      return "Fourier";
    default:
      return "Automatic";
  }
}

bool VoteTokens(const std::vector<SaliencyToken>& tokens, const PixelRegion& region,
  const SaliencyParameters& p, const SaliencyMaps& maps, SaliencyStatistics* stats,
  const ProgressFunction& progress, SaliencyWorkspace* workspace)
{
  ValidateParameters(p);
  CheckRegion(region);
  CheckMaps(maps);
  const auto near = TokensNear(tokens, region, VotingRadius(p.Scale));
  const std::size_t count = std::size_t(region.Width) * region.Height;
  if (stats)
  {
    stats->Tokens = near.size();
  }
  if (near.empty())
  {
    // A blank image: exactly zero everywhere, no FFT rounding noise.
    for (float* m :
      { maps.Lambda1, maps.Lambda2, maps.Orientation, maps.CurveSaliency, maps.JunctionSaliency })
    {
      std::fill(m, m + count, 0.f);
    }
    if (stats)
    {
      stats->MethodUsed =
        p.Method == VotingMethod::Fourier ? VotingMethod::Fourier : VotingMethod::Direct;
    }
    return !progress || progress(1.0);
  }
  VotingMethod method = p.Method;
  if (method == VotingMethod::Automatic)
  {
    method = ChooseVotingMethod(near.size(), region, p.Scale, p.AngularExponent);
  }
  if (stats)
  {
    stats->MethodUsed = method;
  }
  const bool done = method == VotingMethod::Direct
    ? VoteDirect(near, region, p, maps, progress)
    : VoteFourier(
        near, region, p, maps, stats, progress, workspace ? workspace->Impl.get() : nullptr);
  if (done && p.TokenTangentWeight > 0.0)
  {
    // at σ < 2 the tangents reach farther than the votes: their own tokens, then
    RefineTangents(
      FieldRadius(p) > VotingRadius(p.Scale) ? TokensNear(tokens, region, FieldRadius(p)) : near,
      region, p.TokenTangentWeight, maps);
  }
  return done;
}

bool ComputeSaliency(float* grey, int width, int height, const PixelRegion& region,
  const SaliencyParameters& p, const SaliencyMaps& maps, SaliencyStatistics* stats,
  const ProgressFunction& progress, SaliencyWorkspace* workspace)
{
  ValidateParameters(p);
  if (width <= 0 || height <= 0 || !grey)
  {
    throw SaliencyError("the image is empty");
  }
  CheckRegion(region);
  if (region.X0 < 0 || region.Y0 < 0 || region.X0 + region.Width > width ||
    region.Y0 + region.Height > height)
  {
    throw SaliencyError("the output region is not inside the image");
  }
  const std::size_t bad = ReplaceNonFinite(grey, std::size_t(width) * height);
  double thresholdScale = 1.0;
  const auto tokens = ExtractTokens(grey, width, height, p, &thresholdScale);
  if (progress && !progress(0.05))
  {
    return false;
  }
  const bool done = VoteTokens(tokens, region, p, maps, stats,
    progress ? ProgressFunction([&](double f) { return progress(0.05 + 0.95 * f); })
             : ProgressFunction(),
    workspace);
  if (stats)
  {
    stats->NonFinitePixels = bad;
    stats->ThresholdScale = thresholdScale;
  }
  return done;
}

} // namespace monocle
