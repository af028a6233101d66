// SPDX-License-Identifier: BSD-3-Clause
// §2.1, beyond the paper — the Orientation map near the tokens turned towards their own tangents
// ("Tangents" in Saliency.h): the voted tangent of a grid-bound staircase of tokens leans towards
// the rows, the tokens' structure-tensor tangents, averaged along the edge, do not.
#include "Saliency.h"

#include "SaliencyInternal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace monocle
{
namespace saliency
{
namespace
{
// The tokens' tangents are averaged with a Gaussian of 3 px (cut at 2σ): a binary edge's
// staircase repeats every 1/tan(angle) pixels, and a single token's tangent is up to 2° off
// (measured on 256² binary step edges at 5°); the average along ±6 px is within 0.8°.
constexpr double SpreadSigma = 3.0;
constexpr int SpreadHalf = TangentSpread;
// Only pixels within this many pixels (Chebyshev) of a token are changed: the crests.
constexpr int NearToken = 2;
// Rows per band: the buffers are a band's, not the region's.
constexpr int Band = 64;
} // namespace

void RefineTangents(const std::vector<SaliencyToken>& tokens, const PixelRegion& region,
  double weight, const SaliencyMaps& maps)
{
  const int w = region.Width, halo = SpreadHalf;
  const int bw = w + 2 * halo;
  cv::Mat sum(Band + 2 * halo, bw, CV_32FC2), spread;
  cv::Mat near(Band, w, CV_8U);
  auto first = tokens.begin();
  for (int b0 = 0; b0 < region.Height; b0 += Band)
  {
    const int b1 = std::min(region.Height, b0 + Band);
    sum.setTo(cv::Scalar::all(0));
    near.setTo(cv::Scalar::all(0));
    // the tokens within the halo of rows [b0, b1) of the region, at their pixels
    const int y0 = region.Y0 + b0 - halo, y1 = region.Y0 + b1 + halo;
    first = std::lower_bound(
      first, tokens.end(), y0, [](const SaliencyToken& t, int y) { return t.Y < y; });
    for (auto it = first; it != tokens.end() && it->Y < y1; ++it)
    {
      const int i = it->X - region.X0 + halo, j = it->Y - region.Y0 - b0 + halo;
      if (i < 0 || i >= bw)
      {
        continue;
      }
      cv::Vec2f& z = sum.at<cv::Vec2f>(j, i);
      z[0] += it->Stick * it->Cos2Beta;
      z[1] += it->Stick * it->Sin2Beta;
      for (int dy = -NearToken; dy <= NearToken; ++dy)
      {
        const int r = j - halo + dy;
        if (r < 0 || r >= b1 - b0)
        {
          continue;
        }
        for (int dx = -NearToken; dx <= NearToken; ++dx)
        {
          const int c = i - halo + dx;
          if (c >= 0 && c < w)
          {
            near.at<unsigned char>(r, c) = 1;
          }
        }
      }
    }
    cv::GaussianBlur(sum, spread, cv::Size(2 * SpreadHalf + 1, 2 * SpreadHalf + 1), SpreadSigma,
      SpreadSigma, cv::BORDER_CONSTANT);
    for (int j = b0; j < b1; ++j)
    {
      const unsigned char* n = near.ptr<unsigned char>(j - b0);
      const cv::Vec2f* z = spread.ptr<cv::Vec2f>(j - b0 + halo) + halo;
      for (int i = 0; i < w; ++i)
      {
        if (!n[i])
        {
          continue;
        }
        // single precision: the maps are floats, and this trigonometry in double was 12 % of the
        // saliency's time (perf, 1024² coffee photo)
        const std::size_t m = std::size_t(j) * w + i;
        const float twoTheta = 2.f * maps.Orientation[m];
        const float deviator = maps.Lambda1[m] - maps.Lambda2[m];
        const float re = deviator * std::cos(twoTheta) + float(weight) * z[i][0];
        const float im = deviator * std::sin(twoTheta) + float(weight) * z[i][1];
        if (re == 0.f && im == 0.f)
        {
          continue;
        }
        float t = 0.5f * std::atan2(im, re);
        if (t < 0.f)
        {
          t += float(M_PI);
        }
        // [0, π): a rounding up to π is the same tangent as 0
        maps.Orientation[m] =
          t >= float(M_PI) ? 0.f : std::min(t, std::nextafter(float(M_PI), 0.f));
      }
    }
  }
}
} // namespace saliency
} // namespace monocle
