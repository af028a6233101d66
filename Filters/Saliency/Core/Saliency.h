// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Saliency.h
 * @brief §2.1 of the paper: dense 2-D tensor voting, computed once per photo.
 *
 * Numeric contract
 * ----------------
 * Input: a grey image of `width` × `height` float pixels, row `j` at `grey + j * width`, pixel
 * (i, j) at x = i, y = j (the same frame as VTK's image, y up). Intensities are expected in
 * [0, 1]; non-finite pixels are replaced by 0 before anything else and counted in
 * `SaliencyStatistics::NonFinitePixels` (they never reach the output).
 *
 * Tokens (§2.1, "an edge image obtained by a classical edge detector"): `cv::Canny` on the 3×3
 * Sobel gradient with the L2 norm. Thresholds are in units of that gradient magnitude for
 * intensities in [0, 1] (a unit step gives 4). With DerivativeScale σ_d > 0 (beyond the paper:
 * Gaussian-derivative edges, Canny's own), the photo is first blurred by a Gaussian of σ_d (kernel
 * radius ceil(3σ_d)) and the gradient multiplied by the factor that keeps a unit step at 4, so
 * the thresholds keep their meaning: fine texture (thatch, grass, grain) then no longer scatters
 * tokens along a region's boundary, whose edge the person means (measured on BSDS500's human
 * edges, Testing/Benchmarks/RESULTS.md: with σ_d = 2 a second click traces 54 % of them, 32 %
 * without). The blur adds its radius to `InputMargin`. `LowThreshold < HighThreshold` uses Canny's
 * hysteresis, which is a global operation: callers that split an image into pieces must then give
 * the whole image as input (see `InputMargin`). `LowThreshold == HighThreshold` is a purely local
 * detector (non-maximum suppression + one threshold).
 *
 * Low-contrast photos: with hysteresis, both thresholds are scaled by the photo's own contrast
 * when it is low, s = clamp(C / ContrastReference, 0.1, 1), C the 99th percentile of the Sobel
 * magnitude over every fourth pixel of every fourth row (a photo's strong edges; 0.98–2.9 on the
 * bundled and BSDS500 photos, so that their tokens are those of the absolute thresholds). A limb
 * 0.05 grey levels off its background (a magnitude of 0.2) in a photo of such limbs then gives
 * tokens: the absolute low threshold alone would need 0.0625. The floor 0.1 keeps thresholds
 * above an 8-bit photo's quantisation (one grey level gives a magnitude ≤ 0.016). A local
 * detector (LowThreshold == HighThreshold) and ContrastReference = 0 keep the absolute thresholds
 * (pieces of an image are then computed apart; the statistic needs the whole image). The scale
 * used is reported (`ExtractTokens`' `thresholdScale`).
 *
 * Each edge pixel becomes a token whose tensor
 * is its local structure tensor (5×5 Gaussian window, σ = 1 px) normalised by its largest
 * eigenvalue: a stick of weight s = (μ1 − μ2)/μ1 with tangent β ⟂ gradient, plus a ball of weight
 * b = μ2/μ1. Corners, where the gradient has no single direction, therefore cast ball votes — the
 * junction evidence of §2.1.
 *
 * Voting field (Franken et al., ECCV 2006; the same field in both implementations): a stick of
 * tangent angle β at O votes at P = O + r(cos φ, sin φ), 0 < r ≤ R = ceil(3σ), with strength
 *   w = s · κ · exp(−r² / 2σ²) · cos^{2n}(φ − β),   κ = 1 / (σ √(2π)),
 * for a curve whose tangent at P has angle 2φ − β (the osculating circle through O and P). A ball
 * votes the average of the stick votes over all β: strength b κ exp(−r²/2σ²) c0 with tangent φ
 * plus an isotropic part. Every token also votes for itself (its own tensor times κ). κ makes an
 * infinite straight line of unit tokens score CurveSaliency ≈ 1 on the line, at every σ.
 * Votes are accumulated as tangent tensors Σ w t tᵀ; at every pixel
 *   Lambda1 ≥ Lambda2 ≥ 0        the eigenvalues,
 *   Orientation ∈ [0, π)         θ, the tangent of the curve through the pixel (the main axis e1
 *                                of the paper's tensor is the curve normal, θ ⟂ e1),
 *   CurveSaliency = λ1 − λ2      (crest lines are the curves, §2.2–2.3),
 *   JunctionSaliency = λ1λ2/(λ1+λ2)² ∈ [0, 1/4], 0 where λ1 + λ2 = 0. It is a ratio, so it is
 *                                meaningful where a curve is salient (Lambda1 of the order of
 *                                one): junctions are its maxima along the crests, §2.3.
 * A blank image has no token and gives an all-zero field (exactly).
 *
 * Tangents (beyond the paper): tokens lie on the pixel grid, so along a straight edge at a small
 * angle to the rows their positions form runs of a staircase, and each run's votes read as a
 * bend: the voted tangent is pulled towards the rows (measured on 256² binary step edges, σ = 2.5,
 * at 0–175° in 5° steps: a median error of 2.4° at crest pixels, up to 7° at 10° and 80°), while
 * the tokens' own tangents, averaged along the edge, are within a degree. At every pixel within
 * 2 px (Chebyshev) of a token the Orientation map is therefore arg(z)/2 with
 *   z = (Lambda1 − Lambda2) e^{2iθ_votes} + W · (G ∗ Σ_tokens Stick e^{2iβ} δ_token)(p),
 * G the normalised Gaussian of σ = 3 px cut at 6 px (a single token's tangent is up to 2° off on
 * a binary edge; the staircase repeats every 1/tan(angle) pixels) and W = TokenTangentWeight.
 * Elsewhere (a gap the votes bridge) it is the voted tangent; Lambda1, Lambda2 and both
 * saliencies stay the votes' alone. W = 0 is the paper's. With the photo settings (the defaults:
 * W = 100, DerivativeScale 2, thresholds 0.15/0.4) the median error along binary and antialiased
 * step edges is ≤ 0.5° and every angle's median ≤ 1° (asserted by
 * Core.Saliency.TangentsOfStraightStepEdges: 0.32° and 0.76° at worst, binary).
 *
 * Defaults: the photo settings (DerivativeScale 2, thresholds 0.15/0.4, TokenTangentWeight 100),
 * with EdgeTracerParameters' BridgeLength 8 what one click on a photograph needs (on BSDS500's
 * human edges 3 clicks per edge and 41 % of them within two, against the paper's 5 and 9 %,
 * Testing/Benchmarks/RESULTS.md). The paper's §2.1 exactly is DerivativeScale 0, thresholds
 * 0.25/0.6, TokenTangentWeight 0 (PaperSaliencyParameters()); scenes clicked for it say so in
 * their "saliency" section.
 */
#ifndef monocle_Saliency_h
#define monocle_Saliency_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace monocle
{

/// Error thrown for bad input to the saliency computation.
class SaliencyError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Which implementation of the (same) voting field to use.
enum class VotingMethod
{
  Automatic = 0, ///< the faster of the two for this image, σ and token count
  Direct = 1,    ///< scatter votes over each token's disc
  Fourier = 2    ///< steerable harmonics as FFT convolutions (cost independent of σ)
};

/// Parameters of §2.1. All lengths in pixels.
struct SaliencyParameters
{
  double Scale = 2.5; ///< σ of the voting field, pixels, in [0.5, 200]
  /// Canny low threshold (Sobel L2 magnitude, intensities in [0,1]); 0.15, the photo settings
  /// (the paper's edge image: 0.25)
  double LowThreshold = 0.15;
  /// Canny high threshold; == LowThreshold disables hysteresis; 0.4 (the paper's: 0.6)
  double HighThreshold = 0.4;
  int AngularExponent = 4; ///< n of cos^{2n}: angular selectivity of the stick field, 1..8
  /// Sobel magnitude of a photo's strong edges below which the hysteresis thresholds are scaled
  /// down with the photo's contrast (see "Low-contrast photos"), ≥ 0; 0: absolute thresholds.
  double ContrastReference = 0.8;
  /// σ_d of the Gaussian the photo is blurred by before its Sobel gradient (the tokens are
  /// Gaussian-derivative edges at that scale, see "Tokens"), pixels in [0, 20]; 2 (the default,
  /// with thresholds 0.15/0.4: the photo settings, see "Defaults"); 0: none, the paper's edge
  /// image.
  double DerivativeScale = 2.0;
  /// Weight of the tokens' own tangents in the Orientation map near them (see "Tangents"), in
  /// [0, 1000]; 100 (the default, with DerivativeScale 2: straight step edges within 1°, the photo
  /// settings); 0: the voted tangent alone (the paper).
  double TokenTangentWeight = 100.0;
  VotingMethod Method = VotingMethod::Automatic;
  int NumberOfThreads = 0; ///< 0: std::thread::hardware_concurrency()
};

/// The paper's §2.1 exactly: Sobel edges at 0.25/0.6, no derivative blur, the voted tangent alone
/// (the defaults are the photo settings, see "Defaults").
inline SaliencyParameters PaperSaliencyParameters()
{
  SaliencyParameters p;
  p.LowThreshold = 0.25;
  p.HighThreshold = 0.6;
  p.DerivativeScale = 0.0;
  p.TokenTangentWeight = 0.0;
  return p;
}

/// A rectangle of pixels, in the pixel frame of the input grey image.
struct PixelRegion
{
  int X0 = 0;
  int Y0 = 0;
  int Width = 0;
  int Height = 0;
};

/// Output maps: five float arrays of `Region.Width * Region.Height` values each, row-major,
/// owned by the caller (e.g. the vtkFloatArrays of the output image).
struct SaliencyMaps
{
  float* Lambda1 = nullptr;
  float* Lambda2 = nullptr;
  float* Orientation = nullptr;
  float* CurveSaliency = nullptr;
  float* JunctionSaliency = nullptr;
};

/// What a computation did (for reports, tests and benchmarks).
struct SaliencyStatistics
{
  std::size_t Tokens = 0;          ///< edge tokens that voted into the region
  std::size_t NonFinitePixels = 0; ///< NaN/Inf input pixels replaced by 0
  double ThresholdScale = 1.0;     ///< factor of the Canny thresholds (low-contrast photos)
  VotingMethod MethodUsed = VotingMethod::Direct;
  int Tiles = 0;        ///< Fourier tiles (0 for Direct)
  int TileFFTWidth = 0; ///< padded FFT size of a tile
  int TileFFTHeight = 0;
};

/// A stick/ball token (§2.1): an edge pixel with its structure tensor.
struct SaliencyToken
{
  int X = 0, Y = 0;     ///< pixel in the grey image
  float Stick = 0.f;    ///< s = (μ1 − μ2) / μ1
  float Ball = 0.f;     ///< b = μ2 / μ1
  float Cos2Beta = 1.f; ///< cos 2β, β the tangent angle
  float Sin2Beta = 0.f; ///< sin 2β
};

/**
 * Memory kept between computations: the Fourier kernel spectra (they depend only on σ, n and the
 * tile size) and the per-thread FFT tile buffers. Passing the same workspace to repeated runs
 * (a filter re-executing when a parameter changes) saves recomputing the kernels and faulting
 * fresh pages in; GetBytes() says how much it holds and Release() frees it. One computation at a
 * time may use a workspace. Without one, everything is allocated and freed within the call.
 */
class SaliencyWorkspace
{
public:
  SaliencyWorkspace();
  ~SaliencyWorkspace();
  SaliencyWorkspace(const SaliencyWorkspace&) = delete;
  SaliencyWorkspace& operator=(const SaliencyWorkspace&) = delete;
  void Release();
  std::size_t GetBytes() const;
  struct Internals;

private:
  std::unique_ptr<Internals> Impl;
  friend bool VoteTokens(const std::vector<SaliencyToken>&, const PixelRegion&,
    const SaliencyParameters&, const SaliencyMaps&, struct SaliencyStatistics*,
    const std::function<bool(double)>&, SaliencyWorkspace*);
};

/// Called with the fraction done in [0, 1]; return false to abort. Called from the calling thread.
using ProgressFunction = std::function<bool(double)>;

/// The voting radius R = ceil(3σ) in pixels: a pixel's field depends on tokens within R.
int VotingRadius(double scale);

/// Pixels of input needed around an output region so that its field is exact (when the
/// detector is local, i.e. LowThreshold == HighThreshold): R (at least the tokens' tangents'
/// reach of 6 px when TokenTangentWeight > 0) plus the detector's own support and the blur's.
int InputMargin(const SaliencyParameters& parameters);

/// True when the edge detector is local (no hysteresis), i.e. pieces may be computed from
/// inputs cropped to `InputMargin` around them.
bool IsLocalDetector(const SaliencyParameters& parameters);

/// Throws SaliencyError if the parameters are out of range.
void ValidateParameters(const SaliencyParameters& parameters);

/**
 * Grey intensities in [0, 1] from `count` pixels of `components` interleaved values: 1 = grey,
 * 2 = grey + alpha, 3 = RGB, 4 = RGBA (Rec. 601 luma 0.299 R + 0.587 G + 0.114 B; alpha is
 * ignored). Integer types are divided by their maximum (negative values become 0); floating
 * types are taken as they are (expected in [0, 1]). Throws SaliencyError for other component
 * counts. Non-finite values stay non-finite (see ReplaceNonFinite).
 */
template <typename T>
void ConvertToGrey(const T* pixels, int components, std::size_t count, float* grey)
{
  if (components < 1 || components > 4)
  {
    throw SaliencyError("a photo must have 1 to 4 components (grey, grey+alpha, RGB, RGBA), got " +
      std::to_string(components));
  }
  const double scale = std::numeric_limits<T>::is_integer
    ? 1.0 / static_cast<double>(std::numeric_limits<T>::max())
    : 1.0;
  const auto value = [scale](T v)
  {
    const double d = static_cast<double>(v) * scale;
    return std::numeric_limits<T>::is_integer && d < 0.0 ? 0.0 : d;
  };
  for (std::size_t i = 0; i < count; ++i)
  {
    const T* p = pixels + i * components;
    grey[i] = static_cast<float>(components < 3
        ? value(p[0])
        : 0.299 * value(p[0]) + 0.587 * value(p[1]) + 0.114 * value(p[2]));
  }
}

/// Replaces NaN/Inf pixels by 0 in place; returns how many there were.
std::size_t ReplaceNonFinite(float* grey, std::size_t count);

/// Edge tokens of the whole grey image (sorted by Y then X). Non-finite pixels must have been
/// replaced already. `*thresholdScale` (when given) receives the factor s the thresholds were
/// scaled by (1 when absolute; see "Low-contrast photos").
std::vector<SaliencyToken> ExtractTokens(const float* grey, int width, int height,
  const SaliencyParameters& parameters, double* thresholdScale = nullptr);

/**
 * Dense tensor voting of `grey` (width × height) evaluated on `region` (inside the image), into
 * `maps`. Returns false if `progress` asked to abort. Throws SaliencyError on bad input.
 * `grey` is modified only to replace non-finite pixels by 0.
 */
bool ComputeSaliency(float* grey, int width, int height, const PixelRegion& region,
  const SaliencyParameters& parameters, const SaliencyMaps& maps,
  SaliencyStatistics* statistics = nullptr, const ProgressFunction& progress = {},
  SaliencyWorkspace* workspace = nullptr);

/// Voting of given tokens only (no edge detection): used by ComputeSaliency and by tests.
bool VoteTokens(const std::vector<SaliencyToken>& tokens, const PixelRegion& region,
  const SaliencyParameters& parameters, const SaliencyMaps& maps,
  SaliencyStatistics* statistics = nullptr, const ProgressFunction& progress = {},
  SaliencyWorkspace* workspace = nullptr);

/// The method `Automatic` would choose for this many tokens, region, σ and n (a cost model).
VotingMethod ChooseVotingMethod(
  std::size_t tokens, const PixelRegion& region, double scale, int angularExponent = 4);

/**
 * The instruction set the Fourier method's tile work runs with: "AVX2" on an x86-64 processor that
 * has it (GCC builds; pocketfft's vectors 8 floats wide, its transforms 1.8 × faster), else
 * "baseline" (the compiler's default, SSE2 on x86-64). Both give the same field: the same
 * operations per value, no FMA. Setting the environment variable `MONOCLE_SALIENCY_BASELINE=1`
 * forces "baseline" (read at every computation).
 */
const char* FourierInstructionSet();

/// Name of a method ("Automatic", "Direct", "Fourier").
const char* VotingMethodName(VotingMethod method);

} // namespace monocle

#endif
