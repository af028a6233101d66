// SPDX-License-Identifier: BSD-3-Clause
// vtkMonocleSymmetricSurfaces (§4.2) on the ground-truth house of SymmetricTruth.h: polylines →
// vtkMonocleNurbsFit → the filter, with the labelling contract of Labels.h; outputs, texture,
// normals, the hidden gable against the truth, and clear errors with empty outputs.
#include "Camera.h"
#include "FailedUpdate.h"
#include "Labels.h"
#include "SymmetricTruth.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSymmetricSurfaces.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace
{
struct HousePipeline
{
  monocle::testing::ProjectedHouse House;
  vtkNew<vtkPolyData> Curves;
  vtkNew<vtkMonocleNurbsFit> Fit;
  vtkNew<vtkMonocleSymmetricSurfaces> Symmetric;
  vtkNew<vtkImageData> Photo;

  explicit HousePipeline(double yaw = 35, double pitch = 40)
    : House(monocle::testing::MakeHouseView(yaw, pitch))
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkIntArray> label, partner, id, surfaces;
    label->SetName(monocle::LabelArrayName);
    partner->SetName(monocle::PartnerArrayName);
    id->SetName(monocle::CurveIdArrayName);
    surfaces->SetName(monocle::SurfacesArrayName);
    surfaces->SetNumberOfComponents(2);
    for (std::size_t k = 0; k < House.Segments.size(); ++k)
    {
      lines->InsertNextCell(21);
      for (int i = 0; i <= 20; ++i)
      {
        const auto& a = House.Segments[k][0];
        const auto& b = House.Segments[k][1];
        lines->InsertCellPoint(
          points->InsertNextPoint(a[0] + (b[0] - a[0]) * i / 20, a[1] + (b[1] - a[1]) * i / 20, 0));
      }
      label->InsertNextValue(House.Partners[k] >= 0 ? monocle::SymmetricPair : monocle::Surface);
      partner->InsertNextValue(House.Partners[k] >= 0 ? 100 + House.Partners[k] : -1);
      id->InsertNextValue(100 + int(k)); // CurveIds need not be cell indices
    }
    for (std::size_t f = 0; f < House.Surfaces.size(); ++f)
    {
      for (int c : House.Surfaces[f])
      {
        const int tuple[2] = { int(f), 100 + c };
        surfaces->InsertNextTypedTuple(tuple);
      }
    }
    Curves->SetPoints(points);
    Curves->SetLines(lines);
    Curves->GetCellData()->AddArray(label);
    Curves->GetCellData()->AddArray(partner);
    Curves->GetCellData()->AddArray(id);
    Curves->GetFieldData()->AddArray(surfaces);
    Fit->SetInputData(Curves);
    Fit->SetTolerance(0.01);
    Symmetric->SetInputConnection(Fit->GetOutputPort(0));
    Photo->SetDimensions(300, 300, 1);
    Photo->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    Symmetric->SetPhotoData(Photo);
  }
};
} // namespace

TEST(SymmetricSurfacesFilter, HouseWithHiddenGableNormalsAndTexture)
{
  HousePipeline pipeline;
  monocle::testing::Point2 s;
  double alpha;
  pipeline.House.View.Symmetry(s, alpha);
  pipeline.Symmetric->SetPlaneAngle(alpha);
  pipeline.Symmetric->EstimateSymmetryDirectionOff();
  pipeline.Symmetric->SetSymmetryDirection(s[0], s[1]);
  ASSERT_EQ(pipeline.Symmetric->GetExecutive()->Update(), 1);
  vtkPolyData* out = pipeline.Symmetric->GetOutput(0);
  ASSERT_GT(out->GetNumberOfPolys(), 6);
  auto* surfaceId = out->GetCellData()->GetArray("SurfaceId");
  auto* mirrored = out->GetCellData()->GetArray("Mirrored");
  ASSERT_TRUE(surfaceId && mirrored);
  std::set<std::pair<int, int>> kinds;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    kinds.insert({ int(surfaceId->GetComponent(c, 0)), int(mirrored->GetComponent(c, 0)) });
  }
  // the gable, its mirror, and the roof panel (its own mirror image)
  EXPECT_EQ(kinds, (std::set<std::pair<int, int>>{ { 0, 0 }, { 0, 1 }, { 1, 0 } }));

  auto* tcoords = out->GetPointData()->GetTCoords();
  auto* normals = out->GetPointData()->GetNormals();
  ASSERT_TRUE(tcoords && normals);
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    EXPECT_GE(tcoords->GetComponent(p, 0), 0);
    EXPECT_LE(tcoords->GetComponent(p, 0), 1);
    const double* n = normals->GetTuple3(p);
    EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-5);
  }
  // the visible gable faces the viewer
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (surfaceId->GetComponent(c, 0) == 0 && mirrored->GetComponent(c, 0) == 0)
    {
      EXPECT_GT(normals->GetComponent(out->GetCell(c)->GetPointId(0), 2), 0);
    }
  }

  // every hidden corner of the left gable is a vertex of the mirrored gable (depth up to a shift)
  std::vector<std::array<double, 3>> got, truth;
  for (int k = 0; k < 5; ++k)
  {
    // the mirrored vertex whose texture is the right corner k's pixel
    double best = 1e9;
    std::array<double, 3> position{};
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      if (mirrored->GetComponent(c, 0) != 1)
      {
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        const vtkIdType p = out->GetCell(c)->GetPointId(i);
        const double u = tcoords->GetComponent(p, 0) * 300 - 0.5;
        const double v = tcoords->GetComponent(p, 1) * 300 - 0.5;
        const double d = std::hypot(u - pipeline.House.Right[k][0], v - pipeline.House.Right[k][1]);
        if (d < best)
        {
          best = d;
          out->GetPoint(p, position.data());
        }
      }
    }
    EXPECT_LT(best, 0.05);
    got.push_back(position);
    truth.push_back(pipeline.House.TrueLeft(k));
  }
  double shift = 0;
  for (int k = 0; k < 5; ++k)
  {
    shift += (truth[std::size_t(k)][2] - got[std::size_t(k)][2]) / 5;
  }
  for (int k = 0; k < 5; ++k)
  {
    for (int c = 0; c < 2; ++c)
    {
      EXPECT_NEAR(got[std::size_t(k)][c], truth[std::size_t(k)][c], 0.05);
    }
    EXPECT_NEAR(got[std::size_t(k)][2] + shift, truth[std::size_t(k)][2], 0.05);
  }

  // the 3-D edges: the hidden part of the left front wall (CurveId 105) is an occluded polyline
  vtkPolyData* edges = pipeline.Symmetric->GetOutput(1);
  auto* ids = edges->GetCellData()->GetArray(monocle::CurveIdArrayName);
  auto* occluded = edges->GetCellData()->GetArray("Occluded");
  ASSERT_TRUE(ids && occluded);
  bool hiddenWall = false;
  for (vtkIdType c = 0; c < edges->GetNumberOfCells(); ++c)
  {
    hiddenWall |= ids->GetComponent(c, 0) == 105 && occluded->GetComponent(c, 0) == 1;
  }
  EXPECT_TRUE(hiddenWall);
  EXPECT_NEAR(out->GetFieldData()->GetArray("PlaneAngle")->GetComponent(0, 0), alpha, 1e-9);
  EXPECT_EQ(out->GetFieldData()->GetArray("DirectionEstimated")->GetComponent(0, 0), 0);
}

TEST(SymmetricSurfacesFilter, EstimatedDirection)
{
  HousePipeline pipeline(-50, 40);
  ASSERT_EQ(pipeline.Symmetric->GetExecutive()->Update(), 1);
  vtkFieldData* fd = pipeline.Symmetric->GetOutput()->GetFieldData();
  EXPECT_EQ(fd->GetArray("DirectionEstimated")->GetComponent(0, 0), 1);
  EXPECT_LT(fd->GetArray("DirectionResidual")->GetComponent(0, 0), 0.05);
  EXPECT_GT(fd->GetArray("Correspondences")->GetComponent(0, 0), 100);
}

TEST(SymmetricSurfacesFilter, ErrorsGiveEmptyOutputs)
{
  HousePipeline pipeline;
  ASSERT_EQ(pipeline.Symmetric->GetExecutive()->Update(), 1);
  ASSERT_GT(pipeline.Symmetric->GetOutput()->GetNumberOfPolys(), 0);
  // no surfaces
  pipeline.Curves->GetFieldData()->RemoveArray(monocle::SurfacesArrayName);
  pipeline.Curves->Modified();
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(pipeline.Symmetric->GetExecutive()->Update(), 0);
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_EQ(pipeline.Symmetric->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(pipeline.Symmetric->GetOutput(1)->GetNumberOfPoints(), 0);

  // a partner that does not exist
  HousePipeline other;
  vtkDataArray* partner = other.Curves->GetCellData()->GetArray(monocle::PartnerArrayName);
  partner->SetComponent(0, 0, 999);
  other.Curves->Modified();
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(other.Symmetric->GetExecutive()->Update(), 0);
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_EQ(other.Symmetric->GetOutput(0)->GetNumberOfPoints(), 0);
}

// Beyond the paper: the gable, parallel to the symmetry plane, with one visible pair left (its
// right roof edge): refused as a plane through one line, built as a plane parallel to the
// symmetry plane — from field data `ParallelSurfaceIds` or AddParallelSurface.
TEST(SymmetricSurfacesFilter, ParallelSurfaceFromOneVisiblePair)
{
  HousePipeline pipeline;
  const int profile = int(pipeline.House.Profile.size()), kept = 1;
  const int keptPartner = pipeline.House.Partners[std::size_t(kept)];
  vtkDataArray* label = pipeline.Curves->GetCellData()->GetArray(monocle::LabelArrayName);
  vtkDataArray* partner = pipeline.Curves->GetCellData()->GetArray(monocle::PartnerArrayName);
  for (int k = 0; k < int(pipeline.House.Segments.size()); ++k)
  {
    if (pipeline.House.Partners[std::size_t(k)] >= 0 && k != kept && k != keptPartner)
    {
      partner->SetComponent(k, 0, -1);
      label->SetComponent(k, 0, k < profile ? monocle::Surface : monocle::Unlabelled);
    }
  }
  pipeline.Curves->Modified();
  pipeline.Symmetric->EstimateSymmetryDirectionOn();
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(pipeline.Symmetric->GetExecutive()->Update(), 0);
  vtkObject::GlobalWarningDisplayOn();

  const auto check = [&](const char* how)
  {
    ASSERT_EQ(pipeline.Symmetric->GetExecutive()->Update(), 1) << how;
    vtkPolyData* out = pipeline.Symmetric->GetOutput();
    vtkFieldData* fd = out->GetFieldData();
    const double s[2] = { fd->GetArray("SymmetryDirection")->GetComponent(0, 0),
      fd->GetArray("SymmetryDirection")->GetComponent(0, 1) };
    const double alpha = fd->GetArray("PlaneAngle")->GetComponent(0, 0) * M_PI / 180;
    const double n[3] = { std::sin(alpha) * s[0], std::sin(alpha) * s[1], std::cos(alpha) };
    vtkDataArray* id = out->GetCellData()->GetArray("SurfaceId");
    vtkDataArray* normals = out->GetPointData()->GetNormals();
    int checked = 0;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      if (id->GetComponent(c, 0) == 0)
      {
        double v[3];
        normals->GetTuple(out->GetCell(c)->GetPointId(0), v);
        EXPECT_NEAR(std::fabs(v[0] * n[0] + v[1] * n[1] + v[2] * n[2]), 1.0, 1e-6) << how;
        ++checked;
      }
    }
    EXPECT_GT(checked, 2) << how;
  };
  vtkNew<vtkIntArray> parallel;
  parallel->SetName(monocle::ParallelSurfaceIdsArrayName);
  parallel->InsertNextValue(0);
  pipeline.Curves->GetFieldData()->AddArray(parallel);
  pipeline.Curves->Modified();
  check("field data");
  pipeline.Curves->GetFieldData()->RemoveArray(monocle::ParallelSurfaceIdsArrayName);
  pipeline.Curves->Modified();
  pipeline.Symmetric->AddParallelSurface(0);
  check("AddParallelSurface");
  pipeline.Symmetric->RemoveAllParallelSurfaces();
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(pipeline.Symmetric->GetExecutive()->Update(), 0);
  vtkObject::GlobalWarningDisplayOn();
}

// Issue 17 through the filter: the house whose ridge lies on the symmetry plane (its Partner is
// its own CurveId), the wall "parallel", Closed on: every edge of the model (ModelVertexId) is
// shared by exactly two triangles, once in each direction; the hidden back gable and floor are
// the Closing cells; the estimated direction faces the visible half towards the viewer.
namespace
{
/// A SymmetricObject's curves as the filter takes them: polylines of 21 points, cell data Label,
/// Partner and CurveId (100 + the curve), field data Surfaces and ParallelSurfaceIds.
vtkSmartPointer<vtkPolyData> CurvesOf(const monocle::testing::SymmetricObject& house)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> label, partner, id, surfaces, parallel;
  label->SetName(monocle::LabelArrayName);
  partner->SetName(monocle::PartnerArrayName);
  id->SetName(monocle::CurveIdArrayName);
  surfaces->SetName(monocle::SurfacesArrayName);
  surfaces->SetNumberOfComponents(2);
  parallel->SetName(monocle::ParallelSurfaceIdsArrayName);
  for (std::size_t k = 0; k < house.Edges.size(); ++k)
  {
    const auto segment = house.Segment(int(k));
    lines->InsertNextCell(21);
    for (int i = 0; i <= 20; ++i)
    {
      const auto& a = segment[0];
      const auto& b = segment[1];
      lines->InsertCellPoint(
        points->InsertNextPoint(a[0] + (b[0] - a[0]) * i / 20, a[1] + (b[1] - a[1]) * i / 20, 0));
    }
    const int p = house.Partners[k];
    label->InsertNextValue(p >= 0 ? monocle::SymmetricPair : monocle::Surface);
    partner->InsertNextValue(p >= 0 ? 100 + p : -1);
    id->InsertNextValue(100 + int(k));
  }
  for (std::size_t f = 0; f < house.Surfaces.size(); ++f)
  {
    for (int c : house.Surfaces[f])
    {
      const int tuple[2] = { int(f), 100 + c };
      surfaces->InsertNextTypedTuple(tuple);
    }
    if (house.Parallel[f])
    {
      parallel->InsertNextValue(int(f));
    }
  }
  auto curves = vtkSmartPointer<vtkPolyData>::New();
  curves->SetPoints(points);
  curves->SetLines(lines);
  curves->GetCellData()->AddArray(label);
  curves->GetCellData()->AddArray(partner);
  curves->GetCellData()->AddArray(id);
  curves->GetFieldData()->AddArray(surfaces);
  curves->GetFieldData()->AddArray(parallel);
  return curves;
}
} // namespace

TEST(SymmetricSurfacesFilter, ClosedHouseWithTheRidgeOnThePlane)
{
  const monocle::testing::SymmetricHouse house(monocle::testing::MakeHouseView(-35, 15));
  const auto curves = CurvesOf(house);
  vtkNew<vtkMonocleNurbsFit> fit;
  fit->SetInputData(curves);
  fit->SetTolerance(0.01);
  vtkNew<vtkMonocleSymmetricSurfaces> symmetric;
  symmetric->SetInputConnection(fit->GetOutputPort(0));
  monocle::testing::Point2 s;
  double alpha;
  house.View.Symmetry(s, alpha);
  symmetric->SetPlaneAngle(alpha);
  symmetric->ClosedOn();
  ASSERT_EQ(symmetric->GetExecutive()->Update(), 1);
  vtkPolyData* out = symmetric->GetOutput(0);
  auto* model = out->GetPointData()->GetArray("ModelVertexId");
  auto* closing = out->GetCellData()->GetArray("Closing");
  auto* direction = out->GetFieldData()->GetArray("SymmetryDirection");
  auto* closed = out->GetFieldData()->GetArray("Closed");
  ASSERT_TRUE(model && closing && direction && closed);
  EXPECT_EQ(closed->GetComponent(0, 0), 1);
  EXPECT_GT(direction->GetComponent(0, 0) * s[0] + direction->GetComponent(0, 1) * s[1], 0.9999);
  std::map<std::pair<int, int>, int> directed;
  std::set<int> vertices;
  int closingCells = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = out->GetCell(c);
    ASSERT_EQ(cell->GetNumberOfPoints(), 3);
    closingCells += int(closing->GetComponent(c, 0));
    for (int e = 0; e < 3; ++e)
    {
      const int a = int(model->GetComponent(cell->GetPointId(e), 0));
      const int b = int(model->GetComponent(cell->GetPointId((e + 1) % 3), 0));
      ++directed[{ a, b }];
      vertices.insert(a);
    }
  }
  EXPECT_GT(closingCells, 0);
  EXPECT_EQ(vertices.size(), 10u); // the house's ten corners, each once
  for (const auto& e : directed)
  {
    EXPECT_EQ(e.second, 1);
    EXPECT_EQ(directed.count({ e.first.second, e.first.first }), 1u);
  }
  // the points of one model vertex coincide exactly (no seam)
  std::map<int, std::array<double, 3>> at;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> x;
    out->GetPoint(p, x.data());
    const int v = int(model->GetComponent(p, 0));
    if (at.count(v))
    {
      EXPECT_EQ(at[v], x);
    }
    at[v] = x;
  }
}

// Issue 18: the gable house through a 35 mm camera (PerspectiveSymmetry.h) on a 300 × 200 photo:
// the filter's model is Core's, point for point, closed; its field data names the vanishing
// point and the plane; a given SymmetryDirection or FlipDepth is refused under perspective.
TEST(SymmetricSurfacesFilter, PerspectiveCamera)
{
  monocle::testing::SymmetricHouse house(monocle::testing::MakeHouseView(-35, 15));
  const double f = monocle::FocalLengthFrom35mm(35, 300, 200);
  const auto camera = monocle::Camera::Perspective(f, 149.5, 99.5);
  for (std::size_t c = 0; c < house.Corners.size(); ++c)
  {
    const auto t = house.True(int(c)); // centred on the optical axis, at distance f
    house.Images[c] = camera.Project({ t[0] - 150, t[1] - 100, t[2] - f });
  }
  const auto curves = CurvesOf(house);
  vtkNew<vtkMonocleNurbsFit> fit;
  fit->SetInputData(curves);
  fit->SetTolerance(0.01);
  vtkNew<vtkImageData> photo;
  photo->SetDimensions(300, 200, 1);
  photo->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vtkNew<vtkMonocleSymmetricSurfaces> symmetric;
  symmetric->SetInputConnection(0, fit->GetOutputPort(0));
  symmetric->SetInputData(1, photo);
  symmetric->SetCameraToPerspective();
  symmetric->SetFocalLength(f);
  symmetric->ClosedOn();
  ASSERT_EQ(symmetric->GetExecutive()->Update(), 1);
  vtkPolyData* out = symmetric->GetOutput(0);
  auto* closed = out->GetFieldData()->GetArray("Closed");
  auto* vanishing = out->GetFieldData()->GetArray("VanishingPoint");
  auto* normal = out->GetFieldData()->GetArray("SymmetryPlaneNormal");
  auto* angle = out->GetFieldData()->GetArray("PlaneAngle");
  ASSERT_TRUE(closed && vanishing && normal && angle);
  EXPECT_EQ(closed->GetComponent(0, 0), 1);
  // the true plane normal R e_x, facing the camera
  double n[3] = { house.View.R[0][0], house.View.R[1][0], house.View.R[2][0] };
  const double sign = n[2] < 0 ? -1 : 1;
  double cosine = 0;
  for (int k = 0; k < 3; ++k)
  {
    cosine += sign * n[k] * normal->GetComponent(0, k);
  }
  EXPECT_GT(cosine, std::cos(0.1 * M_PI / 180));
  EXPECT_NEAR(angle->GetComponent(0, 0), std::acos(sign * n[2]) * 180 / M_PI, 0.1);
  // every visible point on its ray: in front of the camera, projected onto the drawn edges
  auto* mirrored = out->GetCellData()->GetArray("Mirrored");
  auto* closing = out->GetCellData()->GetArray("Closing");
  ASSERT_TRUE(mirrored && closing);
  int checked = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (mirrored->GetComponent(c, 0) != 0 || closing->GetComponent(c, 0) != 0)
    {
      continue;
    }
    vtkCell* cell = out->GetCell(c);
    for (int e = 0; e < 3; ++e)
    {
      double x[3];
      out->GetPoint(cell->GetPointId(e), x);
      ASSERT_LT(x[2], 0);
      const auto image = camera.Project({ x[0], x[1], x[2] });
      double best = 1e9; // to the nearest drawn edge
      for (std::size_t k = 0; k < house.Edges.size(); ++k)
      {
        const auto seg = house.Segment(int(k));
        const double dx = seg[1][0] - seg[0][0], dy = seg[1][1] - seg[0][1];
        const double t = std::clamp(
          ((image[0] - seg[0][0]) * dx + (image[1] - seg[0][1]) * dy) / (dx * dx + dy * dy), 0.0,
          1.0);
        best =
          std::min(best, std::hypot(image[0] - seg[0][0] - t * dx, image[1] - seg[0][1] - t * dy));
      }
      // the fit's curves are of order 3: their control points' warp approximates the curve's
      // (PerspectiveSymmetry.h, contract 3; measured: up to 0.1 px)
      EXPECT_LT(best, 0.2);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);

  symmetric->EstimateSymmetryDirectionOff();
  EXPECT_NE(monocle::testing::FailedUpdateError(symmetric).find("orthographic freedoms"),
    std::string::npos);
  symmetric->EstimateSymmetryDirectionOn();
  symmetric->FlipDepthOn();
  EXPECT_NE(monocle::testing::FailedUpdateError(symmetric).find("orthographic freedoms"),
    std::string::npos);
  symmetric->FlipDepthOff();
  symmetric->SetFocalLength(0);
  EXPECT_NE(monocle::testing::FailedUpdateError(symmetric).find("Camera:"), std::string::npos);
}
