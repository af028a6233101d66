// SPDX-License-Identifier: BSD-3-Clause
// Private to vtkMonocleGeneralizedCylinder (not installed): §4.1.2's surfaces of revolution as
// VTK arrays: the mesh of each part (points, Normals, TextureCoordinates into the photo, quads
// and caps wound with their normals, PartId) and the field data describing its axis.
#ifndef MonocleCylinderMesh_h
#define MonocleCylinderMesh_h

#include "Camera.h"
#include "GeneralizedCylinder.h"
#include "Labels.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace monocle_vtk
{
// The mesh of the surfaces of revolution, written straight into preallocated arrays (issue 17:
// inserting point by point, reading each cell's points back through vtkPoints to orient it, cost
// as much as the reconstruction itself). One instance holds the arrays and the write positions.
struct CylinderMesh
{
  int R;        // RingResolution: vertices per ring
  bool Capping; // a triangle fan closes each end
  bool MirrorBackTexture;
  const monocle::Camera& Camera;
  const double* TextureOrigin;
  const double* TextureSize;

  vtkNew<vtkDoubleArray> Coordinates;
  vtkNew<vtkFloatArray> Normals;
  vtkNew<vtkFloatArray> TCoords;
  vtkNew<vtkIntArray> CellPartId;
  vtkNew<vtkIdTypeArray> Offsets, Connectivity;
  double* Xyz = nullptr;
  float* Nxyz = nullptr;
  float* Uv = nullptr;
  vtkIdType* Offset = nullptr;
  vtkIdType* Cell = nullptr;
  int* CellPart = nullptr;
  vtkIdType Point = 0, CellIndex = 0, Written = 0;

  CylinderMesh(int ringResolution, bool capping, bool mirrorBackTexture,
    const monocle::Camera& camera, const double* textureOrigin, const double* textureSize)
    : R(ringResolution)
    , Capping(capping)
    , MirrorBackTexture(mirrorBackTexture)
    , Camera(camera)
    , TextureOrigin(textureOrigin)
    , TextureSize(textureSize)
  {
    this->Normals->SetName("Normals");
    this->Normals->SetNumberOfComponents(3);
    this->TCoords->SetName("TextureCoordinates");
    this->TCoords->SetNumberOfComponents(2);
    this->CellPartId->SetName(monocle::PartIdArrayName);
  }

  // the sizes of every array, counted before anything is written
  void Allocate(const std::vector<monocle::GeneralizedCylinderPart>& parts)
  {
    vtkIdType pointCount = 0, cellCount = 0, connectivityCount = 0;
    for (const monocle::GeneralizedCylinderPart& gc : parts)
    {
      const bool caps = this->Capping && gc.Rings >= 2;
      pointCount += vtkIdType(gc.Rings) * R + (caps ? 2 * (R + 1) : 0);
      cellCount += vtkIdType(std::max(0, gc.Rings - 1)) * R + (caps ? 2 * R : 0);
      connectivityCount += 4 * vtkIdType(std::max(0, gc.Rings - 1)) * R + (caps ? 6 * R : 0);
    }
    this->Coordinates->SetNumberOfComponents(3);
    this->Coordinates->SetNumberOfTuples(pointCount);
    this->Normals->SetNumberOfTuples(pointCount);
    this->TCoords->SetNumberOfTuples(pointCount);
    this->CellPartId->SetNumberOfValues(cellCount);
    this->Offsets->SetNumberOfValues(cellCount + 1);
    this->Connectivity->SetNumberOfValues(connectivityCount);
    this->Xyz = this->Coordinates->GetPointer(0);
    this->Nxyz = this->Normals->GetPointer(0);
    this->Uv = this->TCoords->GetPointer(0);
    this->Offset = this->Offsets->GetPointer(0);
    this->Cell = this->Connectivity->GetPointer(0);
    this->CellPart = this->CellPartId->GetPointer(0);
    this->Offset[0] = 0;
  }

  // texture: the image position of `seen` (the vertex itself, or its mirrored counterpart)
  void AddVertex(const std::array<double, 3>& p, const std::array<double, 3>& n,
    const std::array<double, 3>& seen)
  {
    std::copy(p.begin(), p.end(), this->Xyz + 3 * this->Point);
    for (int c = 0; c < 3; ++c)
    {
      this->Nxyz[3 * this->Point + c] = float(n[c]);
    }
    // the photo's pixel that saw it: its projection through the camera (orthographic: x, y)
    const std::array<double, 2> image = this->Camera.Project(seen);
    this->Uv[2 * this->Point] = float((image[0] - this->TextureOrigin[0]) / this->TextureSize[0]);
    this->Uv[2 * this->Point + 1] =
      float((image[1] - this->TextureOrigin[1]) / this->TextureSize[1]);
    ++this->Point;
  }

  // cells wound counter-clockwise seen from their vertices' normals, so that renderers'
  // two-sided lighting and back-face culling agree with Normals
  void InsertOriented(vtkIdType count, vtkIdType* ids, int partId)
  {
    double geometric[3] = { 0, 0, 0 }, shading[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < count; ++k)
    {
      const double* a = this->Xyz + 3 * ids[k];
      const double* b = this->Xyz + 3 * ids[k + 1 == count ? 0 : k + 1];
      geometric[0] += (a[1] - b[1]) * (a[2] + b[2]); // Newell's normal
      geometric[1] += (a[2] - b[2]) * (a[0] + b[0]);
      geometric[2] += (a[0] - b[0]) * (a[1] + b[1]);
      for (int c = 0; c < 3; ++c)
      {
        shading[c] += this->Nxyz[3 * ids[k] + c];
      }
    }
    if (geometric[0] * shading[0] + geometric[1] * shading[1] + geometric[2] * shading[2] < 0)
    {
      std::reverse(ids, ids + count);
    }
    std::copy(ids, ids + count, this->Cell + this->Written);
    this->Written += count;
    this->Offset[++this->CellIndex] = this->Written;
    this->CellPart[this->CellIndex - 1] = partId;
  }

  // the rings' vertices, then the quads between consecutive rings
  void AddSurface(const monocle::GeneralizedCylinderPart& gc, int partId)
  {
    const vtkIdType first = this->Point;
    for (int i = 0; i < gc.Rings; ++i)
    {
      for (int j = 0; j < R; ++j)
      {
        // the photo never saw a back-facing vertex (normal away from the viewer, +z): with
        // MirrorBackTexture it takes the texture of its mirror image through the plane of the
        // axis and the limbs — ring vertex R − 1 − j — when that one faces the viewer
        const size_t v = size_t(i) * R + j, mirror = size_t(i) * R + (R - 1 - j);
        const bool mirrored =
          this->MirrorBackTexture && gc.Normals[v][2] < 0 && gc.Normals[mirror][2] > 0;
        this->AddVertex(gc.Vertices[v], gc.Normals[v], gc.Vertices[mirrored ? mirror : v]);
      }
    }
    for (int i = 0; i + 1 < gc.Rings; ++i)
    {
      for (int j = 0; j < R; ++j)
      {
        vtkIdType quad[4] = { first + i * R + j, first + i * R + (j + 1) % R,
          first + (i + 1) * R + (j + 1) % R, first + (i + 1) * R + j };
        this->InsertOriented(4, quad, partId);
      }
    }
  }

  // each end: a fan around its axis point, its normal along the axis, outward
  void AddCaps(const monocle::GeneralizedCylinderPart& gc, int partId)
  {
    for (const int end : { 0, gc.Rings - 1 })
    {
      const auto& centre = gc.Axis[end];
      const auto& other = gc.Axis[end == 0 ? 1 : end - 1];
      std::array<double, 3> n = { centre[0] - other[0], centre[1] - other[1],
        centre[2] - other[2] };
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double& c : n)
      {
        c = length > 0 ? c / length : 0;
      }
      // the rim again, with the cap's normal (a sharp edge, as vtkPolyDataNormals splits it)
      const vtkIdType rim = this->Point;
      for (int j = 0; j < R; ++j)
      {
        this->AddVertex(gc.Vertices[size_t(end) * R + j], n, gc.Vertices[size_t(end) * R + j]);
      }
      const vtkIdType hub = this->Point;
      this->AddVertex(centre, n, centre);
      for (int j = 0; j < R; ++j)
      {
        vtkIdType triangle[3] = { hub, rim + j, rim + (j + 1) % R };
        this->InsertOriented(3, triangle, partId);
      }
    }
  }

  /// the mesh as `output`'s points, polygons, Normals, CellPartId and (with a photo) its
  /// TextureCoordinates
  void AddTo(vtkPolyData* output, bool textured)
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetData(this->Coordinates);
    vtkNew<vtkCellArray> polys;
    polys->SetData(this->Offsets, this->Connectivity);
    output->SetPoints(points);
    output->SetPolys(polys);
    output->GetPointData()->SetNormals(this->Normals);
    if (textured)
    {
      output->GetPointData()->SetTCoords(this->TCoords);
    }
    output->GetCellData()->AddArray(this->CellPartId);
  }

  void AddPart(const monocle::GeneralizedCylinderPart& gc, int partId)
  {
    this->AddSurface(gc, partId);
    if (this->Capping && gc.Rings >= 2)
    {
      this->AddCaps(gc, partId);
    }
  }
};

// the field data that describe each part's axis (§4.1.2): its points, radii, tilt and how the
// depth sign was decided
struct AxisArrays
{
  vtkNew<vtkDoubleArray> Axis;
  vtkNew<vtkDoubleArray> Radii;
  vtkNew<vtkIntArray> AxisPartId;
  vtkNew<vtkDoubleArray> Tilt;
  vtkNew<vtkIntArray> DepthEvidence;
  vtkNew<vtkIntArray> AxisPlaneAssumed;

  AxisArrays()
  {
    this->Axis->SetName("Axis");
    this->Axis->SetNumberOfComponents(3);
    this->Radii->SetName("Radii");
    this->AxisPartId->SetName("AxisPartId");
    this->Tilt->SetName("Tilt");
    this->DepthEvidence->SetName("DepthEvidence");
    this->AxisPlaneAssumed->SetName("AxisPlaneAssumed");
  }

  void AddPart(const monocle::GeneralizedCylinderPart& gc, int id)
  {
    for (size_t i = 0; i < gc.Axis.size(); ++i)
    {
      this->Axis->InsertNextTuple(gc.Axis[i].data());
      this->Radii->InsertNextValue(gc.Radii[i]);
      this->AxisPartId->InsertNextValue(id);
    }
    this->Tilt->InsertNextValue(gc.Tilt * 180.0 / M_PI);
    this->DepthEvidence->InsertNextValue(int(gc.Depth));
    this->AxisPlaneAssumed->InsertNextValue(gc.AxisPlaneAssumed ? 1 : 0);
  }

  void AddTo(vtkFieldData* field)
  {
    field->AddArray(this->Axis);
    field->AddArray(this->Radii);
    field->AddArray(this->AxisPartId);
    field->AddArray(this->Tilt);
    field->AddArray(this->DepthEvidence);
    field->AddArray(this->AxisPlaneAssumed);
  }
};
} // namespace monocle_vtk

#endif
