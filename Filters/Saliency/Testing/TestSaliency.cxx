// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §2.1 (Filters/Saliency/Core/Saliency.h), its geometry: orientation, crests and
// junctions on synthetic images by both voting methods, and the Orientation map's tangents along
// step edges. The two implementations' agreement, pieces, thresholds and bad input are in
// TestSaliencyImplementation.cxx.
#include "EdgeTracer.h"
#include "SaliencyTestFields.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace monocle;
using namespace monocle::saliency_test;

namespace
{
// The crest position of CurveSaliency along the normal n through (x, y): the offset in
// [-range, range] (0.25 px steps, bilinear) with the largest value.
double CrestOffset(const Field& f, double x, double y, double nx, double ny, double range)
{
  double best = -1, bestOffset = 0;
  for (double t = -range; t <= range; t += 0.25)
  {
    const double px = x + t * nx, py = y + t * ny;
    const int ix = int(std::floor(px)), iy = int(std::floor(py));
    if (ix < 0 || iy < 0 || ix + 1 >= f.W || iy + 1 >= f.H)
      continue;
    const double ax = px - ix, ay = py - iy;
    const double v = (1 - ax) * (1 - ay) * f.At(f.CS, ix, iy) +
      ax * (1 - ay) * f.At(f.CS, ix + 1, iy) + (1 - ax) * ay * f.At(f.CS, ix, iy + 1) +
      ax * ay * f.At(f.CS, ix + 1, iy + 1);
    if (v > best)
    {
      best = v;
      bestOffset = t;
    }
  }
  return bestOffset;
}

// The junction map is scale-free (a ratio): it is read where a curve is salient, as the edge
// tracer does. Returns the distance from (jx, jy) to the largest JunctionSaliency among the
// pixels with Lambda1 >= minLambda1 within 6 px, and that value in *value.
double JunctionPeakDistance(const Field& f, int jx, int jy, float* value, float minLambda1 = 0.3f)
{
  float best = -1;
  double where = 1e9;
  for (int y = jy - 6; y <= jy + 6; ++y)
    for (int x = jx - 6; x <= jx + 6; ++x)
    {
      if (std::hypot(x - jx, y - jy) > 6 || f.At(f.L1, x, y) < minLambda1)
        continue;
      if (f.At(f.JS, x, y) > best)
      {
        best = f.At(f.JS, x, y);
        where = std::hypot(x - jx, y - jy);
      }
    }
  *value = best;
  return where;
}
} // namespace

class BothMethods : public ::testing::TestWithParam<VotingMethod>
{
};

// A straight step edge at 30°: θ is the line's direction and the crest lies on the line.
TEST_P(BothMethods, StraightLineOrientationAndCrest)
{
  cv::Mat img = Blank(200, 200);
  const double angle = 30.0 * M_PI / 180.0;
  const double cx = 100, cy = 100, dx = std::cos(angle), dy = std::sin(angle);
  // half-plane left of the line through (cx, cy) with direction (dx, dy), anti-aliased
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
    {
      const double side = -(x - cx) * dy + (y - cy) * dx; // signed distance
      img.at<float>(y, x) = float(std::min(1.0, std::max(0.0, 0.5 + side)));
    }
  const Field f = Compute(img, WithMethod(GetParam()));
  ASSERT_GT(f.Stats.Tokens, 100u);
  for (double t = -50; t <= 50; t += 10)
  {
    const double x = cx + t * dx, y = cy + t * dy;
    const double crest = CrestOffset(f, x, y, -dy, dx, 4.0);
    EXPECT_LE(std::fabs(crest), 1.0) << "at t=" << t;
    const double theta = f.At(f.Theta, int(std::lround(x)), int(std::lround(y)));
    EXPECT_LT(AngleDifference(theta, angle), 2.0 * M_PI / 180) << "at t=" << t;
    EXPECT_NEAR(f.At(f.CS, int(std::lround(x)), int(std::lround(y))), 1.0, 0.35);
  }
}

// A disk of radius 40: the crest is on the circle and θ is its tangent.
TEST_P(BothMethods, CircleOrientationAndCrest)
{
  cv::Mat img = Blank(160, 160);
  const double cx = 80, cy = 80, r = 40;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<float>(y, x) =
        float(std::min(1.0, std::max(0.0, 0.5 + r - std::hypot(x - cx, y - cy))));
  const Field f = Compute(img, WithMethod(GetParam()));
  for (int k = 0; k < 24; ++k)
  {
    const double a = 2 * M_PI * k / 24;
    const double x = cx + r * std::cos(a), y = cy + r * std::sin(a);
    EXPECT_LE(std::fabs(CrestOffset(f, x, y, std::cos(a), std::sin(a), 4.0)), 1.0) << k;
    const double theta = f.At(f.Theta, int(std::lround(x)), int(std::lround(y)));
    EXPECT_LT(AngleDifference(theta, a + M_PI / 2), 4.0 * M_PI / 180) << k;
  }
}

// L, T and X junctions of step edges (a rectangle's corner, three regions, a checkerboard) each
// give a JunctionSaliency maximum within 2 px; a straight part of an edge does not.
TEST_P(BothMethods, Junctions)
{
  cv::Mat g(200, 300, CV_32F, cv::Scalar(0.5f));
  cv::rectangle(g, { 30, 40 }, { 90, 130 }, 1.f, -1);     // L at (29.5, 39.5)
  cv::rectangle(g, { 120, 100 }, { 220, 160 }, 0.1f, -1); // T at (169.5, 99.5)
  cv::rectangle(g, { 120, 40 }, { 169, 99 }, 0.8f, -1);
  cv::rectangle(g, { 230, 70 }, { 259, 99 }, 1.f, -1); // X at (259.5, 99.5)
  cv::rectangle(g, { 260, 100 }, { 289, 129 }, 1.f, -1);
  cv::rectangle(g, { 260, 70 }, { 289, 99 }, 0.f, -1);
  cv::rectangle(g, { 230, 100 }, { 259, 129 }, 0.f, -1);
  const Field f = Compute(g, WithMethod(GetParam(), 3.0));
  float value = 0;
  EXPECT_LE(JunctionPeakDistance(f, 30, 40, &value), 2.0) << "L";
  EXPECT_GT(value, 0.1f) << "L";
  EXPECT_LE(JunctionPeakDistance(f, 170, 100, &value), 2.0) << "T";
  EXPECT_GT(value, 0.1f) << "T";
  EXPECT_LE(JunctionPeakDistance(f, 260, 100, &value), 2.0) << "X";
  EXPECT_GT(value, 0.1f) << "X";
  JunctionPeakDistance(f, 60, 40, &value);
  EXPECT_LT(value, 0.05f) << "straight top edge of the rectangle";
  JunctionPeakDistance(f, 30, 85, &value);
  EXPECT_LT(value, 0.05f) << "straight left edge of the rectangle";
  // the library's defaults: the blur (σ_d = 2) moves the junctions by at most σ_d + 1 px
  SaliencyParameters defaults;
  defaults.Method = GetParam();
  defaults.Scale = 3.0;
  const Field d = Compute(g, defaults);
  for (const auto& [x, y] : { std::pair<int, int>{ 30, 40 }, { 170, 100 }, { 260, 100 } })
  {
    EXPECT_LE(JunctionPeakDistance(d, x, y, &value), 3.0) << x << ", " << y;
    EXPECT_GT(value, 0.1f) << x << ", " << y;
  }
}

// The gaps of a dashed line are bridged: CurveSaliency in a gap > half of that on the dashes.
TEST_P(BothMethods, DashedLineGapsBridged)
{
  cv::Mat img(100, 260, CV_8U, cv::Scalar(0));
  for (int x = 20; x < 240; x += 18)
    cv::line(img, { x, 50 }, { x + 11, 50 }, 255, 2); // 12 px dashes, 6 px gaps
  cv::Mat grey;
  img.convertTo(grey, CV_32F, 1.0 / 255);
  const Field f = Compute(grey, WithMethod(GetParam()));
  const auto along = [&](int x)
  {
    float m = 0;
    for (int y = 46; y <= 54; ++y)
      m = std::max(m, f.At(f.CS, x, y));
    return m;
  };
  for (int x = 56; x < 200; x += 18)
  {
    const float dash = along(x + 6), gap = along(x + 14);
    EXPECT_GT(gap, 0.5f * dash) << "gap at x=" << x + 14;
  }
}

TEST_P(BothMethods, BlankImageIsAllZero)
{
  for (float level : { 0.f, 0.5f })
  {
    cv::Mat img(64, 80, CV_32F, cv::Scalar(level));
    const Field f = Compute(img, WithMethod(GetParam()));
    EXPECT_EQ(f.Stats.Tokens, 0u);
    for (const auto* m : { &f.L1, &f.L2, &f.Theta, &f.CS, &f.JS })
      for (float v : *m)
        ASSERT_EQ(v, 0.f);
  }
}

TEST_P(BothMethods, ThreadCountDoesNotChangeTheField)
{
  const cv::Mat photo = Photo(std::string(MONOCLE_DATA_DIR) + "/coffee.png");
  ASSERT_FALSE(photo.empty());
  SaliencyParameters p = WithMethod(GetParam());
  p.NumberOfThreads = 1;
  const Field one = Compute(photo, p);
  p.NumberOfThreads = 2;
  const Field two = Compute(photo, p);
  p.NumberOfThreads = 3;
  const Field three = Compute(photo, p);
  EXPECT_EQ(one.CS, two.CS);
  EXPECT_EQ(one.Theta, two.Theta);
  EXPECT_EQ(one.JS, three.JS);
  EXPECT_EQ(one.L1, three.L1);
}

INSTANTIATE_TEST_SUITE_P(Saliency, BothMethods,
  ::testing::Values(VotingMethod::Direct, VotingMethod::Fourier),
  [](const ::testing::TestParamInfo<VotingMethod>& info)
  { return std::string(VotingMethodName(info.param)); });

// "Tangents" (Saliency.h): the Orientation map along ideal straight step edges (256² images,
// binary and antialiased by 4×4 supersampling, the edge through (127.3, 128.1)) at 0–175° in 5°
// steps, the photo settings. Per angle, the median error at the pixels within 1 px of the edge and
// at its crest pixels (EdgeTracer::IsCrest), 40 px away from the border; the goal of the issue
// "one coarse click gives the whole edge" is a median ≤ 1° over the angles. With the tokens'
// tangents off (TokenTangentWeight 0, the votes alone) the same edges lean towards the rows.
namespace
{
struct TangentErrors
{
  double Median = 0, Worst = 0; // over the angles, of the per-angle medians (degrees)
};

TangentErrors StepEdgeTangentErrors(
  const monocle::SaliencyParameters& p, bool antialiased, bool crestOnly)
{
  const int W = 256, H = 256;
  std::vector<double> medians;
  for (int degrees = 0; degrees < 180; degrees += 5)
  {
    const double theta = degrees * M_PI / 180, nx = -std::sin(theta), ny = std::cos(theta);
    const auto side = [&](double x, double y) { return (x - 127.3) * nx + (y - 128.1) * ny; };
    std::vector<float> grey(std::size_t(W) * H);
    for (int y = 0; y < H; ++y)
    {
      for (int x = 0; x < W; ++x)
      {
        double value = side(x, y) > 0 ? 1 : 0;
        if (antialiased)
        {
          value = 0;
          for (int s = 0; s < 16; ++s)
          {
            value +=
              side(x - 0.375 + 0.25 * (s % 4), y - 0.375 + 0.25 * (s / 4)) > 0 ? 1.0 / 16 : 0;
          }
        }
        grey[std::size_t(y) * W + x] = float(value);
      }
    }
    std::vector<float> l1(grey.size()), l2(grey.size()), t(grey.size()), cs(grey.size()),
      js(grey.size());
    monocle::ComputeSaliency(grey.data(), W, H, { 0, 0, W, H }, p,
      { l1.data(), l2.data(), t.data(), cs.data(), js.data() });
    const monocle::EdgeTracer tracer({ W, H, cs.data(), l1.data(), t.data(), js.data() });
    std::vector<double> errors;
    for (int y = 40; y < H - 40; ++y)
    {
      for (int x = 40; x < W - 40; ++x)
      {
        if (std::fabs(side(x, y)) > 1.0 || (crestOnly && !tracer.IsCrest(x, y)))
        {
          continue;
        }
        double d = std::fabs(t[std::size_t(y) * W + x] - theta);
        d = std::min(d, M_PI - d);
        errors.push_back(d * 180 / M_PI);
      }
    }
    EXPECT_GT(errors.size(), 100u) << degrees;
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    medians.push_back(errors[errors.size() / 2]);
  }
  TangentErrors e;
  e.Worst = *std::max_element(medians.begin(), medians.end());
  std::nth_element(medians.begin(), medians.begin() + medians.size() / 2, medians.end());
  e.Median = medians[medians.size() / 2];
  return e;
}
} // namespace

TEST(Saliency, TangentsOfStraightStepEdges)
{
  // the photo settings (Saliency.h): Gaussian-derivative tokens and the tokens' tangents
  monocle::SaliencyParameters defaults;
  defaults.DerivativeScale = 2;
  defaults.LowThreshold = 0.15;
  defaults.HighThreshold = 0.4;
  defaults.TokenTangentWeight = 100;
  monocle::SaliencyParameters votes = defaults;
  votes.TokenTangentWeight = 0;
  for (bool antialiased : { false, true })
  {
    for (bool crestOnly : { false, true })
    {
      const TangentErrors with = StepEdgeTangentErrors(defaults, antialiased, crestOnly);
      const TangentErrors without = StepEdgeTangentErrors(votes, antialiased, crestOnly);
      std::printf("%s edges, %s: median %.2f°, worst angle %.2f° (votes alone: %.2f°, %.2f°)\n",
        antialiased ? "antialiased" : "binary", crestOnly ? "crest pixels" : "within 1 px",
        with.Median, with.Worst, without.Median, without.Worst);
      EXPECT_LE(with.Median, 0.5);
      EXPECT_LE(with.Worst, 1.0);
      EXPECT_GT(without.Worst, 2.0); // what the tokens' tangents correct
    }
  }
  monocle::SaliencyParameters bad = defaults;
  bad.TokenTangentWeight = -1;
  EXPECT_THROW(monocle::ValidateParameters(bad), monocle::SaliencyError);
}
