// SPDX-License-Identifier: BSD-3-Clause
// §3 benchmark: fitting a 1000-point traced chain at 0.5 px (goal ≤ 100 µs), in the tolerance
// mode and with the paper's fixed count, beside the reference measured in the same process:
// cv::approxPolyDP on the same chain (the paper's first step alone). Counters:
//   us                time per fit, microseconds
//   x_approxPolyDP    time / the reference's time
//   control_points    control points of the fitted curve;  max_px  its achieved max error
// Chains: the longest edge traced on the bundled photo at 1024 × 1024 (its sub-pixel points, at
// most 1000), and a 1000-point ellipse arc one pixel apart with ±0.2 px jitter.
// Run: build/bin/MonocleBenchmarkNurbsFit
#include "EdgeTracer.h"
#include "NurbsCurve.h"
#include "Saliency.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <set>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

std::vector<double> TracedChain()
{
  cv::Mat bgr = cv::imread(MONOCLE_DATA_DIR "/coffee.png", cv::IMREAD_COLOR);
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::resize(grey, grey, { 1024, 1024 }, 0, 0, cv::INTER_CUBIC);
  grey.convertTo(grey, CV_32F, 1.0 / 255);
  const std::size_t n = std::size_t(1024) * 1024;
  static std::vector<float> l1(n), l2(n), th(n), cs(n), js(n);
  monocle::ComputeSaliency(grey.ptr<float>(), 1024, 1024, { 0, 0, 1024, 1024 }, {},
    { l1.data(), l2.data(), th.data(), cs.data(), js.data() });
  const monocle::EdgeTracer tracer({ 1024, 1024, cs.data(), l1.data(), th.data(), js.data() });
  monocle::TracedEdge longest;
  for (int y = 20; y < 1004; y += 23)
    for (int x = 20; x < 1004; x += 23)
    {
      int cx, cy;
      if (tracer.FindEdge(x, y, &cx, &cy))
      {
        monocle::TracedEdge e = tracer.Trace(cx, cy);
        if (e.Points.size() > longest.Points.size())
          longest = std::move(e);
      }
    }
  std::vector<double> xy;
  for (std::size_t i = 0; i < longest.Points.size() && i < 1000; ++i)
  {
    xy.push_back(longest.Points[i].SubX);
    xy.push_back(longest.Points[i].SubY);
  }
  return xy;
}

// 1000 points one pixel apart along an ellipse arc, with ±0.2 px of sub-pixel jitter (the
// tracer's points are sub-pixel crest positions).
std::vector<double> EllipseChain()
{
  std::vector<double> xy;
  std::mt19937 random(4);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  double t = 0;
  while (xy.size() < 2000)
  {
    xy.push_back(500 + 300 * std::cos(t) + jitter(random));
    xy.push_back(500 + 180 * std::sin(t) + jitter(random));
    t += 1.0 / std::hypot(300 * std::sin(t), 180 * std::cos(t));
  }
  return xy;
}

const std::vector<double>& Chain(int which)
{
  static const std::vector<double> traced = TracedChain(), ellipse = EllipseChain();
  return which == 0 ? traced : ellipse;
}

double Reference(int which)
{
  const std::vector<double>& xy = Chain(which);
  std::vector<cv::Point2f> points;
  for (std::size_t i = 0; i < xy.size(); i += 2)
    points.emplace_back(float(xy[i]), float(xy[i + 1]));
  std::vector<cv::Point2f> polygon;
  const int reps = 2000;
  const auto t0 = Clock::now();
  for (int i = 0; i < reps; ++i)
  {
    cv::approxPolyDP(points, polygon, 0.5, false);
    benchmark::DoNotOptimize(polygon.data());
  }
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / reps;
}

void BM_FitNurbs(benchmark::State& state)
{
  const int which = int(state.range(0));
  const auto mode = static_cast<monocle::NurbsFitMode>(state.range(1));
  const std::vector<double>& xy = Chain(which);
  monocle::NurbsFitParameters p;
  p.Tolerance = 0.5;
  p.Mode = mode;
  monocle::NurbsFitResult r;
  double seconds = 0;
  for (auto _ : state)
  {
    const auto t0 = Clock::now();
    r = monocle::FitNurbs(xy.data(), int(xy.size() / 2), false, p);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(r.MaxError);
  }
  const double us = 1e6 * seconds / state.iterations();
  state.counters["us"] = us;
  state.counters["x_approxPolyDP"] = us / Reference(which);
  state.counters["points"] = double(xy.size() / 2);
  state.counters["control_points"] = r.Curve.GetNumberOfControlPoints();
  state.counters["polygon_count"] = r.PolygonControlPoints;
  state.counters["max_px"] = r.MaxError;
  state.SetLabel(std::string(which == 0 ? "traced edge" : "pixel ellipse") +
    (mode == monocle::NurbsFitMode::Tolerance ? ", tolerance mode" : ", paper's count"));
}
} // namespace

BENCHMARK(BM_FitNurbs)
  ->ArgNames({ "chain", "mode" })
  ->Args({ 0, 0 })
  ->Args({ 0, 1 })
  ->Args({ 1, 0 })
  ->Args({ 1, 1 })
  ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
