// SPDX-License-Identifier: BSD-3-Clause
// §2.1 benchmark: the saliency of a 1024×1024 photo (the bundled coffee photo resampled) at
// σ = 3, 5, 10, 20, with one and two threads, against the reference measured in the same
// process: one 1024² complex forward cv::dft (CV_32FC2). Counters:
//   xDFT        time of the stage / time of the reference DFT (goal ≤ 4 for the whole filter)
//   bytes/px    peak heap allocated by the stage per pixel beyond its input and output, on a
//               first (cold) run that also builds its workspace (FFT kernels, tile buffers)
//   ws bytes/px what the workspace keeps between runs (included in bytes/px)
//   tokens      edge tokens that voted
// Run: build/bin/MonocleBenchmarkSaliency [--benchmark_filter=...]
#include "AllocationCounter.h"
#include "Saliency.h"
#include "vtkMonocleSaliency.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int Size = 1024;
using Clock = std::chrono::steady_clock;

const cv::Mat& Photo()
{
  static const cv::Mat photo = []
  {
    cv::Mat bgr = cv::imread(MONOCLE_DATA_DIR "/coffee.png", cv::IMREAD_COLOR);
    if (bgr.empty())
    {
      std::cerr << "cannot read the bundled photo\n";
      std::exit(1);
    }
    cv::Mat grey, resized;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::resize(grey, resized, { Size, Size }, 0, 0, cv::INTER_CUBIC);
    resized.convertTo(resized, CV_32F, 1.0 / 255);
    return resized;
  }();
  return photo;
}

// Median time of one 1024² complex forward DFT with `threads` OpenCV threads, in seconds.
double ReferenceDFT(int threads)
{
  cv::setNumThreads(threads);
  cv::Mat planes[] = { Photo().clone(), cv::Mat::zeros(Size, Size, CV_32F) };
  cv::Mat complex, spectrum;
  cv::merge(planes, 2, complex);
  std::vector<double> times;
  for (int i = 0; i < 15; ++i)
  {
    const auto t0 = Clock::now();
    cv::dft(complex, spectrum, cv::DFT_COMPLEX_OUTPUT);
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return times[times.size() / 2];
}

double Reference(int threads)
{
  static double single = ReferenceDFT(1), dual = ReferenceDFT(2);
  return threads == 1 ? single : dual;
}

void BM_ReferenceDFT(benchmark::State& state)
{
  const int threads = static_cast<int>(state.range(0));
  cv::setNumThreads(threads);
  cv::Mat planes[] = { Photo().clone(), cv::Mat::zeros(Size, Size, CV_32F) };
  cv::Mat complex, spectrum;
  cv::merge(planes, 2, complex);
  for (auto _ : state)
  {
    cv::dft(complex, spectrum, cv::DFT_COMPLEX_OUTPUT);
    benchmark::DoNotOptimize(spectrum.data);
  }
  state.counters["ms"] = Reference(threads) * 1e3;
}

// Core: ComputeSaliency (token extraction, voting and the eigen pass).
void BM_CoreSaliency(benchmark::State& state)
{
  const double sigma = static_cast<double>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const auto method = static_cast<monocle::VotingMethod>(state.range(2));
  cv::setNumThreads(threads);
  monocle::SaliencyParameters p;
  p.Scale = sigma;
  p.NumberOfThreads = threads;
  p.Method = method;
  const std::size_t n = std::size_t(Size) * Size;
  std::vector<float> l1(n), l2(n), theta(n), cs(n), js(n);
  const monocle::SaliencyMaps maps{ l1.data(), l2.data(), theta.data(), cs.data(), js.data() };
  cv::Mat grey = Photo().clone();
  monocle::SaliencyStatistics stats;
  monocle::SaliencyWorkspace workspace;
  // cold run: the memory figure
  monocle::benchmarking::ResetPeak();
  monocle::ComputeSaliency(
    grey.ptr<float>(), Size, Size, { 0, 0, Size, Size }, p, maps, &stats, {}, &workspace);
  const std::size_t peak = monocle::benchmarking::PeakSinceReset();
  double seconds = 0;
  for (auto _ : state)
  {
    const auto t0 = Clock::now();
    monocle::ComputeSaliency(
      grey.ptr<float>(), Size, Size, { 0, 0, Size, Size }, p, maps, &stats, {}, &workspace);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const double perCall = seconds / state.iterations();
  state.counters["xDFT"] = perCall / Reference(threads);
  state.counters["ms"] = perCall * 1e3;
  state.counters["bytes/px"] = double(peak) / n;
  state.counters["ws bytes/px"] = double(workspace.GetBytes()) / n;
  state.counters["tokens"] = double(stats.Tokens);
  if (stats.Tiles > 0)
  {
    state.counters["tiles"] = double(stats.Tiles);
    state.counters["tile FFT"] = double(stats.TileFFTWidth); // × TileFFTHeight, printed below
    state.counters["tile FFT rows"] = double(stats.TileFFTHeight);
  }
  state.SetLabel(stats.MethodUsed == monocle::VotingMethod::Fourier
      ? std::string("Fourier ") + monocle::FourierInstructionSet()
      : std::string(monocle::VotingMethodName(stats.MethodUsed)));
}

// The VTK filter on an in-memory vtkImageData (uint8 grey photo), as a pipeline runs it.
void BM_vtkMonocleSaliency(benchmark::State& state)
{
  const double sigma = static_cast<double>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  cv::setNumThreads(threads);
  vtkNew<vtkImageData> image;
  image->SetExtent(0, Size - 1, 0, Size - 1, 0, 0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  const cv::Mat& photo = Photo();
  for (int y = 0; y < Size; ++y)
    for (int x = 0; x < Size; ++x)
      pixels[y * Size + x] = cv::saturate_cast<unsigned char>(255.f * photo.at<float>(y, x));
  vtkNew<vtkMonocleSaliency> filter;
  filter->SetInputData(image);
  filter->SetScale(sigma);
  filter->SetNumberOfThreads(threads);
  // cold run: the memory figure (the output's five float maps are subtracted below)
  monocle::benchmarking::ResetPeak();
  filter->Update();
  const std::size_t peak = monocle::benchmarking::PeakSinceReset();
  double seconds = 0;
  for (auto _ : state)
  {
    filter->Modified();
    // As a pipeline re-run: the output emptied every time (the filter then writes into its
    // previous arrays, which nothing else holds here).
    filter->GetOutput()->ReleaseData();
    const auto t0 = Clock::now();
    filter->Update();
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const double perCall = seconds / state.iterations();
  const double outputBytes = 5.0 * sizeof(float); // the five output maps
  state.counters["xDFT"] = perCall / Reference(threads);
  state.counters["ms"] = perCall * 1e3;
  state.counters["bytes/px"] = double(peak) / (double(Size) * Size) - outputBytes;
  state.SetLabel(filter->GetVotingMethodUsed() == vtkMonocleSaliency::FOURIER
      ? std::string("Fourier ") + monocle::FourierInstructionSet()
      : std::string("Direct"));
}

void SaliencyArguments(benchmark::internal::Benchmark* b)
{
  for (int threads : { 1, 2 })
    for (int sigma : { 3, 5, 10, 20 })
      for (int method : { 0, 1, 2 })
        b->Args({ sigma, threads, method });
}

void FilterArguments(benchmark::internal::Benchmark* b)
{
  for (int threads : { 1, 2 })
    for (int sigma : { 3, 5, 10, 20 })
      b->Args({ sigma, threads });
}
} // namespace

BENCHMARK(BM_ReferenceDFT)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CoreSaliency)
  ->ArgNames({ "sigma", "threads", "method" })
  ->Apply(SaliencyArguments)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_vtkMonocleSaliency)
  ->ArgNames({ "sigma", "threads" })
  ->Apply(FilterArguments)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

BENCHMARK_MAIN();
