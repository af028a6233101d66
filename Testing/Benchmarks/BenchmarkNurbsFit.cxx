// SPDX-License-Identifier: BSD-3-Clause
// §3 benchmark: the tolerance-mode NURBS fit beside OpenCASCADE's Geom2dAPI_PointsToBSpline
// (degree 2, C1, the same tolerance, the same chains), measured in the same run.
//
// The comparison (printed first, and asserted with --check):
//   - chains: 12 pixel-quantized analytic chains (4 ellipse arcs, 4 sines, 4 spirals, 239–1001
//     points: the curve sampled finely, rounded to pixels, thinned to an 8-connected chain) and
//     the edges traced on the photos of Testing/Data/Photos and, when present, the BSDS500
//     photos of the shared data (seeds every 40 px, default saliency and tracer, the edges' sub-
//     pixel points, edges of at least 20 points, closed ones fitted closed);
//   - tolerances 1 px and 0.5 px;
//   - per set: control points in all (Monocle and OpenCASCADE) and their ratio; the two-sided
//     (Hausdorff) error of every Monocle curve, measured here independently of the fit: points →
//     curve by NurbsCurve::ClosestParameter, curve → polyline by 64 samples per knot span (at
//     least 4 per chain point) against every segment of the polyline; the time per 1000 points
//     of both (the fit repeated, OpenCASCADE once) and their ratio.
//   --check: exits 1 unless, on every set, Monocle's total ≤ OpenCASCADE's and every curve's
//     two-sided error ≤ the tolerance (1e-9 px of rounding). Without OpenCASCADE (an optional
//     dependency of this benchmark only) the counts cannot be compared: it says so, checks the
//     two-sided errors and exits 77 (skipped).
//   --check-speed: --check, and exits 1 unless on every set the fit takes ≤ 100 µs of thread
//     CPU per 1000 points, the fastest of 5 repetitions per chain (CPU time and the minimum: a
//     loaded machine slows neither much). cv::approxPolyDP on the same chains, timed the same way
//     in the same run, is printed beside it as the reference.
//   --no-compare: only the Google Benchmark timings below (the smoke test).
// Then Google Benchmark: one 1000-point chain at 0.5 px, tolerance mode and the paper's fixed
// count, beside cv::approxPolyDP (the paper's §3.1.1 step alone) and, with OpenCASCADE, its fit.
//   --dump=FILE: writes every fitted curve (order, knots, control points, weights in %a), to
//     check that a change to the fit leaves its curves bit-identical.
// Run: build/bin/MonocleBenchmarkNurbsFit [--check] [--max-photos=N] [--dump=FILE]
#include "EdgeTracer.h"
#include "NurbsCurve.h"
#include "Saliency.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#ifdef MONOCLE_HAVE_OPENCASCADE
#include <Geom2dAPI_PointsToBSpline.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <GeomAbs_Shape.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#endif

#include <sys/stat.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

// This thread's CPU time, seconds: unlike the wall clock it does not count the time the thread
// waits for a core, so a loaded machine (2 cores shared by many builds) slows it far less.
double ThreadSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// The goal of issue 20, µs of fit per 1000 chain points (tolerance mode), asserted by
// --check-speed on the min-of-repetitions thread CPU time.
constexpr double SpeedGoalMicroseconds = 100;

struct Chain
{
  std::vector<double> XY;
  bool Closed = false;
};

// The curve sampled 200 000 times, rounded to pixels, each new pixel appended, and a pixel
// dropped when the next one is 8-adjacent to the one before it (an 8-connected, thin chain).
std::vector<double> Quantize(
  const std::function<void(double, double*, double*)>& f, double t0, double t1)
{
  std::vector<double> xy;
  const int steps = 200000;
  for (int k = 0; k <= steps; ++k)
  {
    double x, y;
    f(t0 + (t1 - t0) * k / steps, &x, &y);
    const double px = std::round(x), py = std::round(y);
    if (xy.empty() || px != xy[xy.size() - 2] || py != xy.back())
    {
      if (xy.size() >= 4 && std::fabs(px - xy[xy.size() - 4]) <= 1 &&
        std::fabs(py - xy[xy.size() - 3]) <= 1)
      {
        xy.pop_back();
        xy.pop_back();
      }
      xy.push_back(px);
      xy.push_back(py);
    }
  }
  return xy;
}

std::vector<Chain> AnalyticChains()
{
  std::vector<Chain> out;
  // ellipse arcs: semi-axes, angles, rotation
  const double ellipses[4][5] = { { 120, 70, 0.3, 2.9, 0 }, { 220, 140, -0.5, 2.6, 0.4 },
    { 300, 110, 0.2, 3.6, -0.3 }, { 160, 150, 0, 5.2, 0.8 } };
  for (const auto& e : ellipses)
    out.push_back({ Quantize(
      [&](double t, double* x, double* y)
      {
        const double cx = e[0] * std::cos(t), cy = e[1] * std::sin(t);
        *x = 400 + cx * std::cos(e[4]) - cy * std::sin(e[4]);
        *y = 400 + cx * std::sin(e[4]) + cy * std::cos(e[4]);
      },
      e[2], e[3]) });
  // sines: amplitude, wavelength / 2π, length
  const double sines[4][3] = { { 20, 40, 400 }, { 35, 70, 700 }, { 12, 25, 350 },
    { 50, 110, 1000 } };
  for (const auto& s : sines)
    out.push_back({ Quantize(
      [&](double t, double* x, double* y)
      {
        *x = 10 + t;
        *y = 300 + s[0] * std::sin(t / s[1]);
      },
      0, s[2]) });
  // Archimedean spirals: start radius, growth per radian, turns in π
  const double spirals[4][3] = { { 10, 6, 3.2 }, { 30, 4, 4.1 }, { 5, 10, 2.6 }, { 60, 3, 3.6 } };
  for (const auto& s : spirals)
    out.push_back({ Quantize(
      [&](double t, double* x, double* y)
      {
        *x = 500 + (s[0] + s[1] * t) * std::cos(t);
        *y = 500 + (s[0] + s[1] * t) * std::sin(t);
      },
      0, s[2] * M_PI) });
  return out;
}

std::vector<Chain> TracedChains(const std::string& photo)
{
  cv::Mat bgr = cv::imread(photo, cv::IMREAD_COLOR);
  std::vector<Chain> out;
  if (bgr.empty())
    return out;
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(grey, CV_32F, 1.0 / 255);
  const int w = grey.cols, h = grey.rows;
  const std::size_t n = std::size_t(w) * h;
  std::vector<float> l1(n), l2(n), th(n), cs(n), js(n);
  if (!monocle::ComputeSaliency(grey.ptr<float>(), w, h, { 0, 0, w, h }, {},
        { l1.data(), l2.data(), th.data(), cs.data(), js.data() }))
    return out;
  const monocle::EdgeTracer tracer({ w, h, cs.data(), l1.data(), th.data(), js.data() });
  std::vector<double> seeds;
  for (int y = 20; y < h - 20; y += 40)
    for (int x = 20; x < w - 20; x += 40)
    {
      seeds.push_back(x);
      seeds.push_back(y);
    }
  for (const monocle::TracedEdge& e : tracer.TraceSeeds(seeds).Edges)
  {
    if (e.Points.size() < 20)
      continue;
    Chain c;
    c.Closed = e.Closed;
    for (const monocle::EdgePoint& p : e.Points)
    {
      c.XY.push_back(p.SubX);
      c.XY.push_back(p.SubY);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::string> Photos(int maxPhotos)
{
  std::vector<std::string> photos;
  const auto add = [&](const std::string& dir)
  {
    DIR* d = opendir(dir.c_str());
    if (!d)
      return;
    std::vector<std::string> names;
    while (dirent* entry = readdir(d))
    {
      const std::string name = entry->d_name;
      const bool image = name.size() > 4 &&
        (name.substr(name.size() - 4) == ".jpg" || name.substr(name.size() - 4) == ".png");
      // BSDS500: the photos, not their boundary or segment maps
      if (image && name.find("_segments") == std::string::npos &&
        name.find("_boundaries") == std::string::npos)
        names.push_back(dir + "/" + name);
    }
    closedir(d);
    std::sort(names.begin(), names.end());
    photos.insert(photos.end(), names.begin(), names.end());
  };
  add(MONOCLE_TEST_PHOTOS_DIR);
  const char* env = std::getenv("MONOCLE_SHARED_DATA_DIR");
  const std::string shared = env && *env ? env : MONOCLE_SHARED_DATA_DIR;
  add(shared + "/bsds500");
  if (maxPhotos > 0 && int(photos.size()) > maxPhotos)
    photos.resize(std::size_t(maxPhotos));
  return photos;
}

// Independent two-sided error of a fitted curve against its chain's polyline.
double TwoSided(const monocle::NurbsCurve& curve, const Chain& chain)
{
  const std::vector<double>& xy = chain.XY;
  const int n = int(xy.size() / 2);
  double worst = 0;
  for (int i = 0; i < n; ++i)
  {
    double d;
    curve.ClosestParameter(&xy[2 * std::size_t(i)], &d);
    worst = std::max(worst, d);
  }
  const int segments = chain.Closed ? n : n - 1;
  const auto toPolyline = [&](double x, double y)
  {
    double best = 1e300;
    for (int i = 0; i < segments; ++i)
    {
      const int j = (i + 1) % n;
      const double ax = xy[2 * i], ay = xy[2 * i + 1];
      const double dx = xy[2 * j] - ax, dy = xy[2 * j + 1] - ay;
      const double l2 = dx * dx + dy * dy;
      const double t = l2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, std::hypot(x - ax - t * dx, y - ay - t * dy));
    }
    return best;
  };
  const double a = curve.GetFirstParameter(), b = curve.GetLastParameter();
  const int spans = curve.GetNumberOfControlPoints() - curve.GetOrder() + 1;
  const int samples = std::max(64 * spans, 4 * n);
  for (int k = 0; k <= samples; ++k)
  {
    const auto p = curve.Point(a + (b - a) * k / samples);
    worst = std::max(worst, toPolyline(p[0], p[1]));
  }
  return worst;
}

#ifdef MONOCLE_HAVE_OPENCASCADE
// OpenCASCADE's control points for the chain at the tolerance (degree 2, C1; a closed chain is
// given with its first point again at the end), or −1 when it fails.
int OpenCascadeFit(const Chain& chain, double tolerance)
{
  const int n = int(chain.XY.size() / 2) + (chain.Closed ? 1 : 0);
  TColgp_Array1OfPnt2d points(1, n);
  for (int i = 0; i < n; ++i)
  {
    const int k = i % int(chain.XY.size() / 2);
    points.SetValue(
      i + 1, gp_Pnt2d(chain.XY[2 * std::size_t(k)], chain.XY[2 * std::size_t(k) + 1]));
  }
  try
  {
    Geom2dAPI_PointsToBSpline fit(points, 2, 2, GeomAbs_C1, tolerance);
    return fit.IsDone() ? fit.Curve()->NbPoles() : -1;
  }
  catch (const Standard_Failure&)
  {
    return -1;
  }
}
#endif

struct SetResult
{
  long Monocle = 0, OpenCascade = 0;
  int Curves = 0, Compared = 0, OpenCascadeFailed = 0, Outside = 0, Fallbacks = 0;
  double WorstTwoSided = 0;
  double MonocleSeconds = 0, OpenCascadeSeconds = 0;
  long Points = 0;
  // every chain, OpenCASCADE's failures too: the sum over chains of the fastest of `repeats`
  // fits (thread CPU), and of cv::approxPolyDP on the same chain (the reference, same run)
  double MinCpuSeconds = 0, ReferenceCpuSeconds = 0;
  long AllPoints = 0;
};

// Where --dump=FILE writes every fitted curve exactly (%a), to compare two builds' curves.
std::FILE* dumpFile = nullptr;

void Dump(const monocle::NurbsCurve& curve)
{
  if (!dumpFile)
    return;
  std::fprintf(dumpFile, "order %d\n", curve.GetOrder());
  for (const auto* v : { &curve.GetKnots(), &curve.GetControlPoints(), &curve.GetWeights() })
  {
    for (double x : *v)
      std::fprintf(dumpFile, " %a", x);
    std::fprintf(dumpFile, "\n");
  }
}

SetResult RunSet(const std::vector<Chain>& chains, double tolerance)
{
  SetResult r;
  monocle::NurbsFitParameters parameters;
  parameters.Tolerance = tolerance;
  for (const Chain& chain : chains)
  {
    const int n = int(chain.XY.size() / 2);
    const int repeats = 5;
    monocle::NurbsFitResult fit;
    const auto t0 = Clock::now();
    double fastest = 1e300;
    for (int k = 0; k < repeats; ++k)
    {
      const double c0 = ThreadSeconds();
      fit = monocle::FitNurbs(chain.XY.data(), n, chain.Closed, parameters);
      fastest = std::min(fastest, ThreadSeconds() - c0);
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count() / repeats;
    r.MinCpuSeconds += fastest;
    r.AllPoints += n;
    {
      std::vector<cv::Point2f> points, polygon;
      for (int i = 0; i < n; ++i)
        points.emplace_back(
          float(chain.XY[2 * std::size_t(i)]), float(chain.XY[2 * std::size_t(i) + 1]));
      double reference = 1e300;
      for (int k = 0; k < repeats; ++k)
      {
        const double c0 = ThreadSeconds();
        cv::approxPolyDP(points, polygon, tolerance, chain.Closed);
        benchmark::DoNotOptimize(polygon.data());
        reference = std::min(reference, ThreadSeconds() - c0);
      }
      r.ReferenceCpuSeconds += reference;
    }
    const double twoSided = TwoSided(fit.Curve, chain);
    Dump(fit.Curve);
    ++r.Curves;
    r.WorstTwoSided = std::max(r.WorstTwoSided, twoSided);
    r.Outside += twoSided > tolerance + 1e-9;
    r.Fallbacks += fit.Fallback;
    int occ = -1;
    double occSeconds = 0;
#ifdef MONOCLE_HAVE_OPENCASCADE
    const auto t1 = Clock::now();
    occ = OpenCascadeFit(chain, tolerance);
    occSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
#endif
    if (occ < 0)
    {
      r.OpenCascadeFailed += 1;
      continue; // compared only where both fitted
    }
    ++r.Compared;
    r.Monocle += fit.Curve.GetNumberOfControlPoints();
    r.OpenCascade += occ;
    r.MonocleSeconds += seconds;
    r.OpenCascadeSeconds += occSeconds;
    r.Points += n;
  }
#ifndef MONOCLE_HAVE_OPENCASCADE
  // without the reference the counts and times are Monocle's alone
  for (const Chain& chain : chains)
    r.Points += long(chain.XY.size() / 2);
#endif
  return r;
}

bool Compare(bool checkSpeed, int maxPhotos)
{
#ifdef MONOCLE_HAVE_OPENCASCADE
  const bool reference = true;
#else
  const bool reference = false;
  std::printf("OpenCASCADE was not found when this benchmark was built (Debian: "
              "libocct-modeling-algorithms-dev, libocct-foundation-dev, "
              "libocct-modeling-data-dev): no reference counts\n");
#endif
  struct Set
  {
    std::string Name;
    std::vector<Chain> Chains;
  };
  std::vector<Set> sets;
  sets.push_back({ "analytic chains (12)", AnalyticChains() });
  Set traced{ "traced photo edges", {} };
  int photos = 0;
  for (const std::string& photo : Photos(maxPhotos))
  {
    std::vector<Chain> chains = TracedChains(photo);
    traced.Chains.insert(traced.Chains.end(), chains.begin(), chains.end());
    ++photos;
  }
  traced.Name +=
    " (" + std::to_string(photos) + " photos, " + std::to_string(traced.Chains.size()) + " edges)";
  sets.push_back(std::move(traced));
  bool ok = true, fast = true;
  std::vector<std::string> speedLines;
  std::printf("%-44s %5s %9s %12s %7s %11s %8s %9s %11s %9s\n", "set", "tol", "Monocle",
    "OpenCASCADE", "ratio", "worst 2-sided", "outside", "fallbacks", "us/1000 pts", "x faster");
  for (const Set& set : sets)
    for (double tolerance : { 1.0, 0.5 })
    {
      const SetResult r = RunSet(set.Chains, tolerance);
      const double us = 1e6 * r.MonocleSeconds / std::max(1L, r.Points) * 1000;
      const double occUs = 1e6 * r.OpenCascadeSeconds / std::max(1L, r.Points) * 1000;
      std::printf("%-44s %5.2f %9ld %12ld %7.3f %11.3f px %8d %9d %11.1f %9.1f\n", set.Name.c_str(),
        tolerance, r.Monocle, r.OpenCascade,
        r.OpenCascade ? double(r.Monocle) / r.OpenCascade : 0.0, r.WorstTwoSided, r.Outside,
        r.Fallbacks, us, us > 0 ? occUs / us : 0.0);
      if (r.OpenCascadeFailed && reference)
        std::printf("  (%d chains OpenCASCADE did not fit are left out of both totals)\n",
          r.OpenCascadeFailed);
      if (r.Outside)
      {
        std::printf("  FAIL: %d curves beyond the tolerance both ways\n", r.Outside);
        ok = false;
      }
      if (reference && r.Monocle > r.OpenCascade)
      {
        std::printf("  FAIL: more control points than OpenCASCADE\n");
        ok = false;
      }
      if (set.Chains.empty())
        std::printf("  (no photos found)\n");
      const double cpuUs = 1e6 * r.MinCpuSeconds / double(std::max(1L, r.AllPoints)) * 1000;
      const double referenceUs =
        1e6 * r.ReferenceCpuSeconds / double(std::max(1L, r.AllPoints)) * 1000;
      char line[256];
      std::snprintf(line, sizeof(line), "%-44s %5.2f %12.1f %14.1f %9.1f %s", set.Name.c_str(),
        tolerance, cpuUs, referenceUs, referenceUs > 0 ? cpuUs / referenceUs : 0.0,
        cpuUs <= SpeedGoalMicroseconds ? "ok" : "SLOWER THAN THE GOAL");
      speedLines.push_back(line);
      fast = fast && !set.Chains.empty() && cpuUs <= SpeedGoalMicroseconds;
    }
  std::printf("\nspeed, thread CPU, the fastest of 5 fits per chain (goal ≤ %.0f us per 1000 "
              "points, asserted by --check-speed), beside cv::approxPolyDP on the same chains:\n",
    SpeedGoalMicroseconds);
  std::printf("%-44s %5s %12s %14s %9s\n", "set", "tol", "us/1000 pts", "approxPolyDP", "ratio");
  for (const std::string& line : speedLines)
    std::printf("%s\n", line.c_str());
  if (checkSpeed && !fast)
  {
    std::printf("  FAIL: slower than %.0f us per 1000 points\n", SpeedGoalMicroseconds);
    ok = false;
  }
  return ok;
}

// The Google Benchmark part: one 1000-point chain (an ellipse arc 1 px apart with ±0.2 px of
// jitter, the tracer's sub-pixel points being like it) at 0.5 px.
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

const std::vector<double>& Ellipse()
{
  static const std::vector<double> xy = EllipseChain();
  return xy;
}

double ApproxPolyDPMicroseconds()
{
  const std::vector<double>& xy = Ellipse();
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
  const auto mode = static_cast<monocle::NurbsFitMode>(state.range(0));
  const std::vector<double>& xy = Ellipse();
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
  const double us = 1e6 * seconds / double(state.iterations());
  state.counters["us"] = us;
  state.counters["x_approxPolyDP"] = us / ApproxPolyDPMicroseconds();
#ifdef MONOCLE_HAVE_OPENCASCADE
  Chain chain{ xy, false };
  const auto t0 = Clock::now();
  const int occ = OpenCascadeFit(chain, 0.5);
  const double occUs = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  state.counters["x_faster_than_OpenCASCADE"] = occUs / us;
  state.counters["OpenCASCADE_control_points"] = occ;
#endif
  state.counters["points"] = double(xy.size() / 2);
  state.counters["control_points"] = r.Curve.GetNumberOfControlPoints();
  state.counters["hausdorff_px"] = r.HausdorffError;
  state.SetLabel(mode == monocle::NurbsFitMode::Tolerance ? "tolerance mode" : "paper's count");
}
} // namespace

BENCHMARK(BM_FitNurbs)->ArgNames({ "mode" })->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv)
{
  bool check = false, checkSpeed = false, compare = true;
  int maxPhotos = 0;
  std::vector<char*> rest{ argv[0] };
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--check")
      check = true;
    else if (arg == "--check-speed")
      check = checkSpeed = true;
    else if (arg == "--no-compare")
      compare = false;
    else if (arg.rfind("--dump=", 0) == 0)
      dumpFile = std::fopen(arg.c_str() + 7, "w");
    else if (arg.rfind("--max-photos=", 0) == 0)
      maxPhotos = std::atoi(arg.c_str() + 13);
    else
      rest.push_back(argv[i]);
  }
  if (compare)
  {
    const bool ok = Compare(checkSpeed, maxPhotos);
    if (check)
    {
#ifdef MONOCLE_HAVE_OPENCASCADE
      return ok ? 0 : 1;
#else
      return ok ? 77 : 1;
#endif
    }
  }
  int count = int(rest.size());
  benchmark::Initialize(&count, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
