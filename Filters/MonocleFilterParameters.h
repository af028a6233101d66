// SPDX-License-Identifier: BSD-3-Clause
// The one copy of the filters' saliency (§2.1), tracing (§2.2–2.3) and fitting (§3) properties
// into the Core parameter structs and to and from the scene file's groups:
//  - VTK -> Core: vtkMonocleEdgeTracer and vtkMonocleNurbsFit call it in RequestData, and
//    vtkMonocleTraceRepresentation calls it for its live preview and its curves: the preview is
//    traced and fitted with exactly the parameters the reconstruction of the saved scene uses;
//  - scene -> VTK: vtkMonocleSceneReader's Configure* and the widget's loaded scenes;
//  - VTK -> scene: the widget's saved scenes.
// (Private to the build: the structs are Core's, which consumers of Monocle::Filters never see.)
#ifndef MonocleFilterParameters_h
#define MonocleFilterParameters_h

#include "MonocleFiltersModule.h" // for export macro

#include "EdgeTracer.h"
#include "NurbsCurve.h"

class vtkMonocleEdgeTracer;
class vtkMonocleNurbsFit;
class vtkMonocleSaliency;

namespace monocle
{
struct SceneSaliency;
struct SceneTracing;
struct SceneFitting;

/// Every property of `tracer` that EdgeTracerParameters holds, by the same name.
MONOCLEFILTERS_EXPORT EdgeTracerParameters TracingParameters(vtkMonocleEdgeTracer* tracer);

/// Order, Tolerance, FitMode (Mode) and Parameterization of `fit`.
MONOCLEFILTERS_EXPORT NurbsFitParameters FittingParameters(vtkMonocleNurbsFit* fit);

/// The scene's `saliency`, `tracing` and `fitting` groups (docs/scene-format.md) onto a filter:
/// each key the scene sets; a key it leaves out keeps the filter's value or, with
/// `unsetToDefaults`, is set back to the filter's default (the widget: a loaded scene replaces
/// its settings). A null filter is ignored.
MONOCLEFILTERS_EXPORT void ApplyScene(
  const SceneSaliency& scene, vtkMonocleSaliency* saliency, bool unsetToDefaults = false);
MONOCLEFILTERS_EXPORT void ApplyScene(
  const SceneTracing& scene, vtkMonocleEdgeTracer* tracer, bool unsetToDefaults = false);
MONOCLEFILTERS_EXPORT void ApplyScene(
  const SceneFitting& scene, vtkMonocleNurbsFit* fit, bool unsetToDefaults = false);

/// The reverse: each property that differs from the filter's default is written to the group,
/// each at its default is left out (a key already holding the same value is kept).
MONOCLEFILTERS_EXPORT void RecordScene(vtkMonocleEdgeTracer* tracer, SceneTracing& scene);
MONOCLEFILTERS_EXPORT void RecordScene(vtkMonocleNurbsFit* fit, SceneFitting& scene);
} // namespace monocle

#endif
