// SPDX-License-Identifier: BSD-3-Clause
// One hover update of the whole Modeler window (issue 21): the window of monocle-modeler on the
// bundled coffee scene (1200 × 500, the photo view and the textured cup model side by side, an
// X window under Xvfb — or offscreen with --offscreen), a pointer move into the photo view → the
// widget's snap + trace (§2.2–2.3) → the frame → one pixel read back from the window (the frame
// finished: what a person sees). Goal ≤ 16 ms (a 60 Hz frame), both views included: the window
// draws the model view only when something in it changed, so a hover draws the photo view alone.
// The references, measured in the same run: the same move with both views drawn (the model's
// camera touched each time, what every hover cost before: the whole window re-rendered), and
// with the photo view drawn alone but the whole window copied to the display (VTK 9.1's frame,
// before ModelerWindowFrame.h copied only the photo view's rectangle).
//
//   MonocleBenchmarkWindowHover [--offscreen] [benchmark options]   (needs an X server)
#include "ModelerWindow.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkUnsignedCharArray.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <time.h>
#include <vector>

namespace
{
bool Offscreen = false;

struct Session
{
  ModelerWindow* Window = nullptr;
  vtkRenderWindowInteractor* Interactor = nullptr;
  vtkRenderer* ModelView = nullptr;
  std::vector<std::array<int, 2>> Cursor; // display positions in the photo view
  std::size_t Next = 0;

  Session()
  {
    // a copy of the scene: the window writes an autosave beside the scene it edits
    namespace fs = std::filesystem;
    const fs::path folder = fs::temp_directory_path() / "monocle-window-hover";
    fs::remove_all(folder);
    fs::create_directories(folder);
    for (const char* f : { "coffee.png", "coffee.monocle.json" })
    {
      fs::copy_file(fs::path(MONOCLE_DATA_DIR) / f, folder / f);
    }
    ModelerWindowOptions options;
    options.Input = (folder / "coffee.monocle.json").string();
    options.Offscreen = Offscreen;
    std::string error;
    this->Window = OpenModelerWindow(options, &error);
    if (!this->Window)
    {
      std::cerr << "cannot open the window: " << error << "\n";
      std::exit(1);
    }
    this->Interactor = GetModelerWindowInteractor(this->Window);
    vtkRendererCollection* renderers = this->Interactor->GetRenderWindow()->GetRenderers();
    this->ModelView = vtkRenderer::SafeDownCast(renderers->GetItemAsObject(1));
    // a grid over the photo view (the photo is 600 × 400 in the 600 × 500 view): edges and
    // plain wood alike, as a pointer crosses the photo
    for (int y = 60; y < 440; y += 23)
    {
      for (int x = 10; x < 590; x += 17)
      {
        this->Cursor.push_back({ x, y });
      }
    }
  }

  ~Session() { CloseModelerWindow(this->Window); }

  /// One pointer move and the frame finished (one pixel read back where it moved).
  void Move()
  {
    const auto& c = this->Cursor[this->Next++ % this->Cursor.size()];
    this->Interactor->SetEventInformation(c[0], c[1], 0, 0, 0, 0, nullptr);
    this->Interactor->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
    vtkNew<vtkUnsignedCharArray> pixel;
    this->Interactor->GetRenderWindow()->GetPixelData(c[0], c[1], c[0], c[1], 1, pixel);
    benchmark::DoNotOptimize(pixel->GetValue(0));
  }
};

Session& TheSession()
{
  static Session session;
  return session;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// CPU time of the whole process (every thread: Mesa's rasterizer threads too), ms.
double ProcessCpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

struct Timing
{
  double Wall = 0; // ms per move, the median of the runs
  double Cpu = 0;  // the process's CPU ms per move (all threads), the median of the runs
};

/// `n` moves each, the median of `runs`: with both views drawn or not, the window copied to the
/// display in part or whole.
Timing Time(Session& s, bool both, bool inPart = true, int n = 20, int runs = 5)
{
  std::vector<double> wall, cpu;
  SetModelerWindowCopyInPart(s.Window, inPart);
  s.Move(); // the first frame after a switch copies the whole window
  for (int r = 0; r < runs; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = ProcessCpuMs();
    for (int i = 0; i < n; ++i)
    {
      if (both)
      {
        s.ModelView->GetActiveCamera()->Modified();
      }
      s.Move();
    }
    cpu.push_back((ProcessCpuMs() - cpuStart) / n);
    wall.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      n);
  }
  SetModelerWindowCopyInPart(s.Window, true);
  return { Median(wall), Median(cpu) };
}

void BM_WindowHover(benchmark::State& state)
{
  Session& s = TheSession();
  s.Move(); // the frame after the last run's reference (which turned the model's camera)
  const int before = GetModelerWindowModelFrames(s.Window);
  const int partialBefore = GetModelerWindowPartialFrames(s.Window);
  const int copiesBefore = GetModelerWindowPhotoCopies(s.Window);
  std::size_t moves = 0;
  for (auto _ : state)
  {
    s.Move();
    ++moves;
  }
  const int modelFrames = GetModelerWindowModelFrames(s.Window) - before;
  const int partialFrames = GetModelerWindowPartialFrames(s.Window) - partialBefore;
  const int photoCopies = GetModelerWindowPhotoCopies(s.Window) - copiesBefore;
  const Timing hover = Time(s, false), whole = Time(s, false, false), both = Time(s, true);
  state.counters["model_frames_per_move"] = double(modelFrames) / double(moves);
  state.counters["partial_frames_per_move"] = double(partialFrames) / double(moves);
  state.counters["photo_copies_per_move"] = double(photoCopies) / double(moves);
  state.counters["ratio_to_whole_copy"] = hover.Wall / whole.Wall;
  state.counters["ratio_to_both_views"] = hover.Wall / both.Wall;
  state.counters["ratio_to_16ms"] = hover.Wall / 16.0;
  // the work itself, less sensitive than wall time to the other processes on the machine
  state.counters["process_cpu_ms"] = hover.Cpu;
  state.counters["process_cpu_ms_whole_copy"] = whole.Cpu;
  state.counters["process_cpu_ms_both_views"] = both.Cpu;
}
BENCHMARK(BM_WindowHover)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WindowHoverWholeCopy(benchmark::State& state)
{
  Session& s = TheSession();
  SetModelerWindowCopyInPart(s.Window, false); // the photo view drawn, the whole window copied
  for (auto _ : state)
  {
    s.Move();
  }
  SetModelerWindowCopyInPart(s.Window, true);
}
BENCHMARK(BM_WindowHoverWholeCopy)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WindowHoverBothViews(benchmark::State& state)
{
  Session& s = TheSession();
  for (auto _ : state)
  {
    s.ModelView->GetActiveCamera()->Modified(); // the model view drawn too
    s.Move();
  }
}
BENCHMARK(BM_WindowHoverBothViews)->Unit(benchmark::kMillisecond)->UseRealTime();
} // namespace

int main(int argc, char** argv)
{
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--offscreen") == 0)
    {
      Offscreen = true;
    }
    else
    {
      args.push_back(argv[i]);
    }
  }
  int count = int(args.size());
  benchmark::Initialize(&count, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
