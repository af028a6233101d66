// SPDX-License-Identifier: BSD-3-Clause
// The paper's §2.1–2.3 settings on the VTK filters, for the synthetic cases written for them:
// Sobel tokens at thresholds 0.25/0.6, the voted tangents, every junction and corner stopping a
// curve. The library's defaults are the photo settings (Filters/Core/Saliency.h "Tokens" and
// "Tangents", Filters/Core/EdgeTracer.h), tested on photos and by Benchmarks.WholeEdges.
#ifndef monocle_testing_PaperSettings_h
#define monocle_testing_PaperSettings_h

#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleSaliency.h"

namespace monocle
{
namespace testing
{
inline void UsePaperSettings(vtkMonocleSaliency* saliency)
{
  saliency->SetDerivativeScale(0.0);
  saliency->SetLowThreshold(0.25);
  saliency->SetHighThreshold(0.6);
  saliency->SetTokenTangentWeight(0.0);
}

inline void UsePaperSettings(vtkMonocleEdgeTracer* tracer)
{
  tracer->SetBridgeLength(0.0);
  tracer->SetFollowCorners(false);
}
} // namespace testing
} // namespace monocle

#endif
