// SPDX-License-Identifier: BSD-3-Clause
// §2.1 — the eigen pass shared by both voting methods: the accumulated tangent tensors into
// λ1, λ2, the orientation and the curve and junction saliencies. The contract is in Saliency.h.
#include "SaliencyInternal.h"

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle
{
namespace saliency
{
namespace
{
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
} // namespace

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
} // namespace saliency
} // namespace monocle
