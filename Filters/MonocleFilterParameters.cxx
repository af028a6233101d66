// SPDX-License-Identifier: BSD-3-Clause
#include "MonocleFilterParameters.h"

#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"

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
} // namespace monocle
