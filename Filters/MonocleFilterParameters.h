// SPDX-License-Identifier: BSD-3-Clause
// The one copy of the filters' tracing (§2.2–2.3) and fitting (§3) properties into the Core
// parameter structs. vtkMonocleEdgeTracer and vtkMonocleNurbsFit call it in RequestData, and
// vtkMonocleTraceRepresentation calls it for its live preview and its curves: the preview is
// traced and fitted with exactly the parameters the reconstruction of the saved scene uses.
// (Private to the build: the structs are Core's, which consumers of Monocle::Filters never see.)
#ifndef MonocleFilterParameters_h
#define MonocleFilterParameters_h

#include "MonocleFiltersModule.h" // for export macro

#include "EdgeTracer.h"
#include "NurbsCurve.h"

class vtkMonocleEdgeTracer;
class vtkMonocleNurbsFit;

namespace monocle
{
/// Every property of `tracer` that EdgeTracerParameters holds, by the same name.
MONOCLEFILTERS_EXPORT EdgeTracerParameters TracingParameters(vtkMonocleEdgeTracer* tracer);

/// Order, Tolerance, FitMode (Mode) and Parameterization of `fit`.
MONOCLEFILTERS_EXPORT NurbsFitParameters FittingParameters(vtkMonocleNurbsFit* fit);
} // namespace monocle

#endif
