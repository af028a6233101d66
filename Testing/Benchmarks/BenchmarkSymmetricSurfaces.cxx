// SPDX-License-Identifier: BSD-3-Clause
// §4.2 benchmark: one bilaterally symmetric object reconstructed from its fitted curves by
// monocle::ReconstructSymmetricSurfaces (correspondences, depths, surface planes, CGAL
// triangulation, mirrored halves) — goal ≤ 5 ms for an object of 10–20 edges — beside a reference
// measured in the same process: one 256² complex cv::dft. Objects: the ground-truth house (10
// edges, 2 surfaces) and car (19 edges, 5 surfaces) of SymmetricTruth.h, and (issue 17) the
// house whose ridge is on the symmetry plane (10 edges, 3 surfaces) and the car with its rear and
// floor (19 edges, 5 surfaces), both built closed (objects 2 and 3); their exact projections
// fitted at 0.05 px, Samples 100 and 200 (the default). Counters:
//   x_dft256       time per object / the reference's time
//   ref_dft256_us  the reference's time
//   triangles of the model
// Run: build/bin/MonocleBenchmarkSymmetricSurfaces
#include "NurbsCurve.h"
#include "SymmetricSurfaces.h"
#include "SymmetricTruth.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include <chrono>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

struct Object
{
  std::vector<monocle::SymmetricCurve> Curves;
  std::vector<monocle::SymmetrySurface> Surfaces;
  bool Closed = false;
};

monocle::NurbsCurve FitSegment(const std::array<monocle::testing::Point2, 2>& segment)
{
  monocle::NurbsFitParameters p;
  p.Tolerance = 0.05;
  std::vector<double> xy;
  for (int i = 0; i <= 40; ++i)
  {
    xy.push_back(segment[0][0] + (segment[1][0] - segment[0][0]) * i / 40);
    xy.push_back(segment[0][1] + (segment[1][1] - segment[0][1]) * i / 40);
  }
  return monocle::FitNurbs(xy.data(), int(xy.size() / 2), false, p).Curve;
}

Object FitClosed(const monocle::testing::SymmetricObject& truth)
{
  Object object;
  object.Closed = true;
  for (std::size_t k = 0; k < truth.Edges.size(); ++k)
  {
    object.Curves.push_back({ FitSegment(truth.Segment(int(k))), truth.Partners[k] });
  }
  for (std::size_t f = 0; f < truth.Surfaces.size(); ++f)
  {
    monocle::SymmetrySurface s;
    s.Id = int(f);
    s.Curves = truth.Surfaces[f];
    s.Parallel = truth.Parallel[f];
    object.Surfaces.push_back(s);
  }
  return object;
}

Object Fit(const monocle::testing::ProjectedPrism& prism)
{
  Object object;
  monocle::NurbsFitParameters p;
  p.Tolerance = 0.05;
  for (std::size_t k = 0; k < prism.Segments.size(); ++k)
  {
    std::vector<double> xy;
    for (int i = 0; i <= 40; ++i)
    {
      const auto& a = prism.Segments[k][0];
      const auto& b = prism.Segments[k][1];
      xy.push_back(a[0] + (b[0] - a[0]) * i / 40);
      xy.push_back(a[1] + (b[1] - a[1]) * i / 40);
    }
    object.Curves.push_back(
      { monocle::FitNurbs(xy.data(), int(xy.size() / 2), false, p).Curve, prism.Partners[k] });
  }
  for (std::size_t f = 0; f < prism.Surfaces.size(); ++f)
  {
    object.Surfaces.push_back({ int(f), prism.Surfaces[f], true });
  }
  return object;
}

const Object& TheObject(int which)
{
  static const Object house =
    Fit(monocle::testing::ProjectedHouse(monocle::testing::MakeHouseView(35, 40)));
  static const Object car =
    Fit(monocle::testing::ProjectedCar(monocle::testing::MakeHouseView(20, 25)));
  static const Object gable =
    FitClosed(monocle::testing::SymmetricHouse(monocle::testing::MakeHouseView(-35, 15)));
  static const Object closedCar =
    FitClosed(monocle::testing::SymmetricCar(monocle::testing::MakeHouseView(-140, 30)));
  const Object* objects[] = { &house, &car, &gable, &closedCar };
  return *objects[which];
}

double ReferenceSeconds()
{
  static const double seconds = []
  {
    cv::Mat a(256, 256, CV_32FC2), b;
    cv::randu(a, -1.0f, 1.0f);
    cv::dft(a, b);
    const auto start = Clock::now();
    const int n = 200;
    for (int i = 0; i < n; ++i)
    {
      cv::dft(a, b);
    }
    return std::chrono::duration<double>(Clock::now() - start).count() / n;
  }();
  return seconds;
}

void BM_SymmetricObject(benchmark::State& state)
{
  const Object& object = TheObject(int(state.range(0)));
  monocle::SymmetricParameters parameters;
  parameters.Samples = int(state.range(1));
  parameters.Closed = object.Closed;
  std::size_t triangles = 0;
  for (auto _ : state)
  {
    const auto result =
      monocle::ReconstructSymmetricSurfaces(object.Curves, object.Surfaces, parameters);
    triangles = 0;
    for (const auto& s : result.Surfaces)
    {
      triangles += s.Triangles.size();
    }
    benchmark::DoNotOptimize(triangles);
  }
  // (time per object) / (the reference's time)
  state.counters["x_dft256"] = benchmark::Counter(double(state.iterations()) * ReferenceSeconds(),
    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["edges"] = double(object.Curves.size());
  state.counters["triangles"] = double(triangles);
  state.counters["ref_dft256_us"] = 1e6 * ReferenceSeconds();
}
BENCHMARK(BM_SymmetricObject)
  ->ArgNames({ "object", "samples" })
  ->Args({ 0, 100 })
  ->Args({ 0, 200 })
  ->Args({ 1, 100 })
  ->Args({ 1, 200 })
  ->Args({ 2, 200 })
  ->Args({ 3, 200 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
} // namespace

BENCHMARK_MAIN();
