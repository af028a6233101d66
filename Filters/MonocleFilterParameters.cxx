// SPDX-License-Identifier: BSD-3-Clause
#include "MonocleFilterParameters.h"

#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSaliency.h"

#include "Scene.h"

#include "vtkNew.h"

#include <optional>

// Each group's fields, written once: (scene field, VTK property). The scene's field names are the
// properties' names except the fitting's `mode`, the filter's FitMode.
#define MONOCLE_SALIENCY_FIELDS(X)                                                                 \
  X(Scale, Scale)                                                                                  \
  X(LowThreshold, LowThreshold)                                                                    \
  X(HighThreshold, HighThreshold)                                                                  \
  X(ContrastReference, ContrastReference)                                                          \
  X(DerivativeScale, DerivativeScale)                                                              \
  X(TokenTangentWeight, TokenTangentWeight)                                                        \
  X(AngularExponent, AngularExponent)
#define MONOCLE_TRACING_FIELDS(X)                                                                  \
  X(SearchRadius, SearchRadius)                                                                    \
  X(MinimumSaliency, MinimumSaliency)                                                              \
  X(JunctionThreshold, JunctionThreshold)                                                          \
  X(JunctionMinimumLambda2, JunctionMinimumLambda2)                                                \
  X(JunctionRadius, JunctionRadius)                                                                \
  X(MaximumLength, MaximumLength)                                                                  \
  X(BridgeLength, BridgeLength)                                                                    \
  X(BridgeAngle, BridgeAngle)                                                                      \
  X(MinimumEdgeLength, MinimumEdgeLength)                                                          \
  X(FollowCorners, FollowCorners)                                                                  \
  X(EndsAtClicks, EndsAtClicks)
#define MONOCLE_FITTING_FIELDS(X)                                                                  \
  X(Order, Order)                                                                                  \
  X(Tolerance, Tolerance)                                                                          \
  X(Mode, FitMode)                                                                                 \
  X(Parameterization, Parameterization)

// scene -> filter: the scene's value, else (with defaults) the default filter's
#define MONOCLE_APPLY_FIELD(field, property)                                                       \
  if (scene.field)                                                                                 \
  {                                                                                                \
    filter->Set##property(*scene.field);                                                           \
  }                                                                                                \
  else if (defaults)                                                                               \
  {                                                                                                \
    filter->Set##property(defaults->Get##property());                                              \
  }
// filter -> scene: left out at the default
#define MONOCLE_RECORD_FIELD(field, property)                                                      \
  Record(scene.field, filter->Get##property(), defaults->Get##property());

namespace
{
template <typename T>
void Record(std::optional<T>& field, T value, T defaultValue)
{
  if (field && *field == value)
  {
    return;
  }
  if (value == defaultValue)
  {
    field.reset();
  }
  else
  {
    field = value;
  }
}

template <class Filter>
vtkSmartPointer<Filter> DefaultsIf(bool wanted)
{
  return wanted ? vtkSmartPointer<Filter>::New() : nullptr;
}
} // namespace

namespace monocle
{
EdgeTracerParameters TracingParameters(vtkMonocleEdgeTracer* tracer)
{
  EdgeTracerParameters p;
  p.SearchRadius = tracer->GetSearchRadius();
  p.MinimumSaliency = tracer->GetMinimumSaliency();
  p.JunctionThreshold = tracer->GetJunctionThreshold();
  p.JunctionMinimumLambda2 = tracer->GetJunctionMinimumLambda2();
  p.JunctionRadius = tracer->GetJunctionRadius();
  p.MaximumLength = tracer->GetMaximumLength();
  p.BridgeLength = tracer->GetBridgeLength();
  p.BridgeAngle = tracer->GetBridgeAngle();
  p.MinimumEdgeLength = tracer->GetMinimumEdgeLength();
  p.FollowCorners = tracer->GetFollowCorners();
  p.EndsAtClicks = tracer->GetEndsAtClicks();
  return p;
}

NurbsFitParameters FittingParameters(vtkMonocleNurbsFit* fit)
{
  NurbsFitParameters p;
  p.Order = fit->GetOrder();
  p.Tolerance = fit->GetTolerance();
  p.Mode = static_cast<NurbsFitMode>(fit->GetFitMode());
  p.Parameterization = static_cast<NurbsParameterization>(fit->GetParameterization());
  return p;
}

void ApplyScene(const SceneSaliency& scene, vtkMonocleSaliency* filter, bool unsetToDefaults)
{
  if (filter)
  {
    const auto defaults = DefaultsIf<vtkMonocleSaliency>(unsetToDefaults);
    MONOCLE_SALIENCY_FIELDS(MONOCLE_APPLY_FIELD)
  }
}

void ApplyScene(const SceneTracing& scene, vtkMonocleEdgeTracer* filter, bool unsetToDefaults)
{
  if (filter)
  {
    const auto defaults = DefaultsIf<vtkMonocleEdgeTracer>(unsetToDefaults);
    MONOCLE_TRACING_FIELDS(MONOCLE_APPLY_FIELD)
  }
}

void ApplyScene(const SceneFitting& scene, vtkMonocleNurbsFit* filter, bool unsetToDefaults)
{
  if (filter)
  {
    const auto defaults = DefaultsIf<vtkMonocleNurbsFit>(unsetToDefaults);
    MONOCLE_FITTING_FIELDS(MONOCLE_APPLY_FIELD)
  }
}

void RecordScene(vtkMonocleEdgeTracer* filter, SceneTracing& scene)
{
  vtkNew<vtkMonocleEdgeTracer> defaults;
  MONOCLE_TRACING_FIELDS(MONOCLE_RECORD_FIELD)
}

void RecordScene(vtkMonocleNurbsFit* filter, SceneFitting& scene)
{
  vtkNew<vtkMonocleNurbsFit> defaults;
  MONOCLE_FITTING_FIELDS(MONOCLE_RECORD_FIELD)
}
} // namespace monocle
