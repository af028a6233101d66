// SPDX-License-Identifier: BSD-3-Clause
// §2.1 — tensor-voting saliency. The contract is in Saliency.h.
#include "Saliency.h"

#include "LargeBuffer.h"
#include "WorkQueue.h"

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

// pocketfft (BSD-3-Clause, Max-Planck-Society; the FFT of numpy and scipy), header-only: 2.5 ×
// faster than cv::dft on 1024² here (7.2 against 17.8 ms). Filters/Core/CMakeLists.txt finds it.
#define POCKETFFT_NO_MULTITHREADING // the tiles are spread over threads, not the transforms
#include <pocketfft_hdronly.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

namespace monocle
{
namespace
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
int DerivativeRadius(double derivativeScale)
{
  return static_cast<int>(std::ceil(3.0 * derivativeScale));
}

// Sobel's peak on a unit step blurred by σ_d, relative to its 4 on the sharp step: the discrete
// kernel's largest difference, so that the thresholds keep their units whatever σ_d is.
double StepGain(double derivativeScale)
{
  const int r = DerivativeRadius(derivativeScale);
  std::vector<double> g(std::size_t(2 * r + 1));
  double sum = 0;
  for (int i = -r; i <= r; ++i)
  {
    g[std::size_t(i + r)] = std::exp(-0.5 * i * i / (derivativeScale * derivativeScale));
    sum += g[std::size_t(i + r)];
  }
  // the blurred step rises by g[r]/sum between the two pixels beside it; Sobel's x part sees
  // the rise over two pixels (g[r-1] + g[r]) / sum, its [1 2 1] across sums to 4
  const double rise = (r > 0 ? g[std::size_t(r - 1)] + g[std::size_t(r)] : 1.0) / sum;
  return std::max(1.0, 1.0 / rise);
}

double Binomial(int n, int k)
{
  double r = 1.0;
  for (int i = 1; i <= k; ++i)
  {
    r = r * (n - k + i) / i;
  }
  return r;
}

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

// atan2 to about 1e-6 rad, several times faster than std::atan2: the eigen pass runs it on every
// pixel (a 7-term minimax polynomial of atan on [0, 1], then octant symmetry). The coefficients,
// highest degree first, are shared with the eigen pass's vector loop.
constexpr float AtanCoefficients[] = { -0.0040540580f, 0.0218612288f, -0.0559098861f, 0.0964200441f,
  -0.1390853351f, 0.1994653599f, -0.3332985605f };

inline float FastAtan2(float y, float x)
{
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = std::max(ax, ay), mn = std::min(ax, ay);
  const float a = mn / std::max(mx, std::numeric_limits<float>::min()); // atan2(0, 0) = 0
  const float s = a * a;
  float r = AtanCoefficients[0];
  for (int i = 1; i < 7; ++i)
  {
    r = r * s + AtanCoefficients[i];
  }
  r = r * s * a + a;
  r = ay > ax ? 1.57079637f - r : r;
  r = x < 0.f ? 3.14159274f - r : r;
  return y < 0.f ? -r : r;
}

// Turns the accumulated tangent tensors of `count` pixels (u0 = trace, z = (a − c) + 2ib, the
// real and imaginary parts `zStride` floats apart from one pixel to the next) into the five
// maps, from map index `first` on.
void EigenRow(const float* u0, const float* zr, const float* zi, int zStride, int count,
  const SaliencyMaps& maps, std::size_t first)
{
  float* lambda1 = maps.Lambda1 + first;
  float* lambda2 = maps.Lambda2 + first;
  float* curve = maps.CurveSaliency + first;
  float* junction = maps.JunctionSaliency + first;
  float* orientation = maps.Orientation + first;
  int x = 0;
#if CV_SIMD128
  // Four pixels at a time with OpenCV's universal intrinsics (SSE2, NEON…): the same operations
  // in the same order as the scalar loop below, which finishes the row.
  {
    using cv::v_float32x4;
    const v_float32x4 zero = cv::v_setzero_f32(), half = cv::v_setall_f32(0.5f),
                      tiny = cv::v_setall_f32(std::numeric_limits<float>::min()),
                      halfPi = cv::v_setall_f32(1.57079637f), pi = cv::v_setall_f32(3.14159274f),
                      piF = cv::v_setall_f32(static_cast<float>(M_PI));
    // The two layouts the callers have: {re, im} pairs, or separate arrays (the scalar loop
    // handles any other).
    const bool interleaved = zStride == 2 && zi == zr + 1;
    for (; (interleaved || zStride == 1) && x + 4 <= count; x += 4)
    {
      v_float32x4 re, im;
      if (interleaved)
      {
        cv::v_load_deinterleave(zr + 2 * x, re, im);
      }
      else
      {
        re = cv::v_load(zr + x);
        im = cv::v_load(zi + x);
      }
      const v_float32x4 u = cv::v_load(u0 + x);
      const v_float32x4 mag = cv::v_sqrt(re * re + im * im);
      const v_float32x4 l1 = cv::v_max(half * (u + mag), zero);
      const v_float32x4 l2 = cv::v_max(half * (u - mag), zero);
      cv::v_store(lambda1 + x, l1);
      cv::v_store(lambda2 + x, l2);
      cv::v_store(curve + x, l1 - l2);
      const v_float32x4 sum = l1 + l2;
      cv::v_store(junction + x, l1 * l2 / cv::v_max(sum * sum, tiny));
      const v_float32x4 ax = cv::v_abs(re), ay = cv::v_abs(im);
      const v_float32x4 a = cv::v_min(ax, ay) / cv::v_max(cv::v_max(ax, ay), tiny);
      const v_float32x4 s = a * a;
      v_float32x4 r = cv::v_setall_f32(AtanCoefficients[0]);
      for (int i = 1; i < 7; ++i)
      {
        r = r * s + cv::v_setall_f32(AtanCoefficients[i]);
      }
      r = r * s * a + a;
      r = cv::v_select(ay > ax, halfPi - r, r);
      r = cv::v_select(re < zero, pi - r, r);
      r = cv::v_select(im < zero, zero - r, r);
      v_float32x4 theta = half * r;
      theta = cv::v_select(theta < zero, theta + piF, theta);
      cv::v_store(orientation + x, cv::v_select(theta < piF, theta, zero));
    }
  }
#endif
  for (; x < count; ++x)
  {
    const float re = zr[x * zStride], im = zi[x * zStride];
    const float mag = std::sqrt(re * re + im * im);
    const float l1 = std::max(0.5f * (u0[x] + mag), 0.f);
    const float l2 = std::max(0.5f * (u0[x] - mag), 0.f);
    lambda1[x] = l1;
    lambda2[x] = l2;
    curve[x] = l1 - l2;
    const float sum = l1 + l2;
    // 0 where l1 + l2 = 0 (then l1 = l2 = 0)
    junction[x] = l1 * l2 / std::max(sum * sum, std::numeric_limits<float>::min());
    float theta = 0.5f * FastAtan2(im, re); // 0 where z = 0
    theta = theta < 0.f ? theta + static_cast<float>(M_PI) : theta;
    orientation[x] = theta < static_cast<float>(M_PI) ? theta : 0.f; // [0, π)
  }
}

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

// ------------------------------------------------------------------ Fourier (steerable)
struct TilePlan
{
  int CountX = 1, CountY = 1; // tiles
  int TileW = 0, TileH = 0;   // output pixels per tile (the last ones may be smaller)
  int FFTW = 0, FFTH = 0;     // padded FFT size
};

int HarmonicsNeeded(int n)
{
  return n + 3; // kernel harmonics 0, 2, ..., 2n+4 (negative ones by conjugation)
}

std::size_t FourierBytes(const TilePlan& plan, int threads, int n)
{
  const std::size_t cells = std::size_t(plan.FFTW) * plan.FFTH;
  // per thread: token spectrum and Z (complex), U0's half-plane; shared: the kernels' quarters
  return cells * (std::size_t(threads) * (8 + 4 + 8) + std::size_t(HarmonicsNeeded(n)) * 2);
}

// The tile layout must not depend on the number of threads (bit-identical results for any), so
// the memory budget is planned for PlanningThreads buffers; more threads hold more buffers.
constexpr int PlanningThreads = 2;

TilePlan PlanTiles(const PixelRegion& region, int radius, int n)
{
  // Keep the Fourier working set within 19 bytes per output pixel (at least 4 MB): smaller tiles
  // trade some padding overhead for a bounded memory footprint.
  const std::size_t budget =
    std::max<std::size_t>(std::size_t(19) * region.Width * region.Height, 4u << 20);
  TilePlan best;
  double bestCost = std::numeric_limits<double>::max();
  for (int ty = 1; ty <= 16; ++ty)
  {
    for (int tx = 1; tx <= 16; ++tx)
    {
      TilePlan plan;
      plan.CountX = tx;
      plan.CountY = ty;
      plan.TileW = (region.Width + tx - 1) / tx;
      plan.TileH = (region.Height + ty - 1) / ty;
      if ((tx > 1 && plan.TileW * (tx - 1) >= region.Width) ||
        (ty > 1 && plan.TileH * (ty - 1) >= region.Height))
      {
        continue; // an empty tile
      }
      plan.FFTW = cv::getOptimalDFTSize(plan.TileW + 2 * radius);
      plan.FFTH = cv::getOptimalDFTSize(plan.TileH + 2 * radius);
      const double cells = double(plan.FFTW) * plan.FFTH;
      // Measured with cv::dft here: ~11 ns per cell up to 640², ~15 ns beyond (cache), plus a
      // fixed cost per tile (token gathering, kernel access) of about 20,000 cells.
      const double perCell = std::max(plan.FFTW, plan.FFTH) > 700 ? 1.4 : 1.0;
      double cost = tx * ty * (cells * perCell + 20000.0);
      if (FourierBytes(plan, std::min(PlanningThreads, tx * ty), n) > budget)
      {
        cost *= 4; // allowed, but only if nothing fits
      }
      if (cost < bestCost)
      {
        bestCost = cost;
        best = plan;
      }
    }
  }
  return best;
}

// A Hermitian spectrum (that of a real image) is kept as its half-plane, the columns
// u = 0 .. fw/2, the others being F(v, u) = conj(F(−v, −u)).
int HalfWidth(int fw)
{
  return fw / 2 + 1;
}

// The kernel spectra are also conjugate-symmetric in v (ComputeKernelSpectra): only their rows
// 0 .. fh/2 are kept, and row v of the half-plane is the stored row `KernelRow` names, conjugated
// when `conjugate` is set.
const cfloat* KernelRow(const cv::Mat& W, int v, int fh, bool& conjugate)
{
  conjugate = v > fh / 2;
  return W.ptr<cfloat>(conjugate ? fh - v : v);
}

struct TileBuffers
{
  cv::Mat Tokens; // f_k, then its spectrum F_k; at the end the real u0
  cv::Mat U0;     // accumulated half-plane spectrum of u0; first it holds the real f_0
  cv::Mat Z;      // accumulated spectrum of z
  std::vector<cfloat> MirrorF, MirrorZ; // one row, reversed (see AccumulateHarmonic)
};

// The tile work in two builds of the same source: `baseline` (the compiler's default instruction
// set) and, on x86-64 with GCC, `avx2` (pocketfft's vectors 8 floats wide instead of 4: its
// transforms 1.8 × faster). Both do the same operations per value (no FMA), so they give the
// same field; VoteFourier picks one at run time.
namespace baseline
{
#include "SaliencyFourier.inl"
} // namespace baseline
} // namespace
} // namespace monocle

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX__)
#define MONOCLE_SALIENCY_AVX2 1
#pragma GCC push_options
#pragma GCC target("avx2")
// pocketfft sizes its vectors from __AVX__, which the pragma does not define. Its second copy
// gets a namespace of its own, so nothing compiled for AVX2 is shared with the baseline code.
#define __AVX__ 1
#define pocketfft pocketfft_avx2
#undef POCKETFFT_HDRONLY_H
#undef PYTHONIC_INCLUDE_NUMPY_FFT_POCKETFFT_HPP
#include <pocketfft_hdronly.hpp>
namespace monocle
{
namespace
{
namespace avx2
{
#include "SaliencyFourier.inl"
} // namespace avx2
} // namespace
} // namespace monocle
#undef pocketfft
#undef __AVX__
#pragma GCC pop_options
#endif

namespace monocle
{
namespace
{
// Kernel spectra W_j, j = 0, 2, ..., 2n+4, for the tile FFT size: w_j(d) = κ G(|d|) e^{ijφ(d)}
// for 0 < |d| ≤ R, stored at d mod P. w_j is even (j is even), so W_j(−ω) = W_j(ω) and
// W_{−j} = conj(W_j): only the half-plane u = 0 .. fw/2 is kept (HalfWidth columns). And
// w_j(x, −y) = conj(w_j(x, y)), so W_j(u, v) = conj(W_j(u, −v)): of that half-plane only the rows
// v = 0 .. fh/2 are kept (KernelRow gives the others), a quarter of the spectrum. Tokens are
// buffered at (pos − tile origin) mod P, so the tile's own pixels come out in the first rows of
// the inverse transform; P ≥ T + 2R keeps the circular convolution free of wrap-around on them.
std::vector<cv::Mat> ComputeKernelSpectra(double sigma, int radius, int n, int fw, int fh)
{
  const double kappa = Normalisation(sigma);
  std::vector<cv::Mat> spectra;
  cv::Mat w(fh, fw, CV_32FC2);
  for (int h = 0; h < HarmonicsNeeded(n); ++h)
  {
    const int j = 2 * h;
    w.setTo(cv::Scalar::all(0));
    for (int dy = -radius; dy <= radius; ++dy)
    {
      for (int dx = -radius; dx <= radius; ++dx)
      {
        const int r2 = dx * dx + dy * dy;
        if (r2 == 0 || r2 > radius * radius)
        {
          continue;
        }
        const double g = kappa * std::exp(-r2 / (2.0 * sigma * sigma));
        const double phi = std::atan2(double(dy), double(dx));
        const int row = (dy + fh) % fh;
        const int col = (dx + fw) % fw;
        w.at<cv::Vec2f>(row, col) = cv::Vec2f(
          static_cast<float>(g * std::cos(j * phi)), static_cast<float>(g * std::sin(j * phi)));
      }
    }
    cfloat* d = w.ptr<cfloat>();
    pocketfft::c2c(baseline::FFTShape(fh, fw), baseline::FFTStride(w), baseline::FFTStride(w),
      { 0, 1 }, pocketfft::FORWARD, d, d, 1.f, 1);
    spectra.push_back(w(cv::Range(0, fh / 2 + 1), cv::Range(0, HalfWidth(fw))).clone());
  }
  return spectra;
}

} // namespace

// What a workspace keeps between runs: the kernel spectra, which depend only on (σ, n, tile FFT
// size), and each thread's tile buffers, so that re-running (a slider moved in ParaView, a
// benchmark loop) neither recomputes the kernels nor page-faults fresh buffers in.
struct SaliencyWorkspace::Internals
{
  double Sigma = -1;
  int N = 0, FW = 0, FH = 0;
  std::vector<cv::Mat> Kernels;
  std::vector<TileBuffers> Tiles;
};

SaliencyWorkspace::SaliencyWorkspace()
  : Impl(new Internals)
{
}

SaliencyWorkspace::~SaliencyWorkspace() = default;

void SaliencyWorkspace::Release()
{
  this->Impl.reset(new Internals);
}

std::size_t SaliencyWorkspace::GetBytes() const
{
  std::size_t bytes = 0;
  for (const cv::Mat& m : this->Impl->Kernels)
  {
    bytes += m.total() * m.elemSize();
  }
  for (const TileBuffers& t : this->Impl->Tiles)
  {
    for (const cv::Mat* m : { &t.Tokens, &t.U0, &t.Z })
    {
      bytes += m->total() * m->elemSize();
    }
  }
  return bytes;
}

namespace
{
#ifdef MONOCLE_SALIENCY_AVX2
bool UseAVX2()
{
  const char* baseline = std::getenv("MONOCLE_SALIENCY_BASELINE");
  return __builtin_cpu_supports("avx2") && !(baseline && *baseline && baseline[0] != '0');
}
#endif

bool VoteFourier(const std::vector<SaliencyToken>& tokens, const PixelRegion& region,
  const SaliencyParameters& p, const SaliencyMaps& maps, SaliencyStatistics* stats,
  const ProgressFunction& progress, SaliencyWorkspace::Internals& ws)
{
  const int radius = VotingRadius(p.Scale);
  const int n = p.AngularExponent;
  const int threads = WorkQueue::ThreadCount(p.NumberOfThreads);
  const TilePlan plan = PlanTiles(region, radius, n);
  const int fw = plan.FFTW, fh = plan.FFTH;
  if (stats)
  {
    stats->Tiles = plan.CountX * plan.CountY;
    stats->TileFFTWidth = fw;
    stats->TileFFTHeight = fh;
  }
  const auto c = HarmonicCoefficients(n);
  const float kappa = static_cast<float>(Normalisation(p.Scale));
  if (ws.Sigma != p.Scale || ws.N != n || ws.FW != fw || ws.FH != fh)
  {
    ws.Kernels.clear(); // free the old ones first: never two sets at once
    ws.Kernels = ComputeKernelSpectra(p.Scale, radius, n, fw, fh);
    ws.Sigma = p.Scale;
    ws.N = n;
    ws.FW = fw;
    ws.FH = fh;
  }
  const std::vector<cv::Mat>& W = ws.Kernels;
  const int hw = HalfWidth(fw);
  if (ws.Tiles.size() > std::size_t(threads))
  {
    ws.Tiles.resize(threads);
  }
  for (TileBuffers& t : ws.Tiles)
  {
    if (t.Tokens.rows != fh || t.Tokens.cols != fw)
    {
      t = TileBuffers(); // release before allocating another size
    }
  }
  ws.Tiles.resize(threads);
  std::vector<TileBuffers>& buffers = ws.Tiles;
  std::mutex buffersMutex;
  std::vector<int> freeBuffers;
  for (int i = 0; i < threads; ++i)
  {
    freeBuffers.push_back(i);
  }

#ifdef MONOCLE_SALIENCY_AVX2
  const bool useAVX2 = UseAVX2();
#endif
  WorkQueue queue(threads, plan.CountX * plan.CountY);
  return queue.Run(
    [&](int tile)
    {
      int slot;
      {
        std::lock_guard<std::mutex> lock(buffersMutex);
        slot = freeBuffers.back();
        freeBuffers.pop_back();
      }
      TileBuffers& b = buffers[slot];
      for (const auto& [m, cols] : { std::pair<cv::Mat*, int>(&b.Tokens, fw),
             std::pair<cv::Mat*, int>(&b.U0, hw), std::pair<cv::Mat*, int>(&b.Z, fw) })
      {
        if (m->rows != fh || m->cols != cols)
        {
          m->create(fh, cols, CV_32FC2);
          AdviseHugePages(m->data, m->total() * m->elemSize());
        }
      }
      const int tx = tile % plan.CountX, ty = tile / plan.CountX;
      PixelRegion out;
      out.X0 = region.X0 + tx * plan.TileW;
      out.Y0 = region.Y0 + ty * plan.TileH;
      out.Width = std::min(plan.TileW, region.X0 + region.Width - out.X0);
      out.Height = std::min(plan.TileH, region.Y0 + region.Height - out.Y0);
      const auto near = TokensNear(tokens, out, radius);
#ifdef MONOCLE_SALIENCY_AVX2
      if (useAVX2)
      {
        avx2::VoteTile(near, region, out, n, W, c, kappa, b, maps);
      }
      else
#endif
      {
        baseline::VoteTile(near, region, out, n, W, c, kappa, b, maps);
      }
      std::lock_guard<std::mutex> lock(buffersMutex);
      freeBuffers.push_back(slot);
    },
    progress);
}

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

const char* FourierInstructionSet()
{
#ifdef MONOCLE_SALIENCY_AVX2
  return UseAVX2() ? "AVX2" : "baseline";
#else
  return "baseline";
#endif
}

int VotingRadius(double scale)
{
  return static_cast<int>(std::ceil(3.0 * scale));
}

int InputMargin(const SaliencyParameters& parameters)
{
  return VotingRadius(parameters.Scale) + DetectorSupport +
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

// Low-contrast photos (see Saliency.h): the factor of the hysteresis thresholds, from the 99th
// percentile of the gradient magnitude sampled on a 4-pixel grid (a quarter of a millisecond at
// 1 MP, against the tens of the voting).
static double ContrastThresholdScale(
  const cv::Mat& dx, const cv::Mat& dy, const SaliencyParameters& p)
{
  if (!(p.ContrastReference > 0.0) || IsLocalDetector(p))
  {
    return 1.0;
  }
  std::vector<float> magnitudes;
  magnitudes.reserve(std::size_t((dx.rows + 3) / 4) * std::size_t((dx.cols + 3) / 4));
  for (int y = 0; y < dx.rows; y += 4)
  {
    const short* gx = dx.ptr<short>(y);
    const short* gy = dy.ptr<short>(y);
    for (int x = 0; x < dx.cols; x += 4)
    {
      magnitudes.push_back(std::hypot(float(gx[x]), float(gy[x])) / GradientQuantum);
    }
  }
  const auto at = magnitudes.begin() + std::ptrdiff_t(0.99 * double(magnitudes.size() - 1));
  std::nth_element(magnitudes.begin(), at, magnitudes.end());
  return std::min(1.0, std::max(0.1, double(*at) / p.ContrastReference));
}

std::vector<SaliencyToken> ExtractTokens(
  const float* grey, int width, int height, const SaliencyParameters& p, double* thresholdScale)
{
  ValidateParameters(p);
  if (width <= 0 || height <= 0 || !grey)
  {
    throw SaliencyError("the image is empty");
  }
  const cv::Mat image(height, width, CV_32F, const_cast<float*>(grey));
  // The gradient is kept only as Canny's CV_16S input (4 bytes per pixel for both components);
  // the float Sobel result is a transient.
  cv::Mat dx(height, width, CV_16S), dy(height, width, CV_16S), edges(height, width, CV_8U);
  for (cv::Mat* m : { &dx, &dy, &edges })
  {
    AdviseHugePages(m->data, m->total() * m->elemSize());
  }
  {
    cv::Mat g(height, width, CV_32F);
    AdviseHugePages(g.data, g.total() * g.elemSize());
    // Gaussian-derivative tokens (see "Tokens" in Saliency.h): the blur's kernel reaches
    // DerivativeRadius pixels; the gradient is rescaled so that a unit step still gives 4.
    cv::Mat source = image;
    double gain = 1.0;
    if (p.DerivativeScale > 0.0)
    {
      const int r = DerivativeRadius(p.DerivativeScale);
      cv::GaussianBlur(image, source, cv::Size(2 * r + 1, 2 * r + 1), p.DerivativeScale,
        p.DerivativeScale, cv::BORDER_REPLICATE);
      gain = StepGain(p.DerivativeScale);
    }
    cv::Sobel(source, g, CV_32F, 1, 0, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
    g.convertTo(dx, CV_16S, GradientQuantum * gain);
    cv::Sobel(source, g, CV_32F, 0, 1, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
    g.convertTo(dy, CV_16S, GradientQuantum * gain);
  }
  const double scale = ContrastThresholdScale(dx, dy, p);
  if (thresholdScale)
  {
    *thresholdScale = scale;
  }
  cv::Canny(dx, dy, edges, scale * p.LowThreshold * GradientQuantum,
    scale * p.HighThreshold * GradientQuantum, true);

  float window[2 * TensorHalf + 1];
  for (int d = -TensorHalf; d <= TensorHalf; ++d)
  {
    window[d + TensorHalf] = std::exp(-0.5f * d * d);
  }
  std::vector<SaliencyToken> tokens;
  for (int y = 0; y < height; ++y)
  {
    const unsigned char* e = edges.ptr<unsigned char>(y);
    for (int x = 0; x < width; ++x)
    {
      if (!e[x])
      {
        continue;
      }
      // Structure tensor in a 5×5 Gaussian window (clamped at the image border).
      double jxx = 0, jxy = 0, jyy = 0;
      for (int wy = -TensorHalf; wy <= TensorHalf; ++wy)
      {
        const int yy = std::min(std::max(y + wy, 0), height - 1);
        const short* rx = dx.ptr<short>(yy);
        const short* ry = dy.ptr<short>(yy);
        for (int wx = -TensorHalf; wx <= TensorHalf; ++wx)
        {
          const int xx = std::min(std::max(x + wx, 0), width - 1);
          const double w = window[wy + TensorHalf] * window[wx + TensorHalf];
          const double gx = rx[xx], gy = ry[xx];
          jxx += w * gx * gx;
          jxy += w * gx * gy;
          jyy += w * gy * gy;
        }
      }
      const double half = 0.5 * (jxx - jyy);
      const double root = std::sqrt(half * half + jxy * jxy);
      const double mu1 = 0.5 * (jxx + jyy) + root;
      const double mu2 = std::max(0.5 * (jxx + jyy) - root, 0.0);
      if (!(mu1 > 0.0))
      {
        continue;
      }
      SaliencyToken t;
      t.X = x;
      t.Y = y;
      t.Stick = static_cast<float>((mu1 - mu2) / mu1);
      t.Ball = static_cast<float>(mu2 / mu1);
      if (root > 0.0)
      {
        // (jxx − jyy) + 2i jxy = 2·root·e^{2iφ_normal}; the tangent is β = φ_normal + π/2.
        t.Cos2Beta = static_cast<float>(-half / root);
        t.Sin2Beta = static_cast<float>(-jxy / root);
      }
      tokens.push_back(t);
    }
  }
  return tokens;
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
  if (method == VotingMethod::Direct)
  {
    return VoteDirect(near, region, p, maps, progress);
  }
  SaliencyWorkspace::Internals local;
  return VoteFourier(near, region, p, maps, stats, progress, workspace ? *workspace->Impl : local);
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
