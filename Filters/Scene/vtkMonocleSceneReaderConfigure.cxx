// SPDX-License-Identifier: BSD-3-Clause
// vtkMonocleSceneReader's Configure* methods: the scene's saliency, tracing, fitting, cylinder,
// symmetry and camera parameters handed to the filters of the chain (a file of its own so that
// vtkMonocleSceneReader.cxx, the reading, stays under 600 lines).
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSceneReaderInternals.h"

#include "Camera.h"
#include "MonocleFilterParameters.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleGeneralizedCylinder.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSaliency.h"
#include "vtkMonocleSymmetricSurfaces.h"

#include "vtkImageReader2.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <exception>
#include <string>

// a parameter the scene gives goes to the filter; an absent one leaves the filter's value
#define MONOCLE_APPLY(optional, setter)                                                            \
  if (optional)                                                                                    \
  {                                                                                                \
    setter(*(optional));                                                                           \
  }

bool vtkMonocleSceneReader::ConfigureSaliency(vtkMonocleSaliency* saliency)
{
  this->UpdateInformation();
  if (!this->Impl->Valid || !saliency)
  {
    return false;
  }
  monocle::ApplyScene(this->Impl->Scene.Saliency, saliency);
  return true;
}

bool vtkMonocleSceneReader::ConfigureEdgeTracer(vtkMonocleEdgeTracer* tracer)
{
  this->UpdateInformation();
  if (!this->Impl->Valid || !tracer)
  {
    return false;
  }
  monocle::ApplyScene(this->Impl->Scene.Tracing, tracer);
  return true;
}

bool vtkMonocleSceneReader::ConfigureNurbsFit(vtkMonocleNurbsFit* fit)
{
  this->UpdateInformation();
  if (!this->Impl->Valid || !fit)
  {
    return false;
  }
  monocle::ApplyScene(this->Impl->Scene.Fitting, fit);
  return true;
}

namespace
{
// the camera (issue 18): absent or orthographic leaves the filter's orthographic default; the
// cylinders and the symmetric surfaces take the same three properties. Empty, or the error.
template <class Filter>
std::string ApplySceneCamera(
  const monocle::SceneCamera& camera, vtkImageReader2* photoReader, Filter* filter)
{
  if (camera.Perspective && *camera.Perspective && photoReader)
  {
    int extent[6];
    photoReader->GetOutputInformation(0)->Get(
      vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    try
    {
      const monocle::Camera c =
        monocle::CameraFromScene(camera, extent[1] - extent[0] + 1, extent[3] - extent[2] + 1);
      filter->SetCameraToPerspective();
      filter->SetFocalLength(c.FocalLength);
      filter->SetPrincipalPoint(c.PrincipalPoint[0], c.PrincipalPoint[1]);
    }
    catch (const std::exception& e)
    {
      return e.what();
    }
  }
  return {};
}
} // namespace

bool vtkMonocleSceneReader::ConfigureGeneralizedCylinder(vtkMonocleGeneralizedCylinder* cylinder)
{
  this->UpdateInformation();
  if (!this->Impl->Valid || !cylinder)
  {
    return false;
  }
  const auto& g = this->Impl->Scene.Cylinders;
  MONOCLE_APPLY(g.RingResolution, cylinder->SetRingResolution);
  MONOCLE_APPLY(g.Samples, cylinder->SetSamples);
  MONOCLE_APPLY(g.FlipDepth, cylinder->SetFlipDepth);
  MONOCLE_APPLY(g.DepthOffset, cylinder->SetDepthOffset);
  MONOCLE_APPLY(g.Capping, cylinder->SetCapping);
  MONOCLE_APPLY(g.MirrorBackTexture, cylinder->SetMirrorBackTexture);
  const std::string error =
    ApplySceneCamera(this->Impl->Scene.Camera, this->Impl->PhotoReader, cylinder);
  if (!error.empty())
  {
    vtkErrorMacro(<< this->FileName << ": camera: " << error);
    return false;
  }
  return true;
}

bool vtkMonocleSceneReader::ConfigureSymmetricSurfaces(vtkMonocleSymmetricSurfaces* symmetric)
{
  this->UpdateInformation();
  if (!this->Impl->Valid || !symmetric)
  {
    return false;
  }
  const auto& s = this->Impl->Scene.Symmetry;
  if (s.Direction)
  {
    // the scene's y runs down, VTK's image frame's up
    symmetric->SetSymmetryDirection((*s.Direction)[0], -(*s.Direction)[1]);
    symmetric->EstimateSymmetryDirectionOff();
  }
  MONOCLE_APPLY(s.PlaneAngle, symmetric->SetPlaneAngle);
  MONOCLE_APPLY(s.DepthOffset, symmetric->SetDepthOffset);
  MONOCLE_APPLY(s.FlipDepth, symmetric->SetFlipDepth);
  MONOCLE_APPLY(s.Closed, symmetric->SetClosed);
  const std::string error =
    ApplySceneCamera(this->Impl->Scene.Camera, this->Impl->PhotoReader, symmetric);
  if (!error.empty())
  {
    vtkErrorMacro(<< this->FileName << ": camera: " << error);
    return false;
  }
  return true;
}
