// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §2.1 (Filters/Saliency/Core/Saliency.h), its implementation: the direct and the
// Fourier voting agree on real photos, the AVX2 build equals the baseline, a piece with its margin
// equals the whole image, non-finite pixels, bad input, grey conversion, abort, and the token
// thresholds on low-contrast photos and with a derivative scale. The geometry is in
// TestSaliency.cxx.
#include "SaliencyTestFields.h"
#include "SharedData.h"

#include <cstdlib>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace monocle;
using namespace monocle::saliency_test;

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
