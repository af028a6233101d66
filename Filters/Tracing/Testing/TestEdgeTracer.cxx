// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §2.2–2.3 (Filters/Tracing/Core/EdgeTracer.h) on synthetic images and real photos.
#include "EdgeTracer.h"
#include "Saliency.h"
#include "SharedData.h"
#include "TestPhotos.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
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
SaliencyParameters PhotoSaliency(double sigma)
{
  SaliencyParameters p;
  p.Scale = sigma;
  p.DerivativeScale = 2;
  p.LowThreshold = 0.15;
  p.HighThreshold = 0.4;
  p.TokenTangentWeight = 100;
  return p;
}

EdgeTracerParameters PhotoTracing()
{
  EdgeTracerParameters p;
  p.BridgeLength = 8;
  return p;
}

SaliencyParameters PaperSaliency(double sigma)
{
  SaliencyParameters p;
  p.Scale = sigma;
  p.DerivativeScale = 0;
  p.LowThreshold = 0.25;
  p.HighThreshold = 0.6;
  p.TokenTangentWeight = 0;
  return p;
}

EdgeTracerParameters PaperTracing()
{
  EdgeTracerParameters p;
  p.BridgeLength = 0;
  p.FollowCorners = false;
  return p;
}

Field Saliency(const cv::Mat& grey, SaliencyParameters p)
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

Field Saliency(const cv::Mat& grey, double sigma)
{
  return Saliency(grey, PaperSaliency(sigma));
}

cv::Mat Photo(const std::string& path)
{
  return monocle::testing::GreyPhoto(path, false);
}

bool SameChain(const TracedEdge& a, const TracedEdge& b)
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

TracedEdge TraceClick(const EdgeTracer& tracer, double x, double y, std::string* reason = nullptr)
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

TEST(EdgeTracer, CircleIsClosedAndOnTheCircle)
{
  cv::Mat img(160, 160, CV_32F, cv::Scalar(0.f));
  const double cx = 80, cy = 80, r = 40;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<float>(y, x) =
        float(std::min(1.0, std::max(0.0, 0.5 + r - std::hypot(x - cx, y - cy))));
  const Field f = Saliency(img, 3.0);
  const EdgeTracer tracer(f.View(), PaperTracing());
  const TracedEdge e = TraceClick(tracer, cx + r + 3.5, cy + 1.2); // a coarse click outside
  ASSERT_FALSE(e.Points.empty());
  EXPECT_TRUE(e.Closed);
  std::set<int> bins;
  double worst = 0;
  for (const EdgePoint& p : e.Points)
  {
    worst = std::max(worst, std::fabs(std::hypot(p.SubX - cx, p.SubY - cy) - (r - 0.5)));
    bins.insert(int(std::floor((std::atan2(p.SubY - cy, p.SubX - cx) + M_PI) / (2 * M_PI) * 72)));
    // the tangent is perpendicular to the radius
    const double radial = ((p.SubX - cx) * p.TangentX + (p.SubY - cy) * p.TangentY) / r;
    EXPECT_LT(std::fabs(radial), 0.1);
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_EQ(bins.size(), 72u) << "the whole circle, in 5° bins";
  EXPECT_EQ(e.StartJunction, -1);
  // any other click on the circle gives the identical chain
  for (double a : { 0.3, 1.7, 2.9, 4.4, 5.8 })
  {
    const TracedEdge other =
      TraceClick(tracer, cx + (r - 3) * std::cos(a), cy + (r - 3) * std::sin(a));
    EXPECT_TRUE(SameChain(e, other)) << "click at angle " << a;
  }
}

// A rectangle's sides stop at its corners (L junctions) and share the corner junctions; a T and an
// X stop the edges that meet there.
TEST(EdgeTracer, JunctionsStopEdgesAndAreShared)
{
  cv::Mat g(200, 300, CV_32F, cv::Scalar(0.5f));
  cv::rectangle(g, { 30, 40 }, { 90, 130 }, 1.f, -1); // corners near (29.5, 39.5), (90.5, 130.5)
  cv::rectangle(g, { 120, 100 }, { 220, 160 }, 0.1f, -1); // T at (169.5, 99.5)
  cv::rectangle(g, { 120, 40 }, { 169, 99 }, 0.8f, -1);
  const Field f = Saliency(g, 3.0);
  const EdgeTracer tracer(f.View(), PaperTracing());
  // top side of the rectangle, left side, bottom side
  const TraceResult r = tracer.TraceSeeds({ 60, 37, 26, 85, 60, 133, 195, 101, 167, 70 });
  ASSERT_EQ(r.Seeds.size(), 5u);
  for (const SeedResult& s : r.Seeds)
    ASSERT_EQ(s.Status, SeedStatus::Traced) << s.Reason;
  const TracedEdge& top = r.Edges[r.Seeds[0].Edge];
  const TracedEdge& left = r.Edges[r.Seeds[1].Edge];
  EXPECT_FALSE(top.Closed);
  // the top side ends near both top corners, at junctions
  ASSERT_GE(top.StartJunction, 0);
  ASSERT_GE(top.EndJunction, 0);
  const Junction& j0 = r.Junctions[top.StartJunction];
  const Junction& j1 = r.Junctions[top.EndJunction];
  EXPECT_LE(std::hypot(j0.X - 29.5, j0.Y - 39.5), 2.5) << j0.X << "," << j0.Y;
  EXPECT_LE(std::hypot(j1.X - 90.5, j1.Y - 39.5), 2.5) << j1.X << "," << j1.Y;
  // the top-left corner junction is the same object for the top and the left sides
  const bool shared =
    left.StartJunction == top.StartJunction || left.EndJunction == top.StartJunction;
  EXPECT_TRUE(shared);
  const Junction& corner = r.Junctions[top.StartJunction];
  EXPECT_GE(corner.Edges.size(), 2u);
  // the traced points of the top side lie on y = 39.5 and span most of it
  for (const EdgePoint& p : top.Points)
    EXPECT_NEAR(p.SubY, 39.5, 1.0);
  EXPECT_GE(top.Points.size(), 45u);
  // T: the horizontal boundary to the right of the T stops near (169.5, 99.5)
  const TracedEdge& right = r.Edges[r.Seeds[3].Edge];
  const bool tStop = (right.StartJunction >= 0 &&
                       std::hypot(r.Junctions[right.StartJunction].X - 169.5,
                         r.Junctions[right.StartJunction].Y - 99.5) <= 3.0) ||
    (right.EndJunction >= 0 &&
      std::hypot(
        r.Junctions[right.EndJunction].X - 169.5, r.Junctions[right.EndJunction].Y - 99.5) <= 3.0);
  EXPECT_TRUE(tStop);
  // the vertical stem of the T also ends at that junction
  const TracedEdge& stem = r.Edges[r.Seeds[4].Edge];
  const int stemEnd = stem.EndJunction >= 0 && r.Junctions[stem.EndJunction].Y > 90
    ? stem.EndJunction
    : stem.StartJunction;
  ASSERT_GE(stemEnd, 0);
  EXPECT_LE(std::hypot(r.Junctions[stemEnd].X - 169.5, r.Junctions[stemEnd].Y - 99.5), 3.0);
}

// With BridgeLength > 0 (§2.3 beyond the paper) the bar of a T goes on through it, its stem stops
// there.
TEST(EdgeTracer, CrossingGoesOnThroughTheBarOfAT)
{
  cv::Mat g(200, 300, CV_32F, cv::Scalar(0.5f));
  cv::rectangle(g, { 120, 100 }, { 220, 160 }, 0.1f, -1); // T at (169.5, 99.5)
  cv::rectangle(g, { 120, 40 }, { 169, 99 }, 0.8f, -1);
  const Field f = Saliency(g, 3.0);
  EdgeTracerParameters crossing = PaperTracing();
  crossing.BridgeLength = 8;
  const EdgeTracer tracer(f.View(), crossing);
  const TraceResult r = tracer.TraceSeeds({ 195, 101, 167, 70 });
  for (const SeedResult& s : r.Seeds)
    ASSERT_EQ(s.Status, SeedStatus::Traced) << s.Reason;
  const TracedEdge& bar = r.Edges[r.Seeds[0].Edge];
  double minX = 1e9, maxX = -1e9;
  for (const EdgePoint& p : bar.Points)
  {
    EXPECT_NEAR(p.SubY, 99.5, 1.0);
    minX = std::min(minX, p.SubX);
    maxX = std::max(maxX, p.SubX);
  }
  EXPECT_LT(minX, 150.0);
  EXPECT_GT(maxX, 190.0);
  const TracedEdge& stem = r.Edges[r.Seeds[1].Edge];
  double maxY = -1e9;
  for (const EdgePoint& p : stem.Points)
  {
    EXPECT_NEAR(p.SubX, 169.5, 1.5);
    maxY = std::max(maxY, p.SubY);
  }
  EXPECT_LE(maxY, 99.5) << "the stem stops at the bar";
}

TEST(EdgeTracer, CrossingStopsAtTheX)
{
  cv::Mat g(160, 160, CV_32F, cv::Scalar(0.f));
  cv::rectangle(g, { 0, 0 }, { 79, 79 }, 1.f, -1);
  cv::rectangle(g, { 80, 80 }, { 159, 159 }, 1.f, -1); // X at (79.5, 79.5)
  const Field f = Saliency(g, 3.0);
  const EdgeTracer tracer(f.View(), PaperTracing());
  const TraceResult r = tracer.TraceSeeds({ 40, 80, 120, 79, 79, 40, 80, 120 });
  std::set<int> junctions;
  for (const SeedResult& s : r.Seeds)
  {
    ASSERT_EQ(s.Status, SeedStatus::Traced) << s.Reason;
    const TracedEdge& e = r.Edges[s.Edge];
    const int j = e.StartJunction >= 0 &&
        std::hypot(r.Junctions[e.StartJunction].X - 79.5, r.Junctions[e.StartJunction].Y - 79.5) < 3
      ? e.StartJunction
      : e.EndJunction;
    ASSERT_GE(j, 0);
    EXPECT_LE(std::hypot(r.Junctions[j].X - 79.5, r.Junctions[j].Y - 79.5), 3.0);
    junctions.insert(j);
  }
  EXPECT_EQ(junctions.size(), 1u) << "the four arms share one junction";
  EXPECT_EQ(r.Junctions[*junctions.begin()].Edges.size(), 4u);
}

// FollowCorners: a rectangle's outline is one closed curve (its corners have one branch each);
// at a T, where two branches leave the stem's end, the stem still stops.
TEST(EdgeTracer, FollowCornersGoesRoundARectangleAndStopsAtAT)
{
  cv::Mat g(200, 300, CV_32F, cv::Scalar(0.5f));
  cv::rectangle(g, { 30, 40 }, { 90, 130 }, 1.f, -1);
  cv::rectangle(g, { 120, 100 }, { 220, 160 }, 0.1f, -1); // T at (169.5, 99.5)
  cv::rectangle(g, { 120, 40 }, { 169, 99 }, 0.8f, -1);
  const Field f = Saliency(g, 3.0);
  EdgeTracerParameters p = PaperTracing();
  p.BridgeLength = 8;
  p.FollowCorners = true;
  const EdgeTracer tracer(f.View(), p);
  const TraceResult r = tracer.TraceSeeds({ 60, 37, 150, 120 });
  ASSERT_EQ(r.Seeds[0].Status, SeedStatus::Traced) << r.Seeds[0].Reason;
  const TracedEdge& outline = r.Edges[r.Seeds[0].Edge];
  EXPECT_TRUE(outline.Closed);
  std::set<int> sides;
  for (const EdgePoint& q : outline.Points)
  {
    sides.insert(std::fabs(q.SubY - 39.5) < 1.5 ? 0
        : std::fabs(q.SubY - 130.5) < 1.5       ? 1
        : std::fabs(q.SubX - 29.5) < 1.5        ? 2
        : std::fabs(q.SubX - 90.5) < 1.5        ? 3
                                                : 4);
  }
  EXPECT_EQ(sides, std::set<int>({ 0, 1, 2, 3 })) << "all four sides, nothing else";
  // the stem of the T (x = 169.5, above the bar y = 99.5) stops at the bar: two branches leave
  // it there (its other end goes round the corners it meets, and on through the straight left
  // sides x = 119.5 of both rectangles)
  const TraceResult t = tracer.TraceSeeds({ 172, 70 });
  ASSERT_EQ(t.Seeds[0].Status, SeedStatus::Traced) << t.Seeds[0].Reason;
  for (const EdgePoint& q : t.Edges[t.Seeds[0].Edge].Points)
    EXPECT_FALSE(std::fabs(q.SubX - 169.5) < 1.5 && q.SubY > 101.0 && q.SubY < 150.0)
      << q.SubX << ", " << q.SubY;
}

// With BridgeLength > 0 each of the two lines of an X goes straight through it.
TEST(EdgeTracer, CrossingGoesStraightThroughTheX)
{
  cv::Mat g(160, 160, CV_32F, cv::Scalar(0.f));
  cv::rectangle(g, { 0, 0 }, { 79, 79 }, 1.f, -1);
  cv::rectangle(g, { 80, 80 }, { 159, 159 }, 1.f, -1); // X at (79.5, 79.5)
  const Field f = Saliency(g, 3.0);
  EdgeTracerParameters crossing = PaperTracing();
  crossing.BridgeLength = 8;
  const EdgeTracer tracer(f.View(), crossing);
  // two clicks on each of the two lines that cross, one on each side of the X
  const TraceResult r = tracer.TraceSeeds({ 40, 80, 120, 79, 79, 40, 80, 120 });
  for (const SeedResult& s : r.Seeds)
    ASSERT_EQ(s.Status, SeedStatus::Traced) << s.Reason;
  // each line is one edge through the X: both clicks on it give it
  EXPECT_EQ(r.Seeds[0].Edge, r.Seeds[1].Edge);
  EXPECT_EQ(r.Seeds[2].Edge, r.Seeds[3].Edge);
  EXPECT_NE(r.Seeds[0].Edge, r.Seeds[2].Edge);
  const TracedEdge& horizontal = r.Edges[r.Seeds[0].Edge];
  const TracedEdge& vertical = r.Edges[r.Seeds[2].Edge];
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const EdgePoint& p : horizontal.Points)
  {
    EXPECT_NEAR(p.SubY, 79.5, 1.5);
    x0 = std::min(x0, p.SubX);
    x1 = std::max(x1, p.SubX);
  }
  for (const EdgePoint& p : vertical.Points)
  {
    EXPECT_NEAR(p.SubX, 79.5, 1.5);
    y0 = std::min(y0, p.SubY);
    y1 = std::max(y1, p.SubY);
  }
  EXPECT_LT(x0, 20.0);
  EXPECT_GT(x1, 140.0);
  EXPECT_LT(y0, 20.0);
  EXPECT_GT(y1, 140.0);
}

// A curve of several clicks (one CurveId): the second click joins by the minimal path, across a
// gap the one-click growth stops at, and the curve grows on past it; on-chain clicks add nothing.
TEST(EdgeTracer, SecondClickJoinsAcrossAGap)
{
  cv::Mat g(120, 240, CV_32F, cv::Scalar(0.f));
  cv::rectangle(g, { 10, 60 }, { 109, 119 }, 1.f, -1);
  cv::rectangle(g, { 130, 60 }, { 229, 119 }, 1.f, -1); // a step edge y = 59.5 with a 20 px gap
  const Field f = Saliency(g, 2.0);
  const EdgeTracer tracer(f.View(), PaperTracing());
  const TraceResult alone = tracer.TraceSeeds({ 60, 58 });
  ASSERT_EQ(alone.Edges.size(), 1u);
  double reach = -1e9;
  for (const EdgePoint& p : alone.Edges[0].Points)
    reach = std::max(reach, p.SubX);
  EXPECT_LT(reach, 125.0) << "one click stops at the gap";
  const TraceResult joined = tracer.TraceSeeds({ 60, 58, 62, 61, 180, 61 }, { 7, 7, 7 });
  ASSERT_EQ(joined.Edges.size(), 1u);
  for (const SeedResult& s : joined.Seeds)
  {
    EXPECT_EQ(s.Status, SeedStatus::Traced) << s.Reason;
    EXPECT_EQ(s.Edge, 0);
  }
  const TracedEdge& e = joined.Edges[0];
  double x0 = 1e9, x1 = -1e9;
  for (const EdgePoint& p : e.Points)
  {
    x0 = std::min(x0, p.SubX);
    x1 = std::max(x1, p.SubX);
  }
  EXPECT_LT(x0, 25.0);
  EXPECT_GT(x1, 215.0);
  // the chain is ordered and connected (8-neighbour steps, across the gap too)
  for (std::size_t i = 1; i < e.Points.size(); ++i)
  {
    EXPECT_LE(std::abs(e.Points[i].X - e.Points[i - 1].X), 1) << i;
    EXPECT_LE(std::abs(e.Points[i].Y - e.Points[i - 1].Y), 1) << i;
  }
  // the same clicks as separate curves: the old behaviour (one edge per crest)
  const TraceResult separate = tracer.TraceSeeds({ 60, 58, 62, 61, 180, 61 }, { -1, -1, -1 });
  EXPECT_EQ(separate.Seeds[0].Edge, separate.Seeds[1].Edge);
  EXPECT_NE(separate.Seeds[0].Edge, separate.Seeds[2].Edge);
  EXPECT_THROW(tracer.TraceSeeds({ 60, 58 }, { 0, 0 }), EdgeTracerError);
  // deterministic
  const TraceResult again = tracer.TraceSeeds({ 60, 58, 62, 61, 180, 61 }, { 7, 7, 7 });
  EXPECT_TRUE(SameChain(e, again.Edges[0]));
}

// A later click with no crest within SearchRadius (a faint stretch of the edge, 0.02 grey off its
// background: no token) is a waypoint: the curve runs to the click itself and on to the next
// one; alone, the same click is refused; a curve whose every click is refused is refused.
TEST(EdgeTracer, FaintStretchClickIsAWaypoint)
{
  cv::Mat g(120, 300, CV_32F, cv::Scalar(0.f));
  cv::rectangle(g, { 10, 60 }, { 109, 119 }, 1.f, -1);
  cv::rectangle(g, { 110, 60 }, { 189, 119 }, 0.02f, -1); // the faint stretch: x in [110, 189]
  cv::rectangle(g, { 190, 60 }, { 289, 119 }, 1.f, -1);   // the step edge y = 59.5
  const Field f = Saliency(g, 2.0);
  // corners stop the curve (else it runs round each bright rectangle's outline)
  EdgeTracerParameters corners;
  corners.FollowCorners = false;
  const EdgeTracer tracer(f.View(), corners);
  const TraceResult alone = tracer.TraceSeeds({ 150, 60 });
  EXPECT_EQ(alone.Seeds[0].Status, SeedStatus::NoEdgeNearby);
  EXPECT_FALSE(alone.Seeds[0].Reason.empty());
  const TraceResult curve = tracer.TraceSeeds({ 60, 58, 150, 60, 240, 61 }, { 3, 3, 3 });
  ASSERT_EQ(curve.Edges.size(), 1u);
  for (const SeedResult& s : curve.Seeds)
  {
    EXPECT_EQ(s.Status, SeedStatus::Traced) << s.Reason;
    EXPECT_EQ(s.Edge, 0);
  }
  EXPECT_EQ(curve.Seeds[1].CrestX, 150);
  EXPECT_EQ(curve.Seeds[1].CrestY, 60);
  const TracedEdge& e = curve.Edges[0];
  double x0 = 1e9, x1 = -1e9, worst = 0;
  bool throughClick = false;
  for (const EdgePoint& p : e.Points)
  {
    x0 = std::min(x0, p.SubX);
    x1 = std::max(x1, p.SubX);
    worst = std::max(worst, std::fabs(p.Y - 59.5));
    throughClick |= p.X == 150 && p.Y == 60;
  }
  EXPECT_TRUE(throughClick);
  EXPECT_LT(x0, 25.0);
  EXPECT_GT(x1, 275.0);
  EXPECT_LE(worst, 2.0) << "the faint stretch is joined along the edge, not round it";
  for (std::size_t i = 1; i < e.Points.size(); ++i)
  {
    EXPECT_LE(std::abs(e.Points[i].X - e.Points[i - 1].X), 1) << i;
    EXPECT_LE(std::abs(e.Points[i].Y - e.Points[i - 1].Y), 1) << i;
  }
  // the live wire takes the same waypoint
  EdgeTracerParameters wire = corners;
  wire.EndsAtClicks = true;
  const TraceResult live =
    EdgeTracer(f.View(), wire).TraceSeeds({ 60, 58, 150, 60, 240, 61 }, { 3, 3, 3 });
  ASSERT_EQ(live.Edges.size(), 1u);
  EXPECT_EQ(live.Seeds[1].Status, SeedStatus::Traced);
  EXPECT_NEAR(live.Edges[0].Points.front().X, 60, 2);
  EXPECT_NEAR(live.Edges[0].Points.back().X, 240, 2);
  // clicks far from every edge, as one curve: refused, each with its reason
  const TraceResult none = tracer.TraceSeeds({ 150, 20, 160, 25 }, { 0, 0 });
  EXPECT_TRUE(none.Edges.empty());
  for (const SeedResult& s : none.Seeds)
  {
    EXPECT_EQ(s.Status, SeedStatus::NoEdgeNearby);
    EXPECT_FALSE(s.Reason.empty());
  }
  const TraceResult noneWire =
    EdgeTracer(f.View(), wire).TraceSeeds({ 150, 20, 160, 25 }, { 0, 0 });
  EXPECT_TRUE(noneWire.Edges.empty());
  for (const SeedResult& s : noneWire.Seeds)
  {
    EXPECT_EQ(s.Status, SeedStatus::NoEdgeNearby);
    EXPECT_FALSE(s.Reason.empty());
    EXPECT_EQ(s.CrestX, -1);
  }
}

// EndsAtClicks: a curve of several clicks is the live wire between them — it starts and ends at
// its first and last clicks (a limb that meets a rim tangentially must stop where the person
// says), and closes when the last click comes back to the first.
TEST(EdgeTracer, EndsAtClicksIsTheLiveWireBetweenTheClicks)
{
  cv::Mat g(120, 240, CV_32F, cv::Scalar(0.f));
  cv::rectangle(g, { 10, 60 }, { 109, 119 }, 1.f, -1);
  cv::rectangle(g, { 130, 60 }, { 229, 119 }, 1.f, -1); // y = 59.5 with a 20 px gap
  const Field f = Saliency(g, 2.0);
  EdgeTracerParameters p = PaperTracing();
  p.EndsAtClicks = true;
  const EdgeTracer tracer(f.View(), p);
  const TraceResult r = tracer.TraceSeeds({ 60, 58, 180, 61 }, { 0, 0 });
  ASSERT_EQ(r.Edges.size(), 1u);
  const TracedEdge& e = r.Edges[0];
  EXPECT_FALSE(e.Closed);
  EXPECT_NEAR(e.Points.front().SubX, 60, 1.5);
  EXPECT_NEAR(e.Points.back().SubX, 180, 1.5);
  for (std::size_t i = 0; i < e.Points.size(); ++i)
  {
    EXPECT_NEAR(e.Points[i].SubY, 59.5, 2.0) << i; // across the gap too
    if (i > 0)
    {
      EXPECT_LE(std::abs(e.Points[i].X - e.Points[i - 1].X), 1) << i;
      EXPECT_LE(std::abs(e.Points[i].Y - e.Points[i - 1].Y), 1) << i;
    }
  }
  // a circle from four clicks and back to the first: closed, on the circle
  cv::Mat c(200, 200, CV_32F, cv::Scalar(0.f));
  cv::circle(c, { 100, 100 }, 60, 1.f, -1);
  const Field fc = Saliency(c, 2.0);
  const EdgeTracer round(fc.View(), p);
  const TraceResult rc =
    round.TraceSeeds({ 160, 100, 100, 160, 40, 100, 100, 40, 160, 100 }, { 3, 3, 3, 3, 3 });
  ASSERT_EQ(rc.Edges.size(), 1u);
  EXPECT_TRUE(rc.Edges[0].Closed);
  for (const EdgePoint& q : rc.Edges[0].Points)
    EXPECT_NEAR(std::hypot(q.SubX - 100, q.SubY - 100), 60, 1.5);
  EXPECT_GE(rc.Edges[0].Points.size(), 300u);
}

// MinimumEdgeLength: a click nearer to a speck than to the edge meant gets the edge when the
// speck's crest traces fewer points than asked for (the default takes the nearest crest).
TEST(EdgeTracer, MinimumEdgeLengthSkipsSpecks)
{
  cv::Mat g(120, 200, CV_32F, cv::Scalar(0.f));
  cv::rectangle(g, { 0, 60 }, { 199, 119 }, 1.f, -1); // a step edge at y = 59.5
  cv::rectangle(g, { 97, 48 }, { 102, 50 }, 1.f, -1); // a speck, its lower side 9 px above it
  const Field f = Saliency(g, 2.0);
  const TracedEdge nearest = TraceClick(EdgeTracer(f.View(), PaperTracing()), 100, 53);
  ASSERT_FALSE(nearest.Points.empty());
  EdgeTracerParameters p = PaperTracing();
  p.MinimumEdgeLength = 40;
  const EdgeTracer tracer(f.View(), p);
  const TraceResult r = tracer.TraceSeeds({ 100, 53 });
  ASSERT_EQ(r.Seeds[0].Status, SeedStatus::Traced) << r.Seeds[0].Reason;
  const TracedEdge& e = r.Edges[r.Seeds[0].Edge];
  EXPECT_GE(e.Points.size(), 150u);
  for (const EdgePoint& q : e.Points)
    EXPECT_NEAR(q.SubY, 59.5, 1.0);
  EXPECT_NEAR(r.Seeds[0].CrestY, 59.5, 1.0) << "the crest the click went to is on the edge";
  EXPECT_LT(nearest.Points.size(), 40u) << "the nearest crest is the speck's";
  p.MinimumEdgeLength = 1;
  EXPECT_THROW(EdgeTracer(f.View(), p), EdgeTracerError);
}

// Two parallel edges 6 px apart: the click goes to the nearer one.
TEST(EdgeTracer, ParallelLinesClickGoesToTheNearer)
{
  cv::Mat g(120, 200, CV_32F, cv::Scalar(0.f));
  cv::rectangle(g, { 10, 60 }, { 189, 65 }, 1.f, -1); // edges at y = 59.5 and y = 65.5
  const Field f = Saliency(g, 2.0);
  const EdgeTracer tracer(f.View(), PaperTracing());
  for (double y : { 57.0, 58.5, 61.5 })
  {
    const TracedEdge e = TraceClick(tracer, 100, y);
    ASSERT_FALSE(e.Points.empty()) << y;
    for (const EdgePoint& p : e.Points)
    {
      if (p.X > 30 && p.X < 170)
      {
        ASSERT_NEAR(p.SubY, 59.5, 1.0) << "click at y=" << y;
      }
    }
  }
  for (double y : { 63.5, 67.0, 68.5 })
  {
    const TracedEdge e = TraceClick(tracer, 100, y);
    ASSERT_FALSE(e.Points.empty()) << y;
    for (const EdgePoint& p : e.Points)
    {
      if (p.X > 30 && p.X < 170)
      {
        ASSERT_NEAR(p.SubY, 65.5, 1.0) << "click at y=" << y;
      }
    }
  }
}

// A dashed line of edge tokens (12 px dashes, 6 px gaps) is one edge, traced through its gaps.
// (Tokens rather than drawn strokes: a drawn stroke has two boundaries and corners at each dash
// end, i.e. real junctions.)
TEST(EdgeTracer, DashedLineIsTracedThroughItsGaps)
{
  std::vector<SaliencyToken> tokens;
  for (int x = 20; x < 240; ++x)
    if ((x - 20) % 18 < 12)
    {
      SaliencyToken t;
      t.X = x;
      t.Y = 50;
      t.Stick = 1.f;
      tokens.push_back(t);
    }
  Field f;
  f.W = 260;
  f.H = 100;
  for (auto* m : { &f.L1, &f.L2, &f.Theta, &f.CS, &f.JS })
    m->assign(std::size_t(f.W) * f.H, 0.f);
  SaliencyParameters p;
  p.Scale = 5.0;
  const SaliencyMaps maps{ f.L1.data(), f.L2.data(), f.Theta.data(), f.CS.data(), f.JS.data() };
  ASSERT_TRUE(VoteTokens(tokens, { 0, 0, f.W, f.H }, p, maps));
  const EdgeTracer tracer(f.View(), PaperTracing());
  const TracedEdge e = TraceClick(tracer, 100, 46); // a click 4 px off, above a gap's edge
  ASSERT_FALSE(e.Points.empty());
  int minX = 1000, maxX = -1;
  for (const EdgePoint& q : e.Points)
  {
    EXPECT_NEAR(q.SubY, 50.0, 0.5);
    minX = std::min(minX, q.X);
    maxX = std::max(maxX, q.X);
  }
  EXPECT_LE(minX, 24) << "through the gaps to the first dash";
  EXPECT_GE(maxX, 233) << "through the gaps to the last dash";
  EXPECT_EQ(e.Points.size(), std::size_t(maxX - minX + 1)) << "one point per column, no detour";
}

TEST(EdgeTracer, ClicksFarFromEdgesAreRefused)
{
  cv::Mat g(100, 100, CV_32F, cv::Scalar(0.f));
  cv::rectangle(g, { 70, 70 }, { 99, 99 }, 1.f, -1);
  const Field f = Saliency(g, 3.0);
  const EdgeTracer tracer(f.View(), PaperTracing());
  const TraceResult r = tracer.TraceSeeds({ 20, 20, -5, 10, 150, 3, 85, 68 });
  ASSERT_EQ(r.Seeds.size(), 4u);
  EXPECT_EQ(r.Seeds[0].Status, SeedStatus::NoEdgeNearby);
  EXPECT_NE(r.Seeds[0].Reason.find("no salient edge"), std::string::npos) << r.Seeds[0].Reason;
  EXPECT_EQ(r.Seeds[1].Status, SeedStatus::OutsideImage);
  EXPECT_NE(r.Seeds[1].Reason.find("outside the image"), std::string::npos);
  EXPECT_EQ(r.Seeds[2].Status, SeedStatus::OutsideImage);
  EXPECT_EQ(r.Seeds[3].Status, SeedStatus::Traced) << r.Seeds[3].Reason;
  EXPECT_EQ(r.Edges.size(), 1u);

  // a blank image: every click refused
  cv::Mat blank(50, 50, CV_32F, cv::Scalar(0.3f));
  const Field b = Saliency(blank, 3.0);
  const EdgeTracer none(b.View());
  const TraceResult nothing = none.TraceSeeds({ 25, 25, 1, 1 });
  EXPECT_TRUE(nothing.Edges.empty());
  for (const SeedResult& s : nothing.Seeds)
    EXPECT_EQ(s.Status, SeedStatus::NoEdgeNearby);
  EXPECT_THROW(none.TraceSeeds({ 1, 2, 3 }), EdgeTracerError);
}

TEST(EdgeTracer, BadParametersAndViews)
{
  std::vector<float> m(16, 0.f);
  SaliencyView v{ 4, 4, m.data(), m.data(), m.data(), m.data() };
  EXPECT_NO_THROW(EdgeTracer t(v));
  SaliencyView empty = v;
  empty.Width = 0;
  EXPECT_THROW(EdgeTracer t(empty), EdgeTracerError);
  SaliencyView missing = v;
  missing.Orientation = nullptr;
  EXPECT_THROW(EdgeTracer t(missing), EdgeTracerError);
  EdgeTracerParameters p = PaperTracing();
  p.JunctionThreshold = 0.5;
  EXPECT_THROW(EdgeTracer t(v, p), EdgeTracerError);
  p = {};
  p.SearchRadius = 0;
  EXPECT_THROW(EdgeTracer t(v, p), EdgeTracerError);
  const EdgeTracer t(v);
  EXPECT_THROW(t.Trace(1, 1), EdgeTracerError); // not a crest pixel
}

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
