// SPDX-License-Identifier: BSD-3-Clause
// §4.1 benchmark: reconstructing one generalized-cylinder part from its fitted curves (goal
// ≤ 2 ms), beside the reference measured in the same process: cv::fitEllipseDirect on the
// cross-section's samples (one step of the reconstruction). Counters:
//   us, cpu_us            time per part, microseconds, wall and the thread's CPU time
//   x_fitEllipseDirect    wall time / the reference's, the reference run 8 times after the
//                         part in every iteration (the same load for both)
//   cpu_x_fitEllipseDirect  the same ratio of CPU times
//   rings                 axis points (symmetry lines) of the part
//   polygons              the filter's output cells
// BM_GeneralizedCylinderFilter runs the same part through vtkMonocleGeneralizedCylinder (what
// the modeler's `cylinders` stage runs: curves in, mesh, normals, texture coordinates, caps out).
// The part: a vase (radius 10 + 6 sin πt) 100 px long, tilted 30° out of the image plane, its
// limbs and rim exact orthographic projections fitted at 0.05 px; Samples 100, 200 (the
// default), 400, RingResolution 36.
// Run: build/bin/MonocleBenchmarkGeneralizedCylinder
#include "GeneralizedCylinder.h"
#include "GeneralizedCylinderTruth.h"
#include "Labels.h"
#include "MonocleNurbsPolyData.h"
#include "NurbsCurve.h"
#include "vtkMonocleGeneralizedCylinder.h"

#include "vtkCellData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <ctime>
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

// The reference's input: the rim's samples, as the reconstruction samples it.
std::vector<cv::Point2f> ReferencePoints(int samples)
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
  return points;
}

double ThreadSeconds()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Times `work` (one part) and, right after it in every iteration, `ReferenceRepeats` runs of
// the reference, so that both see the same load (on a shared machine a reference measured once
// before the loop drifted by half against it); wall and thread-CPU time for both.
constexpr int ReferenceRepeats = 8;
template <class Work>
void Measure(benchmark::State& state, int samples, Work work)
{
  const std::vector<cv::Point2f> points = ReferencePoints(samples);
  double wall = 0, cpu = 0, referenceWall = 0, referenceCpu = 0, sink = 0;
  for (auto _ : state)
  {
    auto start = Clock::now();
    double cpuStart = ThreadSeconds();
    work();
    auto end = Clock::now();
    double cpuEnd = ThreadSeconds();
    wall += std::chrono::duration<double>(end - start).count();
    cpu += cpuEnd - cpuStart;
    for (int r = 0; r < ReferenceRepeats; ++r)
    {
      sink += cv::fitEllipseDirect(points).size.width;
    }
    start = Clock::now();
    cpuStart = ThreadSeconds();
    referenceWall += std::chrono::duration<double>(start - end).count();
    referenceCpu += cpuStart - cpuEnd;
  }
  benchmark::DoNotOptimize(sink);
  const double n = double(state.iterations());
  state.counters["us"] = wall / n * 1e6;
  state.counters["cpu_us"] = cpu / n * 1e6;
  state.counters["x_fitEllipseDirect"] = wall / (referenceWall / ReferenceRepeats);
  state.counters["cpu_x_fitEllipseDirect"] = cpu / (referenceCpu / ReferenceRepeats);
}

void BM_ReconstructGeneralizedCylinder(benchmark::State& state)
{
  const Vase& vase = TheVase();
  monocle::GeneralizedCylinderParameters p;
  p.Samples = int(state.range(0));
  p.RingResolution = 36;
  int rings = 0;
  Measure(state, p.Samples,
    [&]
    {
      const auto part =
        monocle::ReconstructGeneralizedCylinder(vase.Limb1, vase.Limb2, vase.Rim, p);
      rings = part.Rings;
      benchmark::DoNotOptimize(part.Vertices.data());
    });
  state.counters["rings"] = rings;
}
BENCHMARK(BM_ReconstructGeneralizedCylinder)
  ->ArgName("samples")
  ->Arg(100)
  ->Arg(200)
  ->Arg(400)
  ->Unit(benchmark::kMicrosecond);

// The same part through the VTK filter (what the modeler's `cylinders` stage runs): the labelled
// NURBS curves in, the meshed, textured surface with its cap fans out; a 1224 × 816 photo as
// input 1, for texture coordinates. Re-executed each iteration (Modified).
void BM_GeneralizedCylinderFilter(benchmark::State& state)
{
  const Vase& vase = TheVase();
  vtkNew<vtkPolyData> curves;
  vtkNew<vtkPolyData> controlPolygons;
  monocle::NurbsToPolyData(
    { vase.Limb1, vase.Limb2, vase.Rim }, { 0, 0, 0 }, 8, curves, controlPolygons);
  vtkNew<vtkIntArray> labels, parts;
  labels->SetName(monocle::LabelArrayName);
  parts->SetName(monocle::PartIdArrayName);
  for (const int label : { monocle::LimbEdge, monocle::LimbEdge, monocle::CrossSection })
  {
    labels->InsertNextValue(label);
    parts->InsertNextValue(0);
  }
  curves->GetCellData()->AddArray(labels);
  curves->GetCellData()->AddArray(parts);
  vtkNew<vtkImageData> photo;
  photo->SetDimensions(1224, 816, 1);
  photo->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vtkNew<vtkMonocleGeneralizedCylinder> filter;
  filter->SetInputData(curves);
  filter->SetInputData(1, photo);
  filter->SetSamples(int(state.range(0)));
  filter->SetRingResolution(36);
  vtkIdType polygons = 0;
  Measure(state, int(state.range(0)),
    [&]
    {
      filter->Modified();
      filter->Update();
      polygons = filter->GetOutput()->GetNumberOfPolys();
    });
  if (polygons == 0)
  {
    state.SkipWithError("the filter failed");
  }
  state.counters["polygons"] = double(polygons);
}
BENCHMARK(BM_GeneralizedCylinderFilter)
  ->ArgName("samples")
  ->Arg(200)
  ->Unit(benchmark::kMicrosecond);
} // namespace

BENCHMARK_MAIN();
