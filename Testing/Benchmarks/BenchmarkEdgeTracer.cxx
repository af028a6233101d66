// SPDX-License-Identifier: BSD-3-Clause
// §2.2–2.3 benchmark: snap + trace per click on a 1024 × 1024 photo (the bundled coffee photo
// resampled, σ = 2), side by side in the same process with the two live-wire tools that compute
// a shortest path between clicks: OpenCV's IntelligentScissorsMB (applyImage once, then buildMap
// + getContour per path) and VTK's vtkDijkstraImageGeodesicPath (on a gradient-magnitude cost
// image, StopWhenEndReached on), both between the end points of the same edges. Counters:
//   median_ms, p95_ms   per click (Monocle) or per path (live wires)
//   distinct            distinct results from 20 clicks within 5 px of the same edge (Monocle:
//                       the click; live wires: both end clicks), averaged over the edges
//   distinct_on_edge    Monocle: the same, counting only the clicks whose nearest crest pixel
//                       is on that edge (the others rightly went to a nearer edge)
//   off_edge            Monocle: fraction of the clicks that went to another, nearer edge
//   x_monocle           median time / Monocle's median time
// Run: build/bin/MonocleBenchmarkEdgeTracer
#include "EdgeTracer.h"
#include "Saliency.h"

#include "vtkDijkstraImageGeodesicPath.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/segmentation.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <random>
#include <set>
#include <vector>

namespace
{
constexpr int Size = 1024;
constexpr int Edges = 10;
constexpr int Clicks = 20;
using Clock = std::chrono::steady_clock;

struct Setup
{
  cv::Mat Bgr, Grey;
  std::vector<float> L1, L2, Theta, CS, JS;
  monocle::SaliencyView View;
  struct Edge
  {
    cv::Point Start, End;
    std::vector<cv::Point2d> Points; // sub-pixel points, for clicks near the edge
  };
  std::vector<Edge> Chosen;
};

const Setup& Data()
{
  static const Setup setup = []
  {
    Setup s;
    cv::Mat bgr = cv::imread(MONOCLE_DATA_DIR "/coffee.png", cv::IMREAD_COLOR);
    if (bgr.empty())
    {
      std::cerr << "cannot read the bundled photo\n";
      std::exit(1);
    }
    cv::resize(bgr, s.Bgr, { Size, Size }, 0, 0, cv::INTER_CUBIC);
    cv::cvtColor(s.Bgr, s.Grey, cv::COLOR_BGR2GRAY);
    cv::Mat g;
    s.Grey.convertTo(g, CV_32F, 1.0 / 255);
    const std::size_t n = std::size_t(Size) * Size;
    for (auto* m : { &s.L1, &s.L2, &s.Theta, &s.CS, &s.JS })
      m->assign(n, 0.f);
    monocle::ComputeSaliency(g.ptr<float>(), Size, Size, { 0, 0, Size, Size }, {},
      { s.L1.data(), s.L2.data(), s.Theta.data(), s.CS.data(), s.JS.data() });
    s.View = { Size, Size, s.CS.data(), s.L1.data(), s.Theta.data(), s.JS.data() };
    // Edges to click on: strong, open edges of at least 60 points, found on a coarse grid.
    const monocle::EdgeTracer tracer(s.View);
    std::set<std::pair<int, int>> seen;
    for (int y = 40; y < Size - 40 && int(s.Chosen.size()) < Edges; y += 37)
      for (int x = 40; x < Size - 40 && int(s.Chosen.size()) < Edges; x += 41)
      {
        int cx, cy;
        if (!tracer.FindEdge(x, y, &cx, &cy) || s.CS[std::size_t(cy) * Size + cx] < 0.7f)
          continue;
        const monocle::TracedEdge e = tracer.Trace(cx, cy);
        if (e.Points.size() < 60 || e.Closed ||
          !seen.insert({ e.Points.front().X, e.Points.front().Y }).second)
          continue;
        Setup::Edge chosen;
        chosen.Start = { e.Points.front().X, e.Points.front().Y };
        chosen.End = { e.Points.back().X, e.Points.back().Y };
        for (const auto& p : e.Points)
          chosen.Points.emplace_back(p.SubX, p.SubY);
        s.Chosen.push_back(chosen);
      }
    return s;
  }();
  return setup;
}

double Percentile(std::vector<double> v, double q)
{
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * (v.size() - 1) + 0.5))];
}

cv::Point2d Near(const cv::Point2d& p, std::mt19937& random)
{
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), radius(0, 5);
  const double a = angle(random), r = radius(random);
  return { p.x + r * std::cos(a), p.y + r * std::sin(a) };
}

double MonocleMedian = 0;

void BM_MonocleSnapAndTrace(benchmark::State& state)
{
  const Setup& s = Data();
  const monocle::EdgeTracer tracer(s.View);
  std::mt19937 random(1);
  std::vector<double> times;
  double distinct = 0, distinctOnEdge = 0, offEdge = 0;
  for (auto _ : state)
  {
    times.clear();
    distinct = distinctOnEdge = offEdge = 0;
    for (const Setup::Edge& e : s.Chosen)
    {
      std::set<std::vector<int>> results, onEdge;
      std::set<std::pair<int, int>> own;
      for (const cv::Point2d& p : e.Points)
        own.insert({ int(std::lround(p.x)), int(std::lround(p.y)) });
      std::uniform_int_distribution<std::size_t> along(
        e.Points.size() / 4, 3 * e.Points.size() / 4);
      for (int k = 0; k < Clicks; ++k)
      {
        const cv::Point2d c = Near(e.Points[along(random)], random);
        const auto t0 = Clock::now();
        int cx = -1, cy = -1;
        monocle::TracedEdge edge;
        if (tracer.FindEdge(c.x, c.y, &cx, &cy))
          edge = tracer.Trace(cx, cy);
        times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        std::vector<int> key;
        for (const auto& p : edge.Points)
        {
          key.push_back(p.X);
          key.push_back(p.Y);
        }
        results.insert(key);
        if (!edge.Points.empty() && own.count({ cx, cy }))
          onEdge.insert(key);
        else
          offEdge += 1.0 / (Clicks * s.Chosen.size());
      }
      distinct += double(results.size()) / s.Chosen.size();
      distinctOnEdge += double(onEdge.size()) / s.Chosen.size();
    }
  }
  state.counters["distinct_on_edge"] = distinctOnEdge;
  state.counters["off_edge"] = offEdge;
  MonocleMedian = Percentile(times, 0.5);
  state.counters["median_ms"] = MonocleMedian;
  state.counters["p95_ms"] = Percentile(times, 0.95);
  state.counters["distinct"] = distinct;
  state.counters["edges"] = double(s.Chosen.size());
}

void BM_OpenCVIntelligentScissors(benchmark::State& state)
{
  const Setup& s = Data();
  cv::segmentation::IntelligentScissorsMB tool;
  tool.setEdgeFeatureCannyParameters(32, 100);
  tool.setGradientMagnitudeMaxLimit(200);
  tool.applyImage(s.Bgr); // once, like the saliency
  std::mt19937 random(2);
  std::vector<double> times;
  double distinct = 0;
  for (auto _ : state)
  {
    times.clear();
    distinct = 0;
    for (const Setup::Edge& e : s.Chosen)
    {
      std::set<std::vector<int>> results;
      for (int k = 0; k < Clicks; ++k)
      {
        // the two end clicks of the same edge, each within 5 px (the first click exact)
        const cv::Point2d a = k ? Near(cv::Point2d(e.Start), random) : cv::Point2d(e.Start);
        const cv::Point2d b = k ? Near(cv::Point2d(e.End), random) : cv::Point2d(e.End);
        const cv::Point pa(std::clamp(int(std::lround(a.x)), 0, Size - 1),
          std::clamp(int(std::lround(a.y)), 0, Size - 1));
        const cv::Point pb(std::clamp(int(std::lround(b.x)), 0, Size - 1),
          std::clamp(int(std::lround(b.y)), 0, Size - 1));
        std::vector<cv::Point> contour;
        const auto t0 = Clock::now();
        tool.buildMap(pa);
        tool.getContour(pb, contour);
        times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        std::vector<int> key;
        for (const cv::Point& p : contour)
        {
          key.push_back(p.x);
          key.push_back(p.y);
        }
        results.insert(key);
      }
      distinct += double(results.size()) / s.Chosen.size();
    }
  }
  state.counters["median_ms"] = Percentile(times, 0.5);
  state.counters["p95_ms"] = Percentile(times, 0.95);
  state.counters["distinct"] = distinct;
  if (MonocleMedian > 0)
    state.counters["x_monocle"] = Percentile(times, 0.5) / MonocleMedian;
}

void BM_VTKDijkstraImageGeodesicPath(benchmark::State& state)
{
  const Setup& s = Data();
  // cost: small on strong gradients (the usual live-wire cost)
  cv::Mat gx, gy, magnitude;
  cv::Sobel(s.Grey, gx, CV_32F, 1, 0);
  cv::Sobel(s.Grey, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, magnitude);
  double top;
  cv::minMaxLoc(magnitude, nullptr, &top);
  vtkNew<vtkImageData> cost;
  cost->SetDimensions(Size, Size, 1);
  cost->AllocateScalars(VTK_FLOAT, 1);
  auto* c = static_cast<float*>(cost->GetScalarPointer());
  for (int y = 0; y < Size; ++y)
    for (int x = 0; x < Size; ++x)
      c[y * Size + x] = 1.f - magnitude.at<float>(y, x) / float(top);
  std::mt19937 random(3);
  std::vector<double> times;
  double distinct = 0;
  const int edges = std::min<int>(3, int(s.Chosen.size())); // seconds per path: a few suffice
  const int clicks = 3;
  for (auto _ : state)
  {
    times.clear();
    distinct = 0;
    for (int i = 0; i < edges; ++i)
    {
      const Setup::Edge& e = s.Chosen[i];
      std::set<std::vector<vtkIdType>> results;
      for (int k = 0; k < clicks; ++k)
      {
        const cv::Point2d a = k ? Near(cv::Point2d(e.Start), random) : cv::Point2d(e.Start);
        const cv::Point2d b = k ? Near(cv::Point2d(e.End), random) : cv::Point2d(e.End);
        const int ax = std::clamp(int(std::lround(a.x)), 0, Size - 1);
        const int ay = std::clamp(int(std::lround(a.y)), 0, Size - 1);
        const int bx = std::clamp(int(std::lround(b.x)), 0, Size - 1);
        const int by = std::clamp(int(std::lround(b.y)), 0, Size - 1);
        vtkNew<vtkDijkstraImageGeodesicPath> path;
        path->SetInputData(cost);
        path->SetStartVertex(vtkIdType(ay) * Size + ax);
        path->SetEndVertex(vtkIdType(by) * Size + bx);
        path->StopWhenEndReachedOn();
        const auto t0 = Clock::now();
        path->Update();
        times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        vtkIdList* ids = path->GetIdList();
        std::vector<vtkIdType> key(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
        results.insert(key);
      }
      distinct += double(results.size()) / edges;
    }
  }
  state.counters["median_ms"] = Percentile(times, 0.5);
  state.counters["p95_ms"] = Percentile(times, 0.95);
  state.counters["distinct_of_3"] = distinct;
  if (MonocleMedian > 0)
    state.counters["x_monocle"] = Percentile(times, 0.5) / MonocleMedian;
}
} // namespace

BENCHMARK(BM_MonocleSnapAndTrace)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenCVIntelligentScissors)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VTKDijkstraImageGeodesicPath)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
