// SPDX-License-Identifier: BSD-3-Clause
// One hover update of vtkMonocleTraceWidget on a 1 MP photo (1224 × 816, the coffee photo
// enlarged): snap + trace the edge under the cursor (§2.2–2.3), rebuild the preview and render
// the window — goal ≤ 16 ms (a 60 Hz frame). Measured beside its two parts in the same process:
// the render alone (the reference: what any VTK image viewer pays per frame) and the snap +
// trace alone. The window shows 40 accepted curves, as a session well under way.
//
//   MonocleBenchmarkHover [benchmark options]     (needs an X server: xvfb-run)
#include "vtkMonocleSaliency.h"
#include "vtkMonocleTraceRepresentation.h"
#include "vtkMonocleTraceWidget.h"

#include "vtkCamera.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkImageResize.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <vector>

namespace
{
struct Session
{
  vtkNew<vtkPNGReader> Reader;
  vtkNew<vtkImageResize> Resize;
  vtkNew<vtkMonocleSaliency> Saliency;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkImageActor> Photo;
  vtkNew<vtkMonocleTraceRepresentation> Trace;
  vtkNew<vtkMonocleTraceWidget> Widget;
  std::vector<std::array<double, 2>> Cursor; // world positions visited by the mouse

  Session()
  {
    this->Reader->SetFileName(MONOCLE_DATA_DIR "/coffee.png");
    this->Resize->SetInputConnection(this->Reader->GetOutputPort());
    this->Resize->SetOutputDimensions(1224, 816, 1);
    this->Saliency->SetInputConnection(this->Resize->GetOutputPort());
    this->Saliency->Update();
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(1224, 816);
    this->Window->AddRenderer(this->Renderer);
    this->Photo->GetMapper()->SetInputConnection(this->Resize->GetOutputPort());
    this->Renderer->AddActor(this->Photo);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(611.5, 407.5, 0);
    camera->SetPosition(611.5, 407.5, 1000);
    camera->SetParallelScale(408);
    this->Interactor->SetRenderWindow(this->Window);
    this->Interactor->Initialize();
    this->Trace->SetSaliency(this->Saliency->GetOutput());
    this->Trace->SetSceneJSON(R"({"format": "monocle-scene", "version": 1,
      "photo": {"path": "photo.png", "width": 1224, "height": 816}, "curves": []})");
    this->Widget->SetInteractor(this->Interactor);
    this->Widget->SetDefaultRenderer(this->Renderer);
    this->Widget->SetRepresentation(this->Trace);
    this->Widget->On();
    // the cursor's positions: grid points (17 × 23 px) where a click gives an edge — the costly
    // case, an edge traced to its junctions on every move; the first 40 edges are accepted
    for (int y = 20; y < 800; y += 23)
    {
      for (int x = 20; x < 1210; x += 17)
      {
        if (this->Trace->Preview(x, y))
        {
          this->Cursor.push_back({ double(x), double(y) });
          if (this->Trace->GetNumberOfCurves() < 40)
          {
            this->Trace->AcceptPreview();
          }
        }
      }
    }
    this->Trace->ClearSelection();
    this->Window->Render();
  }
};

Session& TheSession()
{
  static Session session;
  return session;
}

void BM_RenderOnly(benchmark::State& state)
{
  Session& s = TheSession();
  for (auto _ : state)
  {
    s.Renderer->GetActiveCamera()->Modified(); // a new frame, as after a pan
    s.Window->Render();
  }
  state.counters["curves"] = s.Trace->GetNumberOfCurves();
}
BENCHMARK(BM_RenderOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SnapAndTrace(benchmark::State& state)
{
  Session& s = TheSession();
  std::size_t k = 0, traced = 0;
  for (auto _ : state)
  {
    const auto& c = s.Cursor[k++ % s.Cursor.size()];
    traced += std::size_t(s.Trace->Preview(c[0], c[1]));
  }
  state.counters["traced"] = benchmark::Counter(double(traced) / double(k));
  state.counters["positions"] = double(s.Cursor.size());
}
BENCHMARK(BM_SnapAndTrace)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_HoverUpdate(benchmark::State& state)
{
  Session& s = TheSession();
  std::size_t k = 0;
  for (auto _ : state)
  {
    const auto& c = s.Cursor[k++ % s.Cursor.size()];
    s.Trace->Preview(c[0], c[1]);
    s.Window->Render();
  }
  // the ratio to the reference, measured here too: hover updates per plain frame, and the goal
  const auto time = [&](bool hover)
  {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 30; ++i)
    {
      const auto& c = s.Cursor[std::size_t(i) % s.Cursor.size()];
      if (hover)
      {
        s.Trace->Preview(c[0], c[1]);
      }
      else
      {
        s.Renderer->GetActiveCamera()->Modified();
      }
      s.Window->Render();
    }
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
             .count() /
      30;
  };
  const double render = time(false), hover = time(true);
  state.counters["hover_ms"] = hover;
  state.counters["ratio_to_render"] = hover / render;
  state.counters["ratio_to_16ms"] = hover / 16.0;
}
BENCHMARK(BM_HoverUpdate)->Unit(benchmark::kMillisecond)->UseRealTime();
} // namespace

BENCHMARK_MAIN();
