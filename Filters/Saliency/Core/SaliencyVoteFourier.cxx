// SPDX-License-Identifier: BSD-3-Clause
// §2.1 — voting by steerable filters: the stick field is a sum of n + 3 angular harmonics, each a
// convolution done by FFT on tiles of the output region (SaliencyFourier.inl holds the tile work,
// built twice: baseline and AVX2). The contract is in Saliency.h.
#include "SaliencyInternal.h"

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
namespace saliency
{
namespace
{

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
} // namespace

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

namespace
{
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
} // namespace saliency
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
namespace saliency
{
namespace
{
namespace avx2
{
#include "SaliencyFourier.inl"
} // namespace avx2
} // namespace
} // namespace saliency
} // namespace monocle
#undef pocketfft
#undef __AVX__
#pragma GCC pop_options
#endif

namespace monocle
{
namespace saliency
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
} // namespace saliency
using namespace saliency;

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

namespace saliency
{
namespace
{
#ifdef MONOCLE_SALIENCY_AVX2
bool UseAVX2()
{
  const char* baseline = std::getenv("MONOCLE_SALIENCY_BASELINE");
  return __builtin_cpu_supports("avx2") && !(baseline && *baseline && baseline[0] != '0');
}
#endif
} // namespace

bool VoteFourier(const std::vector<SaliencyToken>& tokens, const PixelRegion& region,
  const SaliencyParameters& p, const SaliencyMaps& maps, SaliencyStatistics* stats,
  const ProgressFunction& progress, SaliencyWorkspace::Internals* workspace)
{
  SaliencyWorkspace::Internals local;
  SaliencyWorkspace::Internals& ws = workspace ? *workspace : local;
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
} // namespace saliency

const char* FourierInstructionSet()
{
#ifdef MONOCLE_SALIENCY_AVX2
  return UseAVX2() ? "AVX2" : "baseline";
#else
  return "baseline";
#endif
}
} // namespace monocle
