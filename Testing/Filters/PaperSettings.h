// SPDX-License-Identifier: BSD-3-Clause
// The paper's §2.1–2.3 settings on the VTK filters, for the synthetic cases written for them:
// Sobel tokens at thresholds 0.25/0.6, the voted tangents, every junction and corner stopping a
// curve. The library's defaults are the photo settings (Filters/Saliency/Core/Saliency.h "Tokens"
// and "Tangents", Filters/Tracing/Core/EdgeTracer.h), tested on photos and by
// Benchmarks.WholeEdges.
#ifndef monocle_testing_PaperSettings_h
#define monocle_testing_PaperSettings_h

#include "EdgeTracer.h"
#include "Saliency.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleSaliency.h"

namespace monocle
{
namespace testing
{
inline void UsePaperSettings(vtkMonocleSaliency* saliency)
{
  const SaliencyParameters paper = PaperSaliencyParameters();
  saliency->SetDerivativeScale(paper.DerivativeScale);
  saliency->SetLowThreshold(paper.LowThreshold);
  saliency->SetHighThreshold(paper.HighThreshold);
  saliency->SetTokenTangentWeight(paper.TokenTangentWeight);
}

inline void UsePaperSettings(vtkMonocleEdgeTracer* tracer)
{
  const EdgeTracerParameters paper = PaperEdgeTracerParameters();
  tracer->SetBridgeLength(paper.BridgeLength);
  tracer->SetFollowCorners(paper.FollowCorners);
}
} // namespace testing
} // namespace monocle

#endif
