// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §2.2–2.3 (Filters/Tracing/Core/EdgeTracer.h) on synthetic images (real photos:
// TestEdgeTracerPhotos.cxx).
#include "EdgeTracer.h"
#include "Saliency.h"
#include "SharedData.h"
#include "TestPhotos.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "TestEdgeTracerHelpers.h"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <vector>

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
