// SPDX-License-Identifier: BSD-3-Clause
// §2.1 — the tokens: edge pixels (Canny's non-maximum suppression and hysteresis on the Sobel
// gradient) with their orientation and stick saliency from the structure tensor. The contract is
// in Saliency.h.
#include "SaliencyInternal.h"

#include "LargeBuffer.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace monocle
{
using namespace saliency;

namespace
{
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

// Low-contrast photos (see Saliency.h): the factor of the hysteresis thresholds, from the 99th
// percentile of the gradient magnitude sampled on a 4-pixel grid (a quarter of a millisecond at
// 1 MP, against the tens of the voting).
double ContrastThresholdScale(const cv::Mat& dx, const cv::Mat& dy, const SaliencyParameters& p)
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
} // namespace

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
} // namespace monocle
