// SPDX-License-Identifier: BSD-3-Clause
// Whole human edges from coarse clicks (MonocleBenchmarkWholeEdges): the simulated person,
// IntelligentScissorsMB on the same edges, and the reproducibility of single clicks. The
// protocol: the header of BenchmarkWholeEdges.cxx.
#include "BenchmarkWholeEdges.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/segmentation.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace wholeedges
{
// The tracer's parameters: the library's defaults, but for the options (--bridge-length=L:
// BridgeLength; 0 is the paper's §2.3, 8, the default, lets curves go on through junctions where
// they continue).
bool PerEdge = false; // --per-edge: one line per click of the simulated person
double BridgeLength = monocle::EdgeTracerParameters().BridgeLength;
int MinimumEdgeLength = monocle::EdgeTracerParameters().MinimumEdgeLength;
bool FollowCorners = monocle::EdgeTracerParameters().FollowCorners;
double MinimumSaliency = monocle::EdgeTracerParameters().MinimumSaliency;
double JunctionMinimumLambda2 = monocle::EdgeTracerParameters().JunctionMinimumLambda2;
double BridgeAngle = monocle::EdgeTracerParameters().BridgeAngle;
double MaximumTurn = monocle::EdgeTracerParameters().MaximumTurn;
double JunctionThreshold = monocle::EdgeTracerParameters().JunctionThreshold;

namespace
{
monocle::EdgeTracerParameters TracerParameters()
{
  monocle::EdgeTracerParameters p;
  p.BridgeAngle = BridgeAngle;
  p.MaximumTurn = MaximumTurn;
  p.JunctionThreshold = JunctionThreshold;
  p.MinimumSaliency = MinimumSaliency;
  p.JunctionMinimumLambda2 = JunctionMinimumLambda2;
  p.BridgeLength = BridgeLength;
  p.MinimumEdgeLength = MinimumEdgeLength;
  p.FollowCorners = FollowCorners;
  return p;
}

// The clicks of one curve, traced: all of them one curve (CurveId 0), in click order.
monocle::TraceResult TraceCurve(const monocle::EdgeTracer& tracer, const std::vector<double>& xy)
{
  return tracer.TraceSeeds(xy, std::vector<int>(xy.size() / 2, 0));
}

std::vector<cv::Point2d> Points(const monocle::TraceResult& r)
{
  std::vector<cv::Point2d> points;
  for (const monocle::TracedEdge& e : r.Edges)
    for (const monocle::EdgePoint& p : e.Points)
      points.emplace_back(p.SubX, p.SubY);
  return points;
}

// The middle pixel of the longest run of uncovered pixels (wrapping round a closed edge).
cv::Point LongestUntracedMiddle(const HumanEdge& e, const cv::Mat& mask)
{
  const int n = int(e.Pixels.size());
  const auto uncovered = [&](int i) { return mask.at<unsigned char>(e.Pixels[i % n]) == 0; };
  int start = 0;
  if (e.Closed) // start the scan on a covered pixel so that no run is split
    while (start < n && uncovered(start))
      ++start;
  int bestStart = 0, bestLength = 0;
  for (int i = 0; i < n;)
  {
    if (!uncovered(start + i))
    {
      ++i;
      continue;
    }
    int j = i;
    while (j < n && uncovered(start + j))
      ++j;
    if (j - i > bestLength)
    {
      bestLength = j - i;
      bestStart = start + i;
    }
    i = j;
  }
  return e.Pixels[(bestStart + bestLength / 2) % n];
}

// Why a free end of a first-click trace stopped (see the header comment).
std::string FreeEndReason(
  const monocle::EdgeTracer& tracer, const Photo& ph, const monocle::TracedEdge& edge, bool back)
{
  const monocle::EdgePoint& end = back ? edge.Points.back() : edge.Points.front();
  const double sign = back ? 1 : -1;
  std::vector<std::pair<int, int>> chain;
  for (const monocle::EdgePoint& p : edge.Points)
    chain.emplace_back(p.X, p.Y);
  std::sort(chain.begin(), chain.end());
  for (int k = 0; k < 8; ++k)
  {
    const int x = end.X + DX[k], y = end.Y + DY[k];
    if (x < 0 || y < 0 || x >= ph.W || y >= ph.H ||
      std::binary_search(chain.begin(), chain.end(), std::make_pair(x, y)))
      continue;
    if (tracer.IsCrest(x, y))
      return "free end: corner/branch refused";
  }
  const int ax = int(std::lround(end.X + sign * end.TangentX));
  const int ay = int(std::lround(end.Y + sign * end.TangentY));
  if (ax < 0 || ay < 0 || ax >= ph.W || ay >= ph.H)
    return "free end: photo border";
  if (ph.CS[std::size_t(ay) * ph.W + ax] < tracer.GetParameters().MinimumSaliency)
    return "free end: saliency fades";
  return "free end: crest break";
}

void FirstClickStops(const monocle::EdgeTracer& tracer, const Photo& ph, const HumanEdge& human,
  const monocle::TraceResult& r, std::map<std::string, int>& stops)
{
  const monocle::SeedResult& seed = r.Seeds.front();
  if (seed.Status != monocle::SeedStatus::Traced)
  {
    stops[seed.Status == monocle::SeedStatus::NoEdgeNearby ? "click refused: no edge nearby"
        : seed.Status == monocle::SeedStatus::TooShort     ? "click refused: too short"
                                                           : "click refused: outside"]++;
    return;
  }
  const monocle::TracedEdge& edge = r.Edges[seed.Edge];
  if (edge.Closed)
  {
    stops["closed edge"]++;
    return;
  }
  for (bool back : { false, true })
  {
    const monocle::EdgePoint& end = back ? edge.Points.back() : edge.Points.front();
    // inside the human edge: within the tolerance of it, away from its ends
    double best = 1e9;
    std::size_t at = 0;
    for (std::size_t i = 0; i < human.Pixels.size(); ++i)
    {
      const double d = std::hypot(human.Pixels[i].x - end.SubX, human.Pixels[i].y - end.SubY);
      if (d < best)
      {
        best = d;
        at = i;
      }
    }
    const bool inside = best <= Tolerance &&
      (human.Closed || (at > std::size_t(Tolerance) && at + Tolerance < human.Pixels.size() - 1));
    if (!inside)
    {
      // where the chain, walked from the click towards this end, leaves the human edge: past
      // its end (the whole side traced) or midway (it turned onto another crest)
      std::size_t seedAt = 0;
      double seedBest = 1e9;
      for (std::size_t k = 0; k < edge.Points.size(); ++k)
      {
        const double d = std::hypot(edge.Points[k].X - seed.CrestX, edge.Points[k].Y - seed.CrestY);
        if (d < seedBest)
        {
          seedBest = d;
          seedAt = k;
        }
      }
      long last = -1; // the human edge's pixel nearest the last chain point still on it
      for (long k = long(seedAt); k >= 0 && k < long(edge.Points.size()); k += back ? 1 : -1)
      {
        double d = 1e9;
        long near = -1;
        for (std::size_t i = 0; i < human.Pixels.size(); ++i)
        {
          const double di = std::hypot(
            human.Pixels[i].x - edge.Points[k].SubX, human.Pixels[i].y - edge.Points[k].SubY);
          if (di < d)
          {
            d = di;
            near = long(i);
          }
        }
        if (d > Tolerance)
          break;
        last = near;
      }
      const long n = long(human.Pixels.size());
      const bool pastEnd = !human.Closed && last >= 0 &&
        (last <= long(2 * Tolerance) || last >= n - 1 - long(2 * Tolerance));
      stops[pastEnd ? "end past the human edge's end" : "end off: left the human edge midway"]++;
      continue;
    }
    const int junction = back ? edge.EndJunction : edge.StartJunction;
    stops[junction >= 0 ? "inside: junction"
                        : "inside, " + FreeEndReason(tracer, ph, edge, back)]++;
  }
}
} // namespace

Figures RunPerson(std::size_t index)
{
  const Photo& ph = Photos[index];
  const monocle::EdgeTracer tracer(ph.View, TracerParameters());
  Figures f;
  f.Person = true;
  f.Edges = ph.Edges.size();
  cv::Mat mask(ph.H, ph.W, CV_8U);
  cv::Mat overlay;
  if (!OverlayDir.empty())
    overlay = ph.Bgr * 0.4;
  for (std::size_t i = 0; i < ph.Edges.size(); ++i)
  {
    const HumanEdge& e = ph.Edges[i];
    if (!overlay.empty())
      for (const cv::Point& p : e.Pixels)
        overlay.at<cv::Vec3b>(p) = { 0, 200, 0 };
    std::mt19937 random = Random(index, i, 0);
    std::vector<double> xy;
    cv::Point target = e.Pixels[e.Pixels.size() / 2];
    std::vector<cv::Point2d> traced;
    int clicks = 0;
    bool done = false;
    while (!done && clicks < MaximumClicks)
    {
      const cv::Point2d c = Near(target, ClickRadius, random);
      xy.push_back(c.x);
      xy.push_back(c.y);
      ++clicks;
      const auto t0 = Clock::now();
      const monocle::TraceResult r = TraceCurve(tracer, xy);
      f.Ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      if (clicks == 1)
      {
        FirstClickStops(tracer, ph, e, r, f.Stops);
        if (!overlay.empty())
        {
          for (const cv::Point2d& p : Points(r))
            overlay.at<cv::Vec3b>(std::clamp(int(std::lround(p.y)), 0, ph.H - 1),
              std::clamp(int(std::lround(p.x)), 0, ph.W - 1)) = { 0, 0, 255 };
          cv::circle(
            overlay, { int(std::lround(c.x)), int(std::lround(c.y)) }, 3, cv::Scalar(255, 255, 0));
        }
      }
      traced = Points(r);
      Stamp(mask, traced, Tolerance);
      const double covered = Covered(e, mask);
      if (clicks == 1)
        f.FirstCoverage.push_back(covered);
      if (PerEdge)
      {
        std::printf("%s edge %zu (%zu px%s) click %d at (%.1f, %.1f): covered %.0f %%, %zu points",
          ph.Name.c_str(), i, e.Pixels.size(), e.Closed ? ", closed" : "", clicks, c.x, c.y,
          100 * covered, traced.size());
        for (const monocle::SeedResult& s : r.Seeds)
          if (s.Status != monocle::SeedStatus::Traced)
            std::printf("; a click refused: %s", s.Reason.c_str());
        // where the last click went: its crest pixel, and how far the output passes from it
        const monocle::SeedResult& last = r.Seeds.back();
        double nearest = 1e9;
        for (const cv::Point2d& p : traced)
          nearest = std::min(nearest, std::hypot(p.x - c.x, p.y - c.y));
        std::printf("; crest (%d, %d), %.1f px off, output %.1f px off", last.CrestX, last.CrestY,
          std::hypot(last.CrestX - c.x, last.CrestY - c.y), nearest);
        std::printf("\n");
      }
      done = covered >= TracedShare;
      if (!done)
        target = LongestUntracedMiddle(e, mask);
    }
    f.Clicks.push_back(done ? clicks : MaximumClicks + 1);
    if (!overlay.empty())
      cv::putText(overlay, std::to_string(int(f.Clicks.back())), e.Pixels[e.Pixels.size() / 2],
        cv::FONT_HERSHEY_PLAIN, 0.8, cv::Scalar(255, 255, 255));
    f.Points += traced.size();
    for (const cv::Point2d& p : traced)
      f.OnBoundary += NearBoundary(ph.AnyBoundary, p.x, p.y, BoundaryRadius);
  }
  if (!overlay.empty())
    cv::imwrite(OverlayDir + "/" + ph.Name + "_first_click.png", overlay);
  return f;
}

Figures RunScissors(std::size_t index)
{
  const Photo& ph = Photos[index];
  Figures f;
  f.Scissors = true;
  f.Edges = ph.Edges.size();
  cv::segmentation::IntelligentScissorsMB tool;
  tool.setEdgeFeatureCannyParameters(32, 100);
  tool.setGradientMagnitudeMaxLimit(200);
  tool.applyImage(ph.Bgr); // once, like the saliency
  cv::Mat mask(ph.H, ph.W, CV_8U);
  for (const HumanEdge& e : ph.Edges)
  {
    std::vector<std::pair<cv::Point, cv::Point>> paths;
    if (e.Closed)
      paths = { { e.Pixels.front(), e.Pixels[e.Pixels.size() / 2] },
        { e.Pixels[e.Pixels.size() / 2], e.Pixels.front() } };
    else
      paths = { { e.Pixels.front(), e.Pixels.back() } };
    std::vector<cv::Point2d> traced;
    for (const auto& ends : paths)
    {
      std::vector<cv::Point> contour;
      const auto t0 = Clock::now();
      tool.buildMap(ends.first);
      tool.getContour(ends.second, contour);
      f.ScissorsMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      for (const cv::Point& p : contour)
        traced.emplace_back(p.x, p.y);
    }
    Stamp(mask, traced, Tolerance);
    f.ScissorsTraced += Covered(e, mask) >= TracedShare;
    f.ScissorsPoints += traced.size();
    for (const cv::Point2d& p : traced)
      f.ScissorsOnBoundary += NearBoundary(ph.AnyBoundary, p.x, p.y, BoundaryRadius);
  }
  return f;
}

Figures RunReproducibility(std::size_t index)
{
  const Photo& ph = Photos[index];
  const monocle::EdgeTracer tracer(ph.View, TracerParameters());
  Figures f;
  f.Reproducibility = true;
  f.Edges = ph.Edges.size();
  for (std::size_t i = 0; i < ph.Edges.size(); ++i)
  {
    const HumanEdge& e = ph.Edges[i];
    std::mt19937 random = Random(index, i, 1);
    std::uniform_int_distribution<std::size_t> along(e.Pixels.size() / 4, 3 * e.Pixels.size() / 4);
    std::vector<std::vector<std::pair<double, double>>> results;
    std::vector<std::set<std::pair<int, int>>> pixels; // each click's chain pixels
    std::vector<std::pair<int, int>> crests;           // each click's crest pixel
    for (int k = 0; k < ReproducibilityClicks; ++k)
    {
      const cv::Point2d c = Near(e.Pixels[along(random)], ReproducibilityRadius, random);
      const monocle::TraceResult r = TraceCurve(tracer, { c.x, c.y });
      std::vector<std::pair<double, double>> set;
      for (const cv::Point2d& p : Points(r))
        set.emplace_back(p.x, p.y);
      std::sort(set.begin(), set.end());
      f.ReproducibilityRefused += set.empty();
      ++f.ReproducibilityClicksGiven;
      std::set<std::pair<int, int>> on;
      for (const monocle::TracedEdge& t : r.Edges)
        for (const monocle::EdgePoint& p : t.Points)
          on.emplace(p.X, p.Y);
      pixels.push_back(std::move(on));
      crests.emplace_back(r.Seeds[0].CrestX, r.Seeds[0].CrestY);
      results.push_back(std::move(set));
    }
    for (std::size_t a = 0; a < results.size(); ++a)
      for (std::size_t b = 0; b < results.size(); ++b)
        if (a != b && results[a] != results[b] && !results[a].empty() && !results[b].empty())
          (pixels[a].count(crests[b]) ? f.DifferOnChain : f.DifferOffChain) += 1;
    if (PerEdge)
    {
      // the distinct results: how many clicks gave each, its points, the share of the human edge
      // it covers and the share of its points near the human edge (within the tolerance)
      cv::Mat mask(ph.H, ph.W, CV_8U), near(ph.H, ph.W, CV_8U);
      std::vector<cv::Point2d> human(e.Pixels.begin(), e.Pixels.end());
      Stamp(near, human, Tolerance);
      std::map<std::vector<std::pair<double, double>>, int> groups;
      for (const auto& r : results)
        ++groups[r];
      std::printf("%s edge %zu (%zu px): %zu distinct results:", ph.Name.c_str(), i,
        e.Pixels.size(), groups.size());
      for (const auto& [set, count] : groups)
      {
        std::vector<cv::Point2d> points;
        std::size_t onEdge = 0;
        for (const auto& q : set)
        {
          points.emplace_back(q.first, q.second);
          onEdge += near.at<unsigned char>(std::clamp(int(std::lround(q.second)), 0, ph.H - 1),
                      std::clamp(int(std::lround(q.first)), 0, ph.W - 1)) != 0;
        }
        Stamp(mask, points, Tolerance);
        std::printf(" [%d x %zu points, covers %.0f %%, %.0f %% on it]", count, set.size(),
          100 * Covered(e, mask), set.empty() ? 0.0 : 100.0 * onEdge / set.size());
      }
      std::printf("\n");
    }
    std::sort(results.begin(), results.end());
    const std::size_t distinct = std::unique(results.begin(), results.end()) - results.begin();
    f.Distinct.push_back(double(distinct));
    const bool same = distinct == 1;
    f.Reproducible += same;
  }
  return f;
}
} // namespace wholeedges
