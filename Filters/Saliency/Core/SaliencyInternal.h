// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SaliencyInternal.h
 * @brief Private to Monocle::Core: what §2.1's files share (SaliencyTokens.cxx,
 *        SaliencyVoteDirect.cxx, SaliencyVoteFourier.cxx, SaliencyEigen.cxx, Saliency.cxx).
 *        The contract is Saliency.h.
 */
#ifndef MonocleSaliencyInternal_h
#define MonocleSaliencyInternal_h

#include "Saliency.h"

#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace monocle
{
namespace saliency
{
using cfloat = std::complex<float>;

// Sobel responses of [0,1] images are at most 4 in magnitude; scaled by this they fit Canny's
// CV_16S gradient input with 12 bits of precision below one grey level of an 8-bit photo.
constexpr float GradientQuantum = 4096.f;
// Support of the edge detector and of the token's structure tensor: Sobel (1) + non-maximum
// suppression (1) + 5×5 window (2), plus one pixel of safety.
constexpr int DetectorSupport = 5;
// Structure-tensor window half-size and its Gaussian (σ = 1 px) weights.
constexpr int TensorHalf = 2;

// The Gaussian blur of the derivative scale σ_d reaches ceil(3 σ_d) pixels.
inline int DerivativeRadius(double derivativeScale)
{
  return static_cast<int>(std::ceil(3.0 * derivativeScale));
}

/// c_m of cos^{2n} ψ = Σ_{m=-n..n} c_m e^{i 2 m ψ} (index |m|, one extra zero for |m| = n+1).
std::vector<double> HarmonicCoefficients(int n);

/// How far a token's tangent reaches in RefineTangents: its Gaussian (σ 3 px) is cut at 2σ.
constexpr int TangentSpread = 6;

/// "Tangents" of Saliency.h: the Orientation map of `region` turned towards the stick tensors of
/// the tokens within TensorHalf pixels, with weight `weight` (`tokens` sorted by (Y, X)).
void RefineTangents(const std::vector<SaliencyToken>& tokens, const PixelRegion& region,
  double weight, const SaliencyMaps& maps);

/// κ of the voting field's Gaussian: 1 / (σ √(2π)).
double Normalisation(double sigma);

/// Turns the accumulated tangent tensors of `count` pixels (u0 = trace, z = (a − c) + 2ib, the
/// real and imaginary parts `zStride` floats apart from one pixel to the next) into the five
/// maps, from map index `first` on (SaliencyEigen.cxx).
void EigenRow(const float* u0, const float* zr, const float* zi, int zStride, int count,
  const SaliencyMaps& maps, std::size_t first);

/// Tokens whose votes can reach `region`: inside region ⊕ R. `tokens` is sorted by (Y, X).
std::vector<SaliencyToken> TokensNear(
  const std::vector<SaliencyToken>& tokens, const PixelRegion& region, int radius);

struct TilePlan
{
  int CountX = 1, CountY = 1; // tiles
  int TileW = 0, TileH = 0;   // output pixels per tile (the last ones may be smaller)
  int FFTW = 0, FFTH = 0;     // padded FFT size
};

/// The tile layout of the Fourier path for `region` (SaliencyVoteFourier.cxx).
TilePlan PlanTiles(const PixelRegion& region, int radius, int n);

/// §2.1's voting by scattering each token's field over its disc (SaliencyVoteDirect.cxx).
bool VoteDirect(const std::vector<SaliencyToken>& tokens, const PixelRegion& region,
  const SaliencyParameters& p, const SaliencyMaps& maps, const ProgressFunction& progress);

/// §2.1's voting by steerable filters in the Fourier domain (SaliencyVoteFourier.cxx); `ws` may
/// be null (everything is then allocated and freed within the call).
bool VoteFourier(const std::vector<SaliencyToken>& tokens, const PixelRegion& region,
  const SaliencyParameters& p, const SaliencyMaps& maps, SaliencyStatistics* stats,
  const ProgressFunction& progress, SaliencyWorkspace::Internals* ws);
} // namespace saliency
} // namespace monocle

#endif
