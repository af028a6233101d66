// SPDX-License-Identifier: BSD-3-Clause
// §4.1 benchmark: reconstructing one generalized-cylinder part from its fitted curves (goal
// ≤ 2 ms), beside the reference measured in the same process: cv::fitEllipseDirect on the
// cross-section's samples (one step of the reconstruction). Counters:
//   us                    time per part, microseconds
//   x_fitEllipseDirect    time / the reference's time
//   rings                 axis points (symmetry lines) of the part
// The part: a vase (radius 10 + 6 sin πt) 100 px long, tilted 30° out of the image plane, its
// limbs and rim exact orthographic projections fitted at 0.05 px; Samples 100, 200 (the
// default), 400, RingResolution 36.
// Run: build/bin/MonocleBenchmarkGeneralizedCylinder
#include "GeneralizedCylinder.h"
#include "GeneralizedCylinderTruth.h"
#include "NurbsCurve.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

struct Vase
{
  monocle::NurbsCurve Limb1, Limb2, Rim;
};

monocle::NurbsCurve Fit(const std::vector<double>& xy, bool closed)
{
  monocle::NurbsFitParameters p;
  p.Tolerance = 0.05;
  return monocle::FitNurbs(xy.data(), int(xy.size() / 2), closed, p).Curve;
}

const Vase& TheVase()
{
  static const Vase vase = []
  {
    const auto gc = monocle::testing::ProjectStraightGeneralizedCylinder(
      50, 100, 30 * M_PI / 180, 100, [](double t) { return 10 + 6 * std::sin(M_PI * t); });
    return Vase{ Fit(gc.Upper, false), Fit(gc.Lower, false), Fit(gc.Rim, true) };
  }();
  return vase;
}

double ReferenceSeconds(int samples)
{
  const Vase& vase = TheVase();
  std::vector<cv::Point2f> points;
  for (int k = 0; k < samples; ++k)
  {
    const double u0 = vase.Rim.GetFirstParameter(), u1 = vase.Rim.GetLastParameter();
    double p[2];
    vase.Rim.Evaluate(u0 + (u1 - u0) * k / samples, 0, p);
    points.emplace_back(float(p[0]), float(p[1]));
  }
  const auto start = Clock::now();
  const int repeats = 2000;
  double sink = 0;
  for (int r = 0; r < repeats; ++r)
  {
    sink += cv::fitEllipseDirect(points).size.width;
  }
  benchmark::DoNotOptimize(sink);
  return std::chrono::duration<double>(Clock::now() - start).count() / repeats;
}

void BM_ReconstructGeneralizedCylinder(benchmark::State& state)
{
  const Vase& vase = TheVase();
  monocle::GeneralizedCylinderParameters p;
  p.Samples = int(state.range(0));
  p.RingResolution = 36;
  const double reference = ReferenceSeconds(p.Samples);
  int rings = 0;
  const auto start = Clock::now();
  for (auto _ : state)
  {
    const auto part = monocle::ReconstructGeneralizedCylinder(vase.Limb1, vase.Limb2, vase.Rim, p);
    rings = part.Rings;
    benchmark::DoNotOptimize(part.Vertices.data());
  }
  const double seconds =
    std::chrono::duration<double>(Clock::now() - start).count() / double(state.iterations());
  state.counters["us"] = seconds * 1e6;
  state.counters["x_fitEllipseDirect"] = seconds / reference;
  state.counters["rings"] = rings;
}
BENCHMARK(BM_ReconstructGeneralizedCylinder)
  ->ArgName("samples")
  ->Arg(100)
  ->Arg(200)
  ->Arg(400)
  ->Unit(benchmark::kMicrosecond);
} // namespace

BENCHMARK_MAIN();
