// SPDX-License-Identifier: BSD-3-Clause
// Shared by the end-to-end harnesses (case (b): from a rendered image): a flat-shaded rendering
// in the photo's pixel frame, and the trimming of a traced edge to the straight piece a person
// clicked.
#ifndef MonocleEndToEnd_h
#define MonocleEndToEnd_h

#include "MonocleImageComparison.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <vector>

namespace monocle
{
namespace testing
{
/// `object` (cell or point scalars: direct RGB colours, point colours interpolated across the
/// cells) without lighting, by an orthographic camera that maps world (x, y) to pixel (x, y) of a
/// width × height image (VTK's frame, y up), seen from z = +2000 (the objects lie within a few
/// hundred of z = 0), on a background of grey `background`.
inline vtkSmartPointer<vtkImageData> RenderFlat(
  vtkPolyData* object, int width, int height, double background = 0.05)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(object);
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  FramePhoto(window, renderer, width, height);
  renderer->SetBackground(background, background, background);
  renderer->GetActiveCamera()->SetPosition(0.5 * (width - 1), 0.5 * (height - 1), 2000);
  renderer->ResetCameraClippingRange();
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

/// The tracer stops at junctions, not at a silhouette's L corners or where the voting rounded a
/// corner off: the person keeps the straight piece they clicked — the part of `chain` between the
/// corners of its polygonal approximation (cv::approxPolyDP, 2 px) around the point nearest
/// `click`.
inline std::vector<cv::Point2f> TrimAtCorners(
  const std::vector<cv::Point2f>& chain, const cv::Point2f& click)
{
  std::vector<cv::Point2f> corners;
  cv::approxPolyDP(chain, corners, 2.0, false);
  std::vector<std::size_t> at;
  for (const auto& q : corners)
  {
    std::size_t best = 0;
    for (std::size_t i = 0; i < chain.size(); ++i)
    {
      best = cv::norm(chain[i] - q) < cv::norm(chain[best] - q) ? i : best;
    }
    at.push_back(best);
  }
  std::sort(at.begin(), at.end());
  std::size_t clicked = 0;
  for (std::size_t i = 0; i < chain.size(); ++i)
  {
    clicked = cv::norm(chain[i] - click) < cv::norm(chain[clicked] - click) ? i : clicked;
  }
  std::size_t from = 0, to = chain.size() - 1;
  for (std::size_t v : at)
  {
    from = v <= clicked ? v : from;
    if (v > clicked && to == chain.size() - 1)
    {
      to = v;
    }
  }
  return { chain.begin() + long(from), chain.begin() + long(to) + 1 };
}
} // namespace testing
} // namespace monocle

#endif
