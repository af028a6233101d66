// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §2.2–2.3 (Filters/Tracing/Core/EdgeTracer.h) on real photos and on
// arbitrary fields: reproducible clicks, crest pixels, human boundaries (skipped without the data).
#include "EdgeTracer.h"
#include "Saliency.h"
#include "SharedData.h"
#include "TestEdgeTracerHelpers.h"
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

// Reproducibility on real photos: 20 clicks within 5 px of an edge give the identical chain —
// the paper's tracer, whose edges end at every junction. (With the photo settings edges go on
// through crossings, and 20 clicks along a BSDS500 human edge's middle half agree for a few % of
// the edges: Benchmarks.WholeEdges.PhotoFloors.)
TEST(EdgeTracer, CoarseClicksAreReproducibleOnPhotos)
{
  std::vector<std::string> photos = { std::string(MONOCLE_DATA_DIR) + "/coffee.png" };
  for (const char* name :
    { "opencv_building.jpg", "opencv_box.png", "opencv_blox.jpg", "opencv_home.jpg",
      "skimage_rocket.jpg", "sklearn_china.jpg", "opencv_aloeL.jpg", "opencv_box_in_scene.png" })
  {
    const std::string path = monocle::testing::OpenPhoto(name); // bundled or shared
    if (!path.empty())
      photos.push_back(path);
  }
  std::mt19937 random(12345);
  int total = 0;
  for (const std::string& path : photos)
  {
    const cv::Mat photo = Photo(path);
    ASSERT_FALSE(photo.empty());
    // σ = 3: at the default σ = 2 the bundled photo has no edge isolated by 10 px (texture crests)
    const Field f = Saliency(photo, 3.0);
    const EdgeTracer tracer(f.View(), PaperTracing());
    // Candidate edges: strong crest pixels on a coarse grid, traced; keep long edges that are
    // isolated (no other crest pixel within 6 px of their middle part across the curve).
    int tested = 0;
    std::set<std::pair<int, int>> used;
    for (int y = 20; y < f.H - 20 && tested < 10; y += 5)
    {
      for (int x = 20; x < f.W - 20 && tested < 10; x += 5)
      {
        int cx, cy;
        if (!tracer.FindEdge(x, y, &cx, &cy) || f.CS[std::size_t(cy) * f.W + cx] < 0.6f)
          continue;
        const TracedEdge reference = tracer.Trace(cx, cy);
        if (reference.Points.size() < 30)
          continue;
        const auto key = std::make_pair(reference.Points.front().X, reference.Points.front().Y);
        if (used.count(key))
          continue;
        // isolation: no foreign crest pixel within 10 px of the middle half (clicks land within
        // 5 px of it): otherwise a click may rightly go to the other, nearer edge
        bool isolated = true;
        std::set<std::pair<int, int>> own;
        for (const EdgePoint& p : reference.Points)
          own.insert({ p.X, p.Y });
        const std::size_t n = reference.Points.size();
        for (std::size_t i = n / 4; i < 3 * n / 4 && isolated; ++i)
        {
          const EdgePoint& p = reference.Points[i];
          for (int dy = -10; dy <= 10 && isolated; ++dy)
            for (int dx = -10; dx <= 10 && isolated; ++dx)
              if (dx * dx + dy * dy <= 100 && !own.count({ p.X + dx, p.Y + dy }) &&
                tracer.IsCrest(p.X + dx, p.Y + dy))
                isolated = false;
        }
        if (!isolated)
          continue;
        used.insert(key);
        ++tested;
        std::uniform_int_distribution<std::size_t> along(n / 4, 3 * n / 4);
        std::uniform_real_distribution<double> angle(0, 2 * M_PI), radius(0, 5);
        int identical = 0;
        for (int k = 0; k < 20; ++k)
        {
          const EdgePoint& p = reference.Points[along(random)];
          const double a = angle(random), r = radius(random);
          const double x = p.SubX + r * std::cos(a), y = p.SubY + r * std::sin(a);
          const TracedEdge again = TraceClick(tracer, x, y);
          const bool same = SameChain(reference, again);
          identical += same;
          if (!same)
          {
            int sx = -1, sy = -1;
            tracer.FindEdge(x, y, &sx, &sy);
            std::cout << "  click (" << x << ", " << y << ") snapped to (" << sx << ", " << sy
                      << ") CS " << (sx >= 0 ? f.CS[std::size_t(sy) * f.W + sx] : -1.f)
                      << (own.count({ sx, sy }) ? " on the edge" : " off the edge") << ": "
                      << again.Points.size() << " points\n";
          }
        }
        EXPECT_EQ(identical, 20) << path << ": edge at (" << key.first << ", " << key.second
                                 << "), " << n << " points";
      }
    }
    total += tested;
    std::cout << path << ": " << tested << " edges x 20 coarse clicks tested\n";
  }
  // real photos are always there (bundled copies in Testing/Data/Photos when ../shared is absent)
  // RESULTS.md quotes 20 edges with the shared photos (9), 17 with the bundled copies alone (6)
  EXPECT_GE(total, photos.size() >= 9 ? 20 : 17) << photos.size() << " photos";
}

// With the defaults (crossings): the crest pixels of a traced edge trace that edge again, bit for
// bit — the canonical start and the joins from beyond an end (EdgeTracer.h, "Reproducibility").
// On the bundled photos, every fourth crest pixel of the long edges found from a grid of clicks.
TEST(EdgeTracer, CrestPixelsOfAnEdgeTraceThatEdge)
{
  std::vector<std::string> photos = { std::string(MONOCLE_DATA_DIR) + "/coffee.png" };
  for (const char* name : { "opencv_building.jpg", "opencv_box.png", "opencv_home.jpg" })
  {
    const std::string path = monocle::testing::OpenPhoto(name); // bundled or shared
    if (!path.empty())
      photos.push_back(path);
  }
  std::size_t same = 0, tried = 0, edges = 0;
  for (const std::string& path : photos)
  {
    const cv::Mat photo = Photo(path);
    ASSERT_FALSE(photo.empty()) << path;
    const Field f = Saliency(photo, SaliencyParameters());
    const EdgeTracer tracer(f.View());
    std::set<std::pair<int, int>> seen;
    for (int y = 10; y < f.H - 10; y += 20)
    {
      for (int x = 10; x < f.W - 10; x += 20)
      {
        int cx, cy;
        if (!tracer.FindEdge(x, y, &cx, &cy))
          continue;
        const TracedEdge edge = tracer.Trace(cx, cy);
        if (edge.Points.size() < 30 || !seen.insert({ edge.Points[0].X, edge.Points[0].Y }).second)
          continue;
        ++edges;
        for (std::size_t i = 0; i < edge.Points.size(); i += 4)
        {
          const EdgePoint& q = edge.Points[i];
          if (!tracer.IsCrest(q.X, q.Y))
            continue;
          ++tried;
          same += SameChain(edge, tracer.Trace(q.X, q.Y));
        }
      }
    }
  }
  const double share = tried ? double(same) / tried : 0;
  std::cout << edges << " edges, " << tried << " crest pixels: " << 100 * share
            << " % trace the same edge\n";
  EXPECT_GE(edges, 100u);
  // measured 2026-12-17 (with the shared photos: 403–433 edges): 36.1 % before the canonical start
  // and the joins from beyond an end, 79.1 % after
  EXPECT_GE(share, 0.75);
}

// Accuracy against human boundaries (BSDS500, research use: read from ../shared/data, skipped
// when absent): clicks on pixels where at least half the annotators drew a boundary; the
// fraction of traced points within 2 px of a human boundary pixel, per image.
TEST(EdgeTracer, TracedPointsLieOnHumanBoundaries)
{
  // the default scale; MONOCLE_BSDS_SIGMA=s reruns it at another (figures in RESULTS.md)
  const double Sigma = std::getenv("MONOCLE_BSDS_SIGMA")
    ? std::atof(std::getenv("MONOCLE_BSDS_SIGMA"))
    : SaliencyParameters().Scale;
  const std::string dir = monocle::testing::SharedDataDir() + "/bsds500/";
  if (!monocle::testing::IsDirectory(dir)) // cv::glob throws on a missing folder
    GTEST_SKIP() << monocle::testing::ResearchSetAbsent("BSDS500", dir);
  std::vector<cv::String> files;
  cv::glob(dir + "*_boundaries.png", files, false);
  for (const bool paper : { true, false })
  {
    std::mt19937 random(7);
    double sum = 0;
    int images = 0;
    for (const cv::String& boundaries : files)
    {
      const std::string stem =
        boundaries.substr(0, boundaries.size() - std::string("_boundaries.png").size());
      const std::string id = stem.substr(dir.size());
      const cv::Mat photo = Photo(stem + ".jpg");
      const cv::Mat human = cv::imread(boundaries, cv::IMREAD_GRAYSCALE);
      if (photo.empty() || human.empty())
        continue;
      ASSERT_EQ(photo.size(), human.size());
      // within 2 px of a human boundary pixel
      cv::Mat any = human > 0, near;
      cv::dilate(any, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, { 5, 5 }));
      std::vector<cv::Point> agreed;
      cv::findNonZero(human >= 128, agreed);
      ASSERT_FALSE(agreed.empty()) << id;
      std::shuffle(agreed.begin(), agreed.end(), random);
      const Field f = Saliency(photo, paper ? PaperSaliency(Sigma) : PhotoSaliency(Sigma));
      const EdgeTracer tracer(f.View(), paper ? PaperTracing() : PhotoTracing());
      std::size_t points = 0, good = 0;
      int clicks = 0, refused = 0;
      for (const cv::Point& c : agreed)
      {
        if (clicks == 30)
          break;
        ++clicks;
        const TracedEdge e = TraceClick(tracer, c.x, c.y);
        if (e.Points.empty())
        {
          ++refused;
          continue;
        }
        for (const EdgePoint& p : e.Points)
        {
          ++points;
          good += near.at<unsigned char>(int(std::lround(p.SubY)), int(std::lround(p.SubX))) > 0;
        }
      }
      const double fraction = points ? double(good) / points : 0.0;
      std::cout << (paper ? "paper's settings, " : "photo settings, ") << "BSDS " << id << ": "
                << clicks << " clicks, " << refused << " refused, " << points << " traced points, "
                << 100.0 * fraction << " % within 2 px of a human boundary\n";
      sum += fraction;
      ++images;
    }
    if (images == 0)
      GTEST_SKIP() << monocle::testing::ResearchSetAbsent("BSDS500", dir + "*_boundaries.png");
    const double mean = sum / images;
    std::cout << (paper ? "paper's settings" : "photo settings") << ", BSDS mean: " << 100.0 * mean
              << " %\n";
    // The figures docs/FILTERS.md quotes, asserted so: at σ = 2.5, 96.9 % with the paper's
    // settings (edges end at every junction), 85.4 % with the defaults, whose edges go on
    // through crossings and round corners and are longer (the goal of the issue "one coarse click
    // gives the whole edge" is 95 %).
    EXPECT_GE(mean, paper ? 0.969 : 0.896) << (paper ? "paper's settings" : "photo settings");
  }
}

// Arbitrary fields (noise, NaN, Inf) and clicks (anywhere, non-finite): every call returns, no
// exception but the documented ones, and every traced point is finite and inside the image.
TEST(EdgeTracer, ArbitraryFieldsAndClicksNeverBreakIt)
{
  std::mt19937 random(99);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  for (int trial = 0; trial < 20; ++trial)
  {
    Field f;
    f.W = 16 + trial * 5;
    f.H = 12 + trial * 3;
    const std::size_t n = std::size_t(f.W) * f.H;
    for (auto* m : { &f.L1, &f.L2, &f.Theta, &f.CS, &f.JS })
    {
      m->resize(n);
      for (float& v : *m)
        v = unit(random);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      f.CS[i] *= 1.5f;
      f.Theta[i] *= float(M_PI);
      f.JS[i] *= 0.25f;
      if (i % 97 == 3)
        f.CS[i] = std::nanf("");
      if (i % 89 == 5)
        f.Theta[i] = INFINITY;
      if (i % 83 == 7)
        f.JS[i] = -INFINITY;
    }
    const EdgeTracer tracer(f.View());
    std::vector<double> clicks;
    for (int k = 0; k < 40; ++k)
    {
      clicks.push_back(unit(random) * (f.W + 20) - 10);
      clicks.push_back(unit(random) * (f.H + 20) - 10);
    }
    clicks.push_back(std::nan(""));
    clicks.push_back(3);
    clicks.push_back(INFINITY);
    clicks.push_back(-INFINITY);
    const TraceResult r = tracer.TraceSeeds(clicks);
    ASSERT_EQ(r.Seeds.size(), clicks.size() / 2);
    for (const TracedEdge& e : r.Edges)
    {
      ASSERT_FALSE(e.Points.empty());
      for (const EdgePoint& p : e.Points)
      {
        ASSERT_TRUE(std::isfinite(p.SubX) && std::isfinite(p.SubY));
        ASSERT_TRUE(p.X >= 0 && p.X < f.W && p.Y >= 0 && p.Y < f.H);
        ASSERT_LE(std::fabs(p.SubX - p.X), 0.5 + 1e-9);
        ASSERT_TRUE(std::isfinite(p.TangentX) && std::isfinite(p.TangentY));
      }
    }
    for (std::size_t s = clicks.size() / 2 - 2; s < clicks.size() / 2; ++s)
      EXPECT_EQ(r.Seeds[s].Status, SeedStatus::OutsideImage);
  }
}
