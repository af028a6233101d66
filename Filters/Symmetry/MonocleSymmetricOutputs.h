// SPDX-License-Identifier: BSD-3-Clause
// Private to vtkMonocleSymmetricSurfaces (not installed): §4.2's reconstruction
// (SymmetricSurfaces.h's SymmetricReconstruction) written as the filter's two outputs: the
// surfaces with their field data, and the 3-D edges.
#ifndef MonocleSymmetricOutputs_h
#define MonocleSymmetricOutputs_h

#include "PerspectiveSymmetry.h"
#include "SymmetricSurfaces.h"

#include "Labels.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <initializer_list>
#include <vector>

namespace monocle_vtk
{
inline vtkSmartPointer<vtkIntArray> NamedIntArray(const char* name, int components = 1)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

// output 0: the surfaces' triangles, with Normals, TextureCoordinates into the photo and, per
// triangle, its SurfaceId, whether it is a mirror image, a quadric fit or a closing face
inline void WriteSurfaces(vtkPolyData* output, const monocle::SymmetricReconstruction& result,
  vtkImageData* photo, const double textureOrigin[2], const double textureSize[2], bool closed)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TextureCoordinates");
  tcoords->SetNumberOfComponents(2);
  auto surfaceIds = NamedIntArray("SurfaceId");
  auto mirrored = NamedIntArray("Mirrored");
  auto quadric = NamedIntArray("Quadric");
  auto closing = NamedIntArray("Closing");
  auto modelVertex = NamedIntArray("ModelVertexId");
  for (const auto& mesh : result.Surfaces)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (std::size_t i = 0; i < mesh.Vertices.size(); ++i)
    {
      const auto& v = mesh.Vertices[i];
      points->InsertNextPoint(v.Position.data());
      modelVertex->InsertNextValue(mesh.ModelVertices[i]);
      normals->InsertNextTuple(mesh.Normals[i].data());
      if (photo)
      {
        tcoords->InsertNextTuple2((v.Image[0] - textureOrigin[0]) / textureSize[0],
          (v.Image[1] - textureOrigin[1]) / textureSize[1]);
      }
    }
    for (const auto& t : mesh.Triangles)
    {
      const vtkIdType tri[3] = { first + t[0], first + t[1], first + t[2] };
      triangles->InsertNextCell(3, tri);
      surfaceIds->InsertNextValue(mesh.Id);
      mirrored->InsertNextValue(mesh.Mirrored ? 1 : 0);
      quadric->InsertNextValue(mesh.Quadric ? 1 : 0);
      closing->InsertNextValue(mesh.Closing ? 1 : 0);
    }
  }
  output->SetPoints(points);
  output->SetPolys(triangles);
  output->GetPointData()->SetNormals(normals);
  if (photo)
  {
    output->GetPointData()->SetTCoords(tcoords);
  }
  output->GetCellData()->AddArray(surfaceIds);
  output->GetCellData()->AddArray(mirrored);
  output->GetCellData()->AddArray(quadric);
  output->GetPointData()->AddArray(modelVertex);
  if (closed)
  {
    output->GetCellData()->AddArray(closing);
    auto closedArray = NamedIntArray("Closed");
    closedArray->InsertNextValue(result.Closed ? 1 : 0);
    output->GetFieldData()->AddArray(closedArray);
  }
}

// output 0's field data: the symmetry found (§4.2's direction, the plane's angle, under
// perspective its vanishing point and normal) and how many correspondences it rests on
inline void WriteSymmetryFields(vtkPolyData* output, const monocle::SymmetricReconstruction& result,
  const monocle::PerspectiveSymmetricReconstruction& seen, double planeAngle)
{
  vtkNew<vtkDoubleArray> direction;
  direction->SetName("SymmetryDirection");
  direction->SetNumberOfComponents(2);
  direction->InsertNextTuple2(result.Direction[0], result.Direction[1]);
  vtkNew<vtkDoubleArray> residual;
  residual->SetName("DirectionResidual");
  residual->InsertNextValue(result.DirectionResidual);
  auto estimated = NamedIntArray("DirectionEstimated");
  estimated->InsertNextValue(result.DirectionEstimated ? 1 : 0);
  vtkNew<vtkDoubleArray> angle;
  angle->SetName("PlaneAngle");
  angle->InsertNextValue(seen.Perspective ? seen.PlaneAngle : planeAngle);
  if (seen.Perspective)
  {
    vtkNew<vtkDoubleArray> vanishing;
    vanishing->SetName("VanishingPoint");
    vanishing->SetNumberOfComponents(2);
    vanishing->InsertNextTuple2(seen.VanishingPoint[0], seen.VanishingPoint[1]);
    vtkNew<vtkDoubleArray> normal;
    normal->SetName("SymmetryPlaneNormal");
    normal->SetNumberOfComponents(3);
    normal->InsertNextTuple3(seen.Normal[0], seen.Normal[1], seen.Normal[2]);
    output->GetFieldData()->AddArray(vanishing);
    output->GetFieldData()->AddArray(normal);
  }
  auto correspondences = NamedIntArray("Correspondences");
  correspondences->InsertNextValue(result.Correspondences);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
         direction, residual, estimated, angle, correspondences })
  {
    output->GetFieldData()->AddArray(a);
  }
}

// output 1: the 3-D edges, visible and occluded parts as separate polylines; curveIds: the
// CurveId of each of Core's curves
inline void WriteEdges(vtkPolyData* edgesOut, const monocle::SymmetricReconstruction& result,
  const std::vector<int>& curveIds)
{
  vtkNew<vtkPoints> edgePoints;
  edgePoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto edgeCurveIds = NamedIntArray(monocle::CurveIdArrayName);
  auto occluded = NamedIntArray("Occluded");
  auto sources = NamedIntArray("Source");
  for (const auto& edge : result.Edges)
  {
    for (const bool hidden : { false, true })
    {
      std::vector<vtkIdType> line;
      for (const auto& p : edge.Points)
      {
        if ((p.Source == monocle::SymmetricPoint::Occluded) == hidden)
        {
          line.push_back(edgePoints->InsertNextPoint(p.Position.data()));
          sources->InsertNextValue(p.Source);
        }
      }
      if (line.size() >= 2)
      {
        lines->InsertNextCell(vtkIdType(line.size()), line.data());
        edgeCurveIds->InsertNextValue(curveIds[std::size_t(edge.Curve)]);
        occluded->InsertNextValue(hidden ? 1 : 0);
      }
      else if (line.size() == 1)
      {
        // a lone point makes no polyline: drop it and its Source
        edgePoints->GetData()->SetNumberOfTuples(edgePoints->GetNumberOfPoints() - 1);
        sources->SetNumberOfTuples(sources->GetNumberOfTuples() - 1);
      }
    }
  }
  edgesOut->SetPoints(edgePoints);
  edgesOut->SetLines(lines);
  edgesOut->GetCellData()->AddArray(edgeCurveIds);
  edgesOut->GetCellData()->AddArray(occluded);
  edgesOut->GetPointData()->AddArray(sources);
}
} // namespace monocle_vtk

#endif
