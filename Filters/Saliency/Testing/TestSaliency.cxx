// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §2.1 (Filters/Saliency/Core/Saliency.h): geometry on synthetic images, the agreement of
// the two implementations on real photos, threads, pieces and bad input.
#include "EdgeTracer.h"
#include "Saliency.h"
#include "SharedData.h"
#include "TestPhotos.h"

#include <cstdlib>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace monocle;

namespace
{
struct Field
{
  int W = 0, H = 0;
  std::vector<float> L1, L2, Theta, CS, JS;
  SaliencyStatistics Stats;
  float At(const std::vector<float>& m, int x, int y) const { return m[std::size_t(y) * W + x]; }
};

SaliencyMaps MapsOf(Field& f)
{
  SaliencyMaps m;
  m.Lambda1 = f.L1.data();
  m.Lambda2 = f.L2.data();
  m.Orientation = f.Theta.data();
  m.CurveSaliency = f.CS.data();
  m.JunctionSaliency = f.JS.data();
  return m;
}

Field Compute(const cv::Mat& grey, const SaliencyParameters& p, PixelRegion region = {})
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
// about σ_d, and turn the tangents towards the tokens' (tested apart, below).
SaliencyParameters WithMethod(VotingMethod m, double sigma = 5.0)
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

double AngleDifference(double a, double b) // for axial angles (mod π)
{
  double d = std::fmod(std::fabs(a - b), M_PI);
  return std::min(d, M_PI - d);
}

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

cv::Mat Blank(int w = 160, int h = 160)
{
  return cv::Mat(h, w, CV_32F, cv::Scalar(0.f));
}

// The photo as [0, 1] grey floats, rows bottom-up as VTK's readers deliver them.
cv::Mat Photo(const std::string& path)
{
  return monocle::testing::GreyPhoto(path, true);
}

double MaxOf(const std::vector<float>& v)
{
  double m = 0;
  for (float x : v)
    m = std::max(m, double(x));
  return m;
}

double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, double(std::fabs(a[i] - b[i])));
  return m;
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

// The direct and the Fourier implementations compute the same field on real photos.
TEST(Saliency, DirectAndFourierAgreeOnPhotos)
{
  std::vector<std::string> photos = { std::string(MONOCLE_DATA_DIR) + "/coffee.png" };
  for (const char* name : { "opencv_building.jpg", "sklearn_china.jpg", "opencv_box.png" })
  {
    const std::string path = monocle::testing::OpenPhoto(name); // bundled or shared
    if (!path.empty())
      photos.push_back(path);
  }
  for (const std::string& path : photos)
  {
    const cv::Mat photo = Photo(path);
    ASSERT_FALSE(photo.empty()) << path;
    for (double sigma : { 2.0, 5.0, 9.0 })
    {
      const Field d = Compute(photo, WithMethod(VotingMethod::Direct, sigma));
      const Field f = Compute(photo, WithMethod(VotingMethod::Fourier, sigma));
      ASSERT_GT(d.Stats.Tokens, 1000u) << path;
      const double top = MaxOf(d.L1);
      const double err = std::max(
        { MaxDifference(d.L1, f.L1), MaxDifference(d.L2, f.L2), MaxDifference(d.CS, f.CS) });
      // docs/FILTERS.md quotes 4e-7–1.3e-6 of the field's maximum
      EXPECT_LE(err, 2e-6 * top) << path << " sigma " << sigma;
      // orientation where a curve is salient
      double worst = 0;
      for (std::size_t i = 0; i < d.CS.size(); ++i)
        if (d.CS[i] > 0.05 * top)
          worst = std::max(worst, AngleDifference(d.Theta[i], f.Theta[i]));
      EXPECT_LT(worst, 3e-6) << path << " sigma " << sigma; // quoted: ≤ 1.9e-6 rad
      std::cout << path << " sigma " << sigma << ": " << d.Stats.Tokens
                << " tokens, max |direct - fourier| / max = " << err / top << ", orientation "
                << worst << " rad\n";
    }
  }
}

// The AVX2 build of the Fourier tile work gives the very field of the baseline build (the same
// operations per value), on a photo and at two scales whose tiles have odd and even sizes.
TEST(Saliency, AVX2AndBaselineFourierAreIdentical)
{
  unsetenv("MONOCLE_SALIENCY_BASELINE");
  if (std::string(FourierInstructionSet()) != "AVX2")
  {
    GTEST_SKIP() << "no AVX2 build or processor: only the baseline exists here";
  }
  const cv::Mat photo = Photo(std::string(MONOCLE_DATA_DIR) + "/coffee.png");
  ASSERT_FALSE(photo.empty());
  for (double sigma : { 3.0, 7.0 })
  {
    const SaliencyParameters p = WithMethod(VotingMethod::Fourier, sigma);
    const Field fast = Compute(photo, p);
    setenv("MONOCLE_SALIENCY_BASELINE", "1", 1);
    EXPECT_STREQ(FourierInstructionSet(), "baseline");
    const Field base = Compute(photo, p);
    unsetenv("MONOCLE_SALIENCY_BASELINE");
    ASSERT_GT(MaxOf(base.L1), 0.5);
    EXPECT_EQ(MaxDifference(fast.L1, base.L1), 0.0) << sigma;
    EXPECT_EQ(MaxDifference(fast.L2, base.L2), 0.0) << sigma;
    EXPECT_EQ(MaxDifference(fast.Theta, base.Theta), 0.0) << sigma;
    std::cout << "sigma " << sigma << ": " << fast.Stats.Tiles << " tiles of "
              << fast.Stats.TileFFTWidth << " x " << fast.Stats.TileFFTHeight << "\n";
  }
}

// A piece computed from the input cropped to the piece plus InputMargin() equals the same piece
// of the whole-image field (local detector; Fourier tiles then differ, hence the 1e-5).
TEST(Saliency, PieceWithMarginEqualsWholeImage)
{
  const cv::Mat photo = Photo(std::string(MONOCLE_DATA_DIR) + "/coffee.png");
  ASSERT_FALSE(photo.empty());
  const PixelRegion piece{ 230, 90, 170, 140 };
  // the piece computed from the photo cropped to it plus InputMargin()
  const auto pieceOf = [&](const SaliencyParameters& p)
  {
    const int m = InputMargin(p);
    const cv::Rect crop(piece.X0 - m, piece.Y0 - m, piece.Width + 2 * m, piece.Height + 2 * m);
    return Compute(photo(crop).clone(), p, { m, m, piece.Width, piece.Height });
  };
  for (VotingMethod method : { VotingMethod::Direct, VotingMethod::Fourier })
    for (double derivativeScale : { 0.0, 2.0 }) // the blur widens the margin by its radius
    {
      SaliencyParameters p = WithMethod(method, 4.0);
      p.LowThreshold = p.HighThreshold = 0.4;
      p.DerivativeScale = derivativeScale;
      ASSERT_TRUE(IsLocalDetector(p));
      const Field whole = Compute(photo, p);
      const double top = MaxOf(whole.L1);
      const Field part = pieceOf(p);
      double err = 0;
      for (int y = 0; y < piece.Height; ++y)
        for (int x = 0; x < piece.Width; ++x)
          err = std::max(err,
            double(
              std::fabs(part.At(part.CS, x, y) - whole.At(whole.CS, piece.X0 + x, piece.Y0 + y))));
      EXPECT_LE(err, 1e-5 * top) << VotingMethodName(method);
    }
  // the tokens' tangents (TokenTangentWeight) reach 6 px, farther than the votes at σ = 1
  SaliencyParameters p = WithMethod(VotingMethod::Direct, 1.0);
  p.LowThreshold = p.HighThreshold = 0.4;
  p.TokenTangentWeight = 100;
  const Field whole = Compute(photo, p);
  EXPECT_EQ(InputMargin(p), 6 + 5);
  const Field part = pieceOf(p);
  double err = 0;
  for (int y = 0; y < piece.Height; ++y)
    for (int x = 0; x < piece.Width; ++x)
      err = std::max(err,
        AngleDifference(
          part.At(part.Theta, x, y), whole.At(whole.Theta, piece.X0 + x, piece.Y0 + y)));
  EXPECT_LE(err, 1e-5) << "Orientation of a piece with the tokens' tangents";
}

TEST(Saliency, NonFinitePixelsAreReplacedAndCounted)
{
  cv::Mat img = Blank(64, 64);
  cv::rectangle(img, { 16, 16 }, { 48, 48 }, 1.f, -1);
  img.at<float>(5, 5) = std::nanf("");
  img.at<float>(30, 30) = INFINITY;
  img.at<float>(40, 20) = -INFINITY;
  const Field f = Compute(img, WithMethod(VotingMethod::Automatic));
  EXPECT_EQ(f.Stats.NonFinitePixels, 3u);
  for (const auto* m : { &f.L1, &f.L2, &f.Theta, &f.CS, &f.JS })
    for (float v : *m)
      ASSERT_TRUE(std::isfinite(v));
  for (float v : f.Theta)
    ASSERT_TRUE(v >= 0.f && v < float(M_PI));
}

TEST(Saliency, BadInputIsRefused)
{
  Field f;
  f.L1.assign(16, 0);
  f.L2 = f.Theta = f.CS = f.JS = f.L1;
  std::vector<float> grey(16, 0.f);
  SaliencyParameters p;
  EXPECT_THROW(ComputeSaliency(grey.data(), 0, 4, { 0, 0, 4, 4 }, p, MapsOf(f)), SaliencyError);
  EXPECT_THROW(ComputeSaliency(grey.data(), 4, 4, { 2, 2, 4, 4 }, p, MapsOf(f)), SaliencyError);
  EXPECT_THROW(ComputeSaliency(grey.data(), 4, 4, { 0, 0, 0, 4 }, p, MapsOf(f)), SaliencyError);
  p.Scale = 0.1;
  EXPECT_THROW(ComputeSaliency(grey.data(), 4, 4, { 0, 0, 4, 4 }, p, MapsOf(f)), SaliencyError);
  p = {};
  p.LowThreshold = 2;
  p.HighThreshold = 1;
  EXPECT_THROW(ValidateParameters(p), SaliencyError);
  p = {};
  p.AngularExponent = 0;
  EXPECT_THROW(ValidateParameters(p), SaliencyError);
  p = {};
  p.DerivativeScale = -1;
  EXPECT_THROW(ValidateParameters(p), SaliencyError);
  p.DerivativeScale = 25;
  EXPECT_THROW(ValidateParameters(p), SaliencyError);
  p = {};
  SaliencyMaps missing = MapsOf(f);
  missing.JunctionSaliency = nullptr;
  EXPECT_THROW(ComputeSaliency(grey.data(), 4, 4, { 0, 0, 4, 4 }, p, missing), SaliencyError);
  const unsigned char five[5] = { 1, 2, 3, 4, 5 };
  float out[1];
  EXPECT_THROW(ConvertToGrey(five, 5, 1, out), SaliencyError);
}

TEST(Saliency, GreyConversion)
{
  const unsigned char rgb[3] = { 255, 0, 0 };
  const unsigned short grey16[1] = { 65535 };
  const double rgba[4] = { 0.5, 0.5, 0.5, 0.0 };
  const short negative[1] = { -5 };
  float out = -1;
  ConvertToGrey(rgb, 3, 1, &out);
  EXPECT_NEAR(out, 0.299f, 1e-6);
  ConvertToGrey(grey16, 1, 1, &out);
  EXPECT_FLOAT_EQ(out, 1.f);
  ConvertToGrey(rgba, 4, 1, &out);
  EXPECT_NEAR(out, 0.5f, 1e-6);
  ConvertToGrey(negative, 1, 1, &out);
  EXPECT_EQ(out, 0.f);
}

TEST(Saliency, AbortStopsEarly)
{
  const cv::Mat photo = Photo(std::string(MONOCLE_DATA_DIR) + "/coffee.png");
  ASSERT_FALSE(photo.empty());
  cv::Mat g = photo.clone();
  Field f;
  const std::size_t n = std::size_t(g.cols) * g.rows;
  for (auto* m : { &f.L1, &f.L2, &f.Theta, &f.CS, &f.JS })
    m->assign(n, 0.f);
  int calls = 0;
  const bool done = ComputeSaliency(g.ptr<float>(), g.cols, g.rows, { 0, 0, g.cols, g.rows }, {},
    MapsOf(f), nullptr, [&](double) { return ++calls < 2; });
  EXPECT_FALSE(done);
  EXPECT_EQ(calls, 2);
}

// "Low-contrast photos" (Saliency.h): a disc 0.05 grey levels off its background gives no token
// at the absolute thresholds and its whole outline with the contrast-relative ones; every photo
// the project has (bundled, and the shared BSDS500 ones when present) keeps the absolute
// thresholds (scale exactly 1, so their tokens are unchanged).
TEST(Saliency, LowContrastPhotosScaleTheThresholds)
{
  const int W = 200, H = 160;
  std::vector<float> grey(std::size_t(W) * H, 0.5f);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (std::hypot(x - 100.3, y - 80.6) < 50)
        grey[std::size_t(y) * W + x] = 0.55f;
  SaliencyParameters absolute;
  absolute.ContrastReference = 0;
  double scale = 0;
  EXPECT_TRUE(ExtractTokens(grey.data(), W, H, absolute, &scale).empty());
  EXPECT_EQ(scale, 1.0);
  const auto tokens = ExtractTokens(grey.data(), W, H, SaliencyParameters(), &scale);
  EXPECT_LT(scale, 0.3);
  EXPECT_GE(scale, 0.1);
  EXPECT_GT(tokens.size(), std::size_t(2 * M_PI * 50 * 0.9)); // the outline, at least 90 %
  for (const auto& t : tokens)
    EXPECT_NEAR(std::hypot(t.X - 100.3, t.Y - 80.6), 50, 2.0);
  // a local detector keeps absolute thresholds (pieces are computed apart)
  SaliencyParameters local;
  local.LowThreshold = local.HighThreshold = 0.4;
  EXPECT_TRUE(ExtractTokens(grey.data(), W, H, local, &scale).empty());
  EXPECT_EQ(scale, 1.0);
  // a blank image: no contrast, no token (the floor keeps quantisation noise out)
  std::vector<float> blank(std::size_t(W) * H, 0.5f);
  EXPECT_TRUE(ExtractTokens(blank.data(), W, H, SaliencyParameters(), &scale).empty());
  EXPECT_EQ(scale, 0.1);
  SaliencyParameters bad;
  bad.ContrastReference = -1;
  EXPECT_THROW(ValidateParameters(bad), SaliencyError);

  std::vector<std::string> photos = { std::string(MONOCLE_DATA_DIR) + "/coffee.png",
    std::string(MONOCLE_DATA_DIR) + "/blox.jpg" };
  for (const char* name :
    { "opencv_building.jpg", "opencv_box.png", "opencv_box_in_scene.png", "opencv_home.jpg" })
  {
    const std::string path = monocle::testing::OpenPhoto(name); // bundled or shared
    if (!path.empty())
      photos.push_back(path);
  }
  // the research set's faintest photos (P99 of the gradient 0.98–1.03), when present
  for (const char* name : { "3096", "227040", "102061_chateau" })
  {
    const std::string path =
      monocle::testing::SharedDataDir() + "/bsds500/bsds500_" + name + ".jpg";
    if (monocle::testing::IsFile(path))
      photos.push_back(path);
  }
  for (const std::string& path : photos)
  {
    const cv::Mat photo = monocle::testing::GreyPhoto(path, false);
    ASSERT_FALSE(photo.empty()) << path;
    ExtractTokens(photo.ptr<float>(), photo.cols, photo.rows, SaliencyParameters(), &scale);
    EXPECT_EQ(scale, 1.0) << path;
  }
}

// Gaussian-derivative tokens (DerivativeScale, Saliency.h "Tokens"): the thresholds keep their
// units — a step of 0.1 (Sobel 0.4) is found at σ_d = 0, 1, 2, 4 with low/high 0.3/0.35 and none of
// them finds a step of 0.07 (0.28) — and its tokens stay on the step; fine texture beside a
// boundary (grain of ±0.1 per pixel) gives tokens at σ_d = 0 and under a tenth of them at 2.
TEST(Saliency, DerivativeScaleKeepsThresholdUnitsAndDropsFineTexture)
{
  const int W = 96, H = 80;
  for (double contrast : { 0.1, 0.07 })
  {
    cv::Mat step = Blank(W, H);
    for (int y = 0; y < H; ++y)
      for (int x = 48; x < W; ++x)
        step.at<float>(y, x) = float(contrast);
    for (double derivativeScale : { 0.0, 1.0, 2.0, 4.0 })
    {
      SaliencyParameters p;
      p.LowThreshold = 0.3;
      p.HighThreshold = 0.35;
      p.DerivativeScale = derivativeScale;
      p.ContrastReference = 0; // absolute thresholds: the units are what is tested
      const auto tokens = ExtractTokens(step.ptr<float>(), W, H, p);
      if (contrast > 0.08)
      {
        EXPECT_GE(tokens.size(), std::size_t(H - 4)) << derivativeScale;
        for (const auto& t : tokens)
          EXPECT_NEAR(t.X, 47.5, 1.0) << derivativeScale;
      }
      else
        EXPECT_TRUE(tokens.empty()) << derivativeScale << ": " << tokens.size();
    }
  }
  cv::Mat texture = Blank(W, H);
  cv::RNG random(7);
  random.fill(texture, cv::RNG::UNIFORM, 0.4, 0.6); // grain: ±0.1 per pixel
  SaliencyParameters p;
  p.ContrastReference = 0;
  p.DerivativeScale = 0;
  const std::size_t fine = ExtractTokens(texture.ptr<float>(), W, H, p).size();
  p.DerivativeScale = 2;
  const std::size_t blurred = ExtractTokens(texture.ptr<float>(), W, H, p).size();
  EXPECT_GT(fine, std::size_t(W * H / 20));
  EXPECT_LT(blurred * 10, fine);
}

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
