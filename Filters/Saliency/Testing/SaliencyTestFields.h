// SPDX-License-Identifier: BSD-3-Clause
// What the tests of §2.1 (TestSaliency.cxx, TestSaliencyImplementation.cxx) share: the field
// computed into plain vectors, the paper's token settings, synthetic and photo inputs.
#ifndef MonocleSaliencyTestFields_h
#define MonocleSaliencyTestFields_h

#include "Saliency.h"
#include "TestPhotos.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace monocle
{
namespace saliency_test
{
struct Field
{
  int W = 0, H = 0;
  std::vector<float> L1, L2, Theta, CS, JS;
  SaliencyStatistics Stats;
  float At(const std::vector<float>& m, int x, int y) const { return m[std::size_t(y) * W + x]; }
};

inline SaliencyMaps MapsOf(Field& f)
{
  SaliencyMaps m;
  m.Lambda1 = f.L1.data();
  m.Lambda2 = f.L2.data();
  m.Orientation = f.Theta.data();
  m.CurveSaliency = f.CS.data();
  m.JunctionSaliency = f.JS.data();
  return m;
}

inline Field Compute(const cv::Mat& grey, const SaliencyParameters& p, PixelRegion region = {})
{
  cv::Mat g;
  grey.convertTo(g, CV_32F);
  if (region.Width == 0)
  {
    region = { 0, 0, g.cols, g.rows };
  }
  Field f;
  f.W = region.Width;
  f.H = region.Height;
  const std::size_t n = std::size_t(f.W) * f.H;
  for (auto* m : { &f.L1, &f.L2, &f.Theta, &f.CS, &f.JS })
  {
    m->assign(n, -1.f);
  }
  EXPECT_TRUE(ComputeSaliency(g.ptr<float>(), g.cols, g.rows, region, p, MapsOf(f), &f.Stats));
  return f;
}

// The paper's tokens (Sobel at 0.25/0.6, voted tangents), which these cases were written for;
// the library's defaults blur first (DerivativeScale 2), which rounds a corner's junction by
// about σ_d, and turn the tangents towards the tokens' (tested apart: the derivative scale in
// TestSaliencyImplementation.cxx, the tangents in TestSaliency.cxx).
inline SaliencyParameters WithMethod(VotingMethod m, double sigma = 5.0)
{
  SaliencyParameters p;
  p.Method = m;
  p.Scale = sigma;
  p.DerivativeScale = 0;
  p.LowThreshold = 0.25;
  p.HighThreshold = 0.6;
  p.TokenTangentWeight = 0;
  return p;
}

inline double AngleDifference(double a, double b) // for axial angles (mod π)
{
  double d = std::fmod(std::fabs(a - b), M_PI);
  return std::min(d, M_PI - d);
}

inline cv::Mat Blank(int w = 160, int h = 160)
{
  return cv::Mat(h, w, CV_32F, cv::Scalar(0.f));
}

// The photo as [0, 1] grey floats, rows bottom-up as VTK's readers deliver them.
inline cv::Mat Photo(const std::string& path)
{
  return monocle::testing::GreyPhoto(path, true);
}

inline double MaxOf(const std::vector<float>& v)
{
  double m = 0;
  for (float x : v)
    m = std::max(m, double(x));
  return m;
}

inline double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, double(std::fabs(a[i] - b[i])));
  return m;
}
} // namespace saliency_test
} // namespace monocle

#endif
