// SPDX-License-Identifier: BSD-3-Clause
// vtkMonocleTraceWidget driven by a recorded event log (vtkInteractorEventRecorder), replayed
// offscreen: trace three edges of the coffee photo with three clicks, select the two sides
// (click, shift-click) and label them limb, label the rim cross-section, undo, redo, show the
// help. Asserts the curves, their labels, the events, the scene the widget saves and reloads,
// that the scene rebuilds the widget's curves bit for bit (one tracing and fitting path), and
// the rendered window against a baseline.
//
//   TestTraceWidget LOG -V BASELINE.png -T TMPDIR   replay LOG and check
//   TestTraceWidget LOG --change --expect-mismatch -V BASELINE.png -T TMPDIR
//                    the same events on the photo mirrored left to right: the widget answers
//                    every event, and the window must not match the baseline
//   TestTraceWidget --record LOG                    write LOG from the scripted session
#include "EdgeTracer.h"
#include "MonocleImageComparison.h"
#include "PaperSettings.h"
#include "Saliency.h"
#include "Scene.h"

#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSaliency.h"
#include "vtkMonocleSceneCurves.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleTraceRepresentation.h"
#include "vtkMonocleTraceWidget.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageFlip.h"
#include "vtkImageMapper3D.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
int Failures = 0;
#define CHECK(condition)                                                                           \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": failed: " #condition "\n";                    \
      ++Failures;                                                                                  \
    }                                                                                              \
  } while (false)

int Edits = 0, Changes = 0;
void Count(vtkObject*, unsigned long event, void*, void*)
{
  (event == vtkCommand::EndInteractionEvent ? Edits : Changes)++;
}

// display position of photo pixel (x, y down) — FramePhoto maps one pixel to one pixel
void Display(vtkRenderer* renderer, double x, double yDown, int height, int* X, int* Y)
{
  renderer->SetWorldPoint(x, (height - 1) - yDown, 0, 1);
  renderer->WorldToDisplay();
  double d[3];
  renderer->GetDisplayPoint(d);
  *X = int(std::lround(d[0]));
  *Y = int(std::lround(d[1]));
}

// a point of curve `index` of the widget's curves (its middle point)
void OnCurve(vtkMonocleTraceRepresentation* rep, int index, double* x, double* y)
{
  vtkNew<vtkPolyData> curves;
  rep->GetCurves(curves);
  vtkNew<vtkIdList> ids;
  curves->GetCellPoints(index, ids);
  double p[3];
  curves->GetPoint(ids->GetId(ids->GetNumberOfIds() / 2), p);
  *x = p[0];
  *y = p[1];
}

void Click(vtkRenderWindowInteractor* iren, int X, int Y, bool shift = false)
{
  iren->SetEventInformation(X, Y, 0, shift ? 1 : 0);
  iren->InvokeEvent(vtkCommand::MouseMoveEvent);
  iren->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  iren->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
}

void Key(vtkRenderWindowInteractor* iren, char code, const char* sym, bool control = false)
{
  const int* p = iren->GetEventPosition();
  iren->SetEventInformation(p[0], p[1], control ? 1 : 0, 0, code, 1, sym);
  iren->InvokeEvent(vtkCommand::KeyPressEvent);
  iren->InvokeEvent(vtkCommand::CharEvent);
  iren->InvokeEvent(vtkCommand::KeyReleaseEvent);
}

// One tracing and fitting path (§2.2–3): the scene file `scene` rebuilt as the reconstruction
// does (vtkMonocleSceneReader → vtkMonocleSaliency → vtkMonocleEdgeTracer → vtkMonocleSceneCurves
// → vtkMonocleNurbsFit, each configured from the scene) gives, bit for bit, the NURBS curves the
// widget draws and, for a preview from a curve's click, the edge the preview showed.
void CheckSceneRebuildsWidgetCurves(vtkMonocleTraceRepresentation* rep, const std::string& scene)
{
  vtkNew<vtkMonocleSceneReader> reader;
  reader->SetFileName(scene.c_str());
  vtkNew<vtkMonocleSaliency> saliency;
  saliency->SetInputConnection(reader->GetOutputPort(0));
  vtkNew<vtkMonocleEdgeTracer> tracer;
  tracer->SetInputConnection(saliency->GetOutputPort());
  tracer->SetSeedConnection(reader->GetOutputPort(1));
  vtkNew<vtkMonocleSceneCurves> curves;
  curves->SetInputConnection(0, tracer->GetOutputPort(0));
  curves->SetSeedConnection(reader->GetOutputPort(1));
  curves->SetDrawnCurvesConnection(reader->GetOutputPort(2));
  vtkNew<vtkMonocleNurbsFit> fit;
  fit->SetInputConnection(curves->GetOutputPort());
  CHECK(reader->ConfigureSaliency(saliency) && reader->ConfigureEdgeTracer(tracer) &&
    reader->ConfigureNurbsFit(fit));
  fit->Update();
  vtkPolyData* fitted = fit->GetOutput();
  vtkDataArray* ids = fitted->GetCellData()->GetArray("CurveId");
  vtkDataArray* offsets = fitted->GetCellData()->GetArray("ControlPointOffset");
  vtkDataArray* counts = fitted->GetCellData()->GetArray("NumberOfControlPoints");
  vtkDataArray* knotOffsets = fitted->GetCellData()->GetArray("KnotOffset");
  vtkDataArray* control = fitted->GetFieldData()->GetArray("ControlPoints");
  vtkDataArray* knots = fitted->GetFieldData()->GetArray("Knots");
  CHECK(ids && offsets && counts && knotOffsets && control && knots);
  CHECK(fitted->GetNumberOfCells() == rep->GetNumberOfCurves());
  if (!(ids && offsets && counts && knotOffsets && control && knots))
  {
    return;
  }
  // the widget's fits equal to the rebuilt ones, bit for bit
  const auto equalFits = [&]
  {
    int equal = 0;
    for (vtkIdType c = 0; c < fitted->GetNumberOfCells(); ++c)
    {
      vtkNew<vtkPoints> points;
      vtkNew<vtkDoubleArray> widgetKnots;
      rep->GetCurveNurbs(int(ids->GetTuple1(c)), points, widgetKnots, nullptr);
      const vtkIdType n = vtkIdType(counts->GetTuple1(c)), first = vtkIdType(offsets->GetTuple1(c));
      bool same = points->GetNumberOfPoints() == n && n > 0;
      for (vtkIdType k = 0; same && k < n; ++k)
      {
        double p[3], q[3];
        points->GetPoint(k, p);
        control->GetTuple(first + k, q);
        same = std::memcmp(p, q, sizeof p) == 0; // not within a tolerance
      }
      const vtkIdType knot0 = vtkIdType(knotOffsets->GetTuple1(c));
      for (vtkIdType k = 0; same && k < widgetKnots->GetNumberOfTuples(); ++k)
      {
        same = widgetKnots->GetValue(k) == knots->GetTuple1(knot0 + k);
      }
      equal += same ? 1 : 0;
    }
    return equal;
  };
  const int compared = equalFits();
  std::cout << compared << " curve(s) rebuilt from the scene equal the widget's fits\n";
  CHECK(compared == 3);
  // and the comparison can fail: a tolerance the saved scene does not have gives other curves
  const double tolerance = rep->GetNurbsFit()->GetTolerance();
  rep->GetNurbsFit()->SetTolerance(4 * tolerance);
  const int withOtherTolerance = equalFits();
  std::cout << withOtherTolerance << " equal with 4 times the tolerance\n";
  CHECK(withOtherTolerance < compared);
  rep->GetNurbsFit()->SetTolerance(tolerance);
  CHECK(equalFits() == compared);

  // the preview from the first curve's click (the reader's first seed, world frame) is the edge
  // the scene's first curve traces
  double click[3] = { 0, 0, 0 };
  CHECK(vtkPolyData::SafeDownCast(reader->GetOutputDataObject(1))->GetNumberOfPoints() > 0);
  if (vtkPolyData::SafeDownCast(reader->GetOutputDataObject(1))->GetNumberOfPoints() > 0)
  {
    vtkPolyData::SafeDownCast(reader->GetOutputDataObject(1))->GetPoint(0, click);
  }
  CHECK(rep->Preview(click[0], click[1]) == 1);
  vtkPolyData* preview = rep->GetPreviewPolyData();
  vtkPolyData* traced = curves->GetOutput();
  vtkNew<vtkIdList> line;
  traced->GetCellPoints(0, line);
  bool same = preview->GetNumberOfPoints() == line->GetNumberOfIds() && line->GetNumberOfIds() > 0;
  for (vtkIdType k = 0; same && k < line->GetNumberOfIds(); ++k)
  {
    double p[3], q[3];
    preview->GetPoint(k, p);
    traced->GetPoint(line->GetId(k), q);
    same = p[0] == q[0] && p[1] == q[1]; // bit for bit
  }
  std::cout << "preview: " << preview->GetNumberOfPoints()
            << " points, scene's curve 0: " << line->GetNumberOfIds() << "\n";
  CHECK(same);
  rep->ClearPreview();
}
} // namespace

// The session the log holds, performed once by hand (--record): the cup's sides and rim clicked,
// the sides labelled limbs, the rim a cross-section, an undo, a redo and the help.
void RecordClicks(vtkRenderWindowInteractor* iren, vtkRenderer* renderer,
  vtkMonocleTraceRepresentation* rep, int height)
{
  int X, Y;
  // the cup's left side, its right side, its rim (photo pixels, y down)
  const double clicks[3][2] = { { 183, 150 }, { 400, 150 }, { 291, 14 } };
  for (const auto& c : clicks)
  {
    Display(renderer, c[0], c[1], height, &X, &Y);
    Click(iren, X, Y);
  }
  double x, y;
  OnCurve(rep, 0, &x, &y);
  Click(iren, int(std::lround(x)), int(std::lround(y)));
  OnCurve(rep, 1, &x, &y);
  Click(iren, int(std::lround(x)), int(std::lround(y)), true);
  Key(iren, 'l', "l");
  OnCurve(rep, 2, &x, &y);
  Click(iren, int(std::lround(x)), int(std::lround(y)));
  Key(iren, 'c', "c");
  Key(iren, 'z', "z");
  Key(iren, 25, "y", true); // Ctrl+Y
  Key(iren, 'h', "h");
}

// What the replayed session made: three labelled curves of whole edges, seven edits, a scene that
// saves, reloads and rebuilds them; a far click refused; a drawn curve added and undone.
void CheckSession(vtkMonocleTraceRepresentation* rep, vtkMonocleTraceWidget* widget,
  vtkRenderWindowInteractor* iren, vtkImageData* saliency, const std::string& scene)
{
  // three clicks, three curves; labels as keyed after the undo and redo
  CHECK(rep->GetNumberOfCurves() == 3);
  vtkNew<vtkPolyData> curves;
  rep->GetCurves(curves);
  CHECK(curves->GetNumberOfCells() == 3);
  vtkDataArray* labels = curves->GetCellData()->GetArray("Label");
  vtkDataArray* ids = curves->GetCellData()->GetArray("CurveId");
  vtkDataArray* parts = curves->GetCellData()->GetArray("PartId");
  CHECK(labels && ids && parts && curves->GetCellData()->GetArray("Partner"));
  if (labels && ids && parts)
  {
    const int expected[3] = { 1, 1, 2 }; // limb, limb, cross-section
    for (int k = 0; k < 3; ++k)
    {
      CHECK(int(labels->GetComponent(k, 0)) == expected[k]);
      CHECK(int(ids->GetComponent(k, 0)) == k);
      CHECK(int(parts->GetComponent(k, 0)) == 0);
    }
  }
  for (vtkIdType k = 0; k < curves->GetNumberOfCells(); ++k)
  {
    CHECK(curves->GetCell(k)->GetNumberOfPoints() >= 20); // whole traced edges, not fragments
  }
  CHECK(curves->GetFieldData()->GetAbstractArray("SceneJSON") != nullptr);
  // 3 adds + 2 labels + undo + redo; every move, click and key changed something
  std::cout << "edits " << Edits << ", changes " << Changes << "\n";
  CHECK(Edits == 7);
  CHECK(Changes >= 14);
  CHECK(rep->GetHelpVisibility() == 1);
  CHECK(rep->CanUndo() == 1 && rep->CanRedo() == 0);
  // the scene saves, and reloads into a new representation as the same curves
  CHECK(rep->SaveScene(scene.c_str()) == 1);
  vtkNew<vtkMonocleTraceRepresentation> reloaded;
  reloaded->SetSaliency(saliency);
  CHECK(reloaded->LoadScene(scene.c_str()) == 1);
  CHECK(reloaded->GetSceneJSON() == rep->GetSceneJSON());
  vtkNew<vtkPolyData> again;
  reloaded->GetCurves(again);
  CHECK(again->GetNumberOfPoints() == curves->GetNumberOfPoints());
  // a click far from any edge adds nothing and says why
  rep->Preview(5, 395);
  CHECK(rep->AcceptPreview() == 0);
  CHECK(std::string(rep->GetStatusText()).find("No edge") != std::string::npos);
  CHECK(rep->GetNumberOfCurves() == 3);
  // drawing a curve through the widget: w, three clicks, Return; then undone
  CHECK(widget->ProcessKey("w") == 1 && rep->GetDrawing() == 1);
  for (const auto& p : { std::array<int, 2>{ 40, 40 }, { 80, 60 }, { 120, 45 } })
  {
    Click(iren, p[0], p[1]);
  }
  CHECK(rep->GetNumberOfDrawnPoints() == 3);
  CHECK(widget->ProcessKey("Return") == 1 && rep->GetDrawing() == 0);
  CHECK(rep->GetNumberOfCurves() == 4);
  CHECK(widget->ProcessKey("z") == 1 && rep->GetNumberOfCurves() == 3);
  CheckSceneRebuildsWidgetCurves(rep, scene);
}

// The paper's settings recorded in the widget's scene, so that it rebuilds what the widget showed.
void RecordPaperSettings(
  vtkMonocleTraceRepresentation* rep, const monocle::SaliencyParameters& paper)
{
  monocle::Scene settings = monocle::ParseScene(rep->GetSceneJSON());
  settings.Saliency.LowThreshold = paper.LowThreshold;
  settings.Saliency.HighThreshold = paper.HighThreshold;
  settings.Saliency.DerivativeScale = paper.DerivativeScale;
  settings.Saliency.TokenTangentWeight = paper.TokenTangentWeight;
  settings.Tracing.BridgeLength = monocle::PaperEdgeTracerParameters().BridgeLength;
  CHECK(rep->SetSceneJSON(monocle::WriteScene(settings)) == 1);
}

int main(int argc, char* argv[])
{
  const bool record = argc > 2 && std::strcmp(argv[1], "--record") == 0;
  const char* log = record ? argv[2] : (argc > 1 ? argv[1] : nullptr);
  if (!log)
  {
    std::cerr << "usage: TestTraceWidget LOG -V BASELINE -T TMP | --record LOG\n";
    return 2;
  }
  const bool change = monocle::testing::HasFlag(argc, argv, "--change");
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(MONOCLE_DATA_DIR "/coffee.png");
  vtkNew<vtkImageFlip> mirrored; // --change: the photo mirrored left to right (the same extent)
  mirrored->SetInputConnection(reader->GetOutputPort());
  mirrored->SetFilteredAxis(0);
  mirrored->PreserveImageExtentOn();
  vtkAlgorithmOutput* photo = change ? mirrored->GetOutputPort() : reader->GetOutputPort();
  // The recorded clicks were made for the paper's §2.1–2.3 settings (Sobel tokens at 0.25/0.6, the
  // voted tangents, every junction stops a curve; with the defaults, the photo settings, the
  // cup's rim outline is one curve); the scene records them (below), so that it rebuilds what the
  // widget showed.
  const monocle::SaliencyParameters paper = monocle::PaperSaliencyParameters();
  vtkNew<vtkMonocleSaliency> saliency;
  saliency->SetInputConnection(photo);
  monocle::testing::UsePaperSettings(saliency);
  saliency->Update();
  const int width = 600, height = 400;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  monocle::testing::FramePhoto(window, renderer, width, height);
  vtkNew<vtkImageActor> image;
  image->GetMapper()->SetInputConnection(photo);
  renderer->AddActor(image);
  vtkNew<vtkRenderWindowInteractor> iren;
  iren->SetRenderWindow(window);
  iren->Initialize();

  vtkNew<vtkMonocleTraceRepresentation> rep;
  rep->SetSaliency(saliency->GetOutput());
  const std::string scene = std::string(TEMPORARY_DIR) + "/TraceWidget.monocle.json";
  CHECK(rep->NewScene(MONOCLE_DATA_DIR "/coffee.png", scene.c_str()) == 1);
  RecordPaperSettings(rep, paper);
  vtkNew<vtkMonocleTraceWidget> widget;
  widget->SetInteractor(iren);
  widget->SetDefaultRenderer(renderer);
  widget->SetRepresentation(rep);
  widget->On();
  vtkNew<vtkCallbackCommand> count;
  count->SetCallback(Count);
  widget->AddObserver(vtkCommand::InteractionEvent, count);
  widget->AddObserver(vtkCommand::EndInteractionEvent, count);
  window->Render();

  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(iren);
  recorder->SetFileName(log);
  if (record)
  {
    recorder->On();
    recorder->Record();
    RecordClicks(iren, renderer, rep, height);
    recorder->Stop();
    recorder->Off();
    std::cout << "recorded " << log << "\n";
    return Failures ? 1 : 0;
  }

  recorder->Play();
  std::cout << "status: " << rep->GetStatusText() << "\n";
  if (change)
  {
    // the same events reached the widget; what they made on the mirrored photo differs
    std::cout << "changed scene: " << rep->GetNumberOfCurves() << " curves, edits " << Edits
              << ", changes " << Changes << "\n";
    CHECK(Changes >= 14);
    CHECK(rep->GetHelpVisibility() == 1);
    rep->SetHelpVisibility(0);
    rep->ClearPreview();
    rep->SetStatusText("3 curves: limb, limb, cross-section");
    return Failures ? 1 : monocle::testing::CompareWithBaseline(window, argc - 1, argv + 1);
  }
  CheckSession(rep, widget, iren, saliency->GetOutput(), scene);
  rep->SelectCurve(2);
  rep->ClearPreview();
  rep->SetStatusText("3 curves: limb, limb, cross-section");
  rep->SetHelpVisibility(0); // the baseline shows the curves, not the help over them
  if (Failures)
  {
    std::cerr << Failures << " check(s) failed\n";
    return 1;
  }
  return monocle::testing::CompareWithBaseline(window, argc - 1, argv + 1);
}
