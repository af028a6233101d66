// SPDX-License-Identifier: BSD-3-Clause
// What the §2.2–2.3 Core tests (TestEdgeTracer*.cxx) share: a saliency field kept alive
// with its view, the paper's and the photo settings, photos, and tracing a click.
#ifndef monocle_TestEdgeTracerHelpers_h
#define monocle_TestEdgeTracerHelpers_h

#include "EdgeTracer.h"
#include "Saliency.h"
#include "SharedData.h"
#include "TestPhotos.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace monocle;

namespace
{
// A saliency field kept alive with its view.
struct Field
{
  int W = 0, H = 0;
  std::vector<float> L1, L2, Theta, CS, JS;
  SaliencyView View() const
  {
    SaliencyView v;
    v.Width = W;
    v.Height = H;
    v.CurveSaliency = CS.data();
    v.Lambda1 = L1.data();
    v.Orientation = Theta.data();
    v.JunctionSaliency = JS.data();
    return v;
  }
};

// The paper's §2.1–2.3 settings, which the synthetic cases below were written for: Sobel tokens
// at thresholds 0.25/0.6, the voted tangents, every junction and corner stopping a curve (the
// library's defaults today, set explicitly so that the cases keep their meaning when the photo
// settings become the defaults).
// The photo settings (RESULTS.md, "Whole human edges"): Gaussian-derivative tokens at 0.15/0.4,
// the tokens' tangents, and the tracer's crossing.
inline SaliencyParameters PhotoSaliency(double sigma)
{
  SaliencyParameters p;
  p.Scale = sigma;
  p.DerivativeScale = 2;
  p.LowThreshold = 0.15;
  p.HighThreshold = 0.4;
  p.TokenTangentWeight = 100;
  return p;
}

inline EdgeTracerParameters PhotoTracing()
{
  EdgeTracerParameters p;
  p.BridgeLength = 8;
  return p;
}

inline SaliencyParameters PaperSaliency(double sigma)
{
  SaliencyParameters p;
  p.Scale = sigma;
  p.DerivativeScale = 0;
  p.LowThreshold = 0.25;
  p.HighThreshold = 0.6;
  p.TokenTangentWeight = 0;
  return p;
}

inline EdgeTracerParameters PaperTracing()
{
  EdgeTracerParameters p;
  p.BridgeLength = 0;
  p.FollowCorners = false;
  return p;
}

inline Field Saliency(const cv::Mat& grey, SaliencyParameters p)
{
  cv::Mat g;
  grey.convertTo(g, CV_32F);
  Field f;
  f.W = g.cols;
  f.H = g.rows;
  const std::size_t n = std::size_t(f.W) * f.H;
  for (auto* m : { &f.L1, &f.L2, &f.Theta, &f.CS, &f.JS })
    m->assign(n, 0.f);
  const SaliencyMaps maps{ f.L1.data(), f.L2.data(), f.Theta.data(), f.CS.data(), f.JS.data() };
  EXPECT_TRUE(ComputeSaliency(g.ptr<float>(), f.W, f.H, { 0, 0, f.W, f.H }, p, maps));
  return f;
}

inline Field Saliency(const cv::Mat& grey, double sigma)
{
  return Saliency(grey, PaperSaliency(sigma));
}

inline cv::Mat Photo(const std::string& path)
{
  return monocle::testing::GreyPhoto(path, false);
}

inline bool SameChain(const TracedEdge& a, const TracedEdge& b)
{
  if (a.Points.size() != b.Points.size() || a.Closed != b.Closed)
    return false;
  for (std::size_t i = 0; i < a.Points.size(); ++i)
  {
    const EdgePoint &p = a.Points[i], &q = b.Points[i];
    if (p.X != q.X || p.Y != q.Y || p.SubX != q.SubX || p.SubY != q.SubY ||
      p.TangentX != q.TangentX || p.TangentY != q.TangentY)
      return false;
  }
  return true;
}

inline TracedEdge TraceClick(
  const EdgeTracer& tracer, double x, double y, std::string* reason = nullptr)
{
  int cx, cy;
  std::string why;
  if (!tracer.FindEdge(x, y, &cx, &cy, &why))
  {
    if (reason)
      *reason = why;
    return {};
  }
  return tracer.Trace(cx, cy);
}
} // namespace

#endif
