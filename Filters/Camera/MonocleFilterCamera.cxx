// SPDX-License-Identifier: BSD-3-Clause
#include "MonocleFilterCamera.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"

#include <cmath>
#include <exception>

namespace monocle
{
std::string PerspectiveCameraInWorld(vtkImageData* photo, double focalLength,
  const double principalPoint[2], Camera* camera, double spacing[3], double origin[3])
{
  int dimensions[3] = { 0, 0, 0 };
  for (int k = 0; k < 3; ++k)
  {
    spacing[k] = 1;
    origin[k] = 0;
  }
  if (photo)
  {
    photo->GetSpacing(spacing);
    photo->GetOrigin(origin);
    photo->GetDimensions(dimensions);
  }
  double principal[2] = { principalPoint[0], principalPoint[1] };
  if (std::isnan(principal[0]) || std::isnan(principal[1]))
  {
    if (!photo)
    {
      return "A perspective camera needs the photo (input 1) or a PrincipalPoint.";
    }
    principal[0] = 0.5 * (dimensions[0] - 1);
    principal[1] = 0.5 * (dimensions[1] - 1);
  }
  if (std::fabs(spacing[0] - spacing[1]) > 1e-9 * std::fabs(spacing[0]))
  {
    return "A perspective camera needs square pixels (the photo's x and y spacing differ).";
  }
  try
  {
    *camera = Camera::Perspective(focalLength * spacing[0], origin[0] + principal[0] * spacing[0],
      origin[1] + principal[1] * spacing[1]);
  }
  catch (const std::exception& e)
  {
    return std::string("Camera: ") + e.what();
  }
  return {};
}

vtkSmartPointer<vtkDoubleArray> PhotoCameraArray(vtkImageData* photo, const Camera& camera)
{
  if (!photo || photo->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  double spacing[3], origin[3];
  int dimensions[3];
  photo->GetSpacing(spacing);
  photo->GetOrigin(origin);
  photo->GetDimensions(dimensions);
  const bool perspective = camera.IsPerspective();
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(PhotoCameraArrayName);
  array->SetNumberOfComponents(6);
  const double tuple[6] = { perspective ? 1.0 : 0.0, perspective ? camera.FocalLength : 0.0,
    perspective ? camera.PrincipalPoint[0] : origin[0] + 0.5 * (dimensions[0] - 1) * spacing[0],
    perspective ? camera.PrincipalPoint[1] : origin[1] + 0.5 * (dimensions[1] - 1) * spacing[1],
    dimensions[0] * spacing[0], dimensions[1] * spacing[1] };
  array->InsertNextTuple(tuple);
  return array;
}

std::string PhotoCameraFromArray(vtkDataArray* array, GltfCamera* camera)
{
  if (array->GetNumberOfComponents() != 6 || array->GetNumberOfTuples() < 1)
  {
    return std::string("The model's ") + PhotoCameraArrayName +
      " field array needs one tuple of 6 components.";
  }
  const double* c = array->GetTuple(0);
  camera->Perspective = c[0] != 0;
  camera->FocalLength = c[1];
  camera->CentreX = c[2];
  camera->CentreY = c[3];
  camera->Width = c[4];
  camera->Height = c[5];
  return {};
}
} // namespace monocle
