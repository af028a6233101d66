// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkMonocleGeneralizedCylinder (§4.1): labelled exact projections of known tilted
// cylinders, through vtkMonocleNurbsFit, become two parts with the right tilt, radius, normals
// and texture coordinates; mislabelled input fails with a clear error.
#include "vtkMonocleGeneralizedCylinder.h"

#include "FailedUpdate.h"
#include "LabelledCurves.h"
#include "vtkMonocleNurbsFit.h"

#include "GeneralizedCylinderTruth.h"
#include "Labels.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace
{
// Labelled curves (cell data Label, PartId) and the NURBS fit → generalized cylinder pipeline
// on them.
struct Pipeline : monocle::testing::LabelledCurves
{
  vtkNew<vtkMonocleNurbsFit> Fit;
  vtkNew<vtkMonocleGeneralizedCylinder> Cylinder;

  Pipeline()
  {
    this->Fit->SetInputData(this->Curves);
    this->Fit->SetTolerance(0.05);
    this->Cylinder->SetInputConnection(this->Fit->GetOutputPort(0));
  }

  // the exact projection of a cylinder of radius r (GeneralizedCylinderTruth.h): its two limbs
  // (201 points each) and, with withRim, its far rim (180 points, closed)
  void AddCylinder(
    int part, double x0, double y0, double elevation, double length, double r, bool withRim = true)
  {
    const auto gc = monocle::testing::ProjectStraightGeneralizedCylinder(
      x0, y0, elevation, length, [r](double) { return r; }, 200, 180);
    this->AddCurve(gc.Upper, false, monocle::LimbEdge, part);
    this->AddCurve(gc.Lower, false, monocle::LimbEdge, part);
    if (withRim)
    {
      this->AddCurve(gc.Rim, true, monocle::CrossSection, part);
    }
  }
};

// Two separate tilted parts, an unlabelled curve and a 300 × 300 photo.
struct Scene : Pipeline
{
  vtkNew<vtkImageData> Photo;

  explicit Scene(bool secondRim = true)
  {
    this->AddCylinder(0, 50, 100, 30 * M_PI / 180, 100, 10);
    this->AddCylinder(1, 50, 200, 45 * M_PI / 180, 120, 15, secondRim);
    this->AddCurve({ 10, 10, 20, 15 }, false, monocle::Unlabelled, 0); // ignored
    this->Photo->SetDimensions(300, 300, 1);
    this->Photo->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  }
};
} // namespace

TEST(GeneralizedCylinderFilter, TwoTiltedPartsWithNormalsAndTexture)
{
  Scene scene;
  scene.Cylinder->SetInputData(1, scene.Photo);
  scene.Cylinder->SetRingResolution(24);
  ASSERT_EQ(scene.Cylinder->GetExecutive()->Update(), 1);
  vtkPolyData* out = scene.Cylinder->GetOutput();
  ASSERT_GT(out->GetNumberOfPolys(), 100);

  auto* tilt = out->GetFieldData()->GetArray("Tilt");
  ASSERT_TRUE(tilt);
  ASSERT_EQ(tilt->GetNumberOfTuples(), 2);
  EXPECT_NEAR(tilt->GetComponent(0, 0), 60.0, 1.0); // 30° out of the image plane
  EXPECT_NEAR(tilt->GetComponent(1, 0), 45.0, 1.0);

  auto* radii = out->GetFieldData()->GetArray("Radii");
  auto* axisPart = out->GetFieldData()->GetArray("AxisPartId");
  auto* axis = out->GetFieldData()->GetArray("Axis");
  ASSERT_TRUE(radii && axisPart && axis);
  ASSERT_EQ(axis->GetNumberOfComponents(), 3);
  ASSERT_EQ(radii->GetNumberOfTuples(), axis->GetNumberOfTuples());
  std::vector<double> r0, r1;
  for (vtkIdType i = 0; i < radii->GetNumberOfTuples(); ++i)
  {
    (axisPart->GetComponent(i, 0) == 0 ? r0 : r1).push_back(radii->GetComponent(i, 0));
  }
  ASSERT_FALSE(r0.empty());
  ASSERT_FALSE(r1.empty());
  std::nth_element(r0.begin(), r0.begin() + r0.size() / 2, r0.end());
  std::nth_element(r1.begin(), r1.begin() + r1.size() / 2, r1.end());
  EXPECT_NEAR(r0[r0.size() / 2], 10.0, 0.1);
  EXPECT_NEAR(r1[r1.size() / 2], 15.0, 0.15);

  std::set<int> partIds;
  auto* cellPart = out->GetCellData()->GetArray(monocle::PartIdArrayName);
  ASSERT_TRUE(cellPart);
  for (vtkIdType c = 0; c < cellPart->GetNumberOfTuples(); ++c)
  {
    partIds.insert(int(cellPart->GetComponent(c, 0)));
  }
  EXPECT_EQ(partIds, (std::set<int>{ 0, 1 }));

  // normals: unit; on the side of part 0 they point away from the axis (the nearest axis point)
  auto* normals = out->GetPointData()->GetNormals();
  auto* tcoords = out->GetPointData()->GetTCoords();
  ASSERT_TRUE(normals && tcoords);
  int outward = 0, sides = 0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double x[3], n[3];
    out->GetPoint(p, x);
    normals->GetTuple(p, n);
    ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-4);
    // orthographic texture: the vertex's image position, pixel centres at (i + 0.5) / 300
    EXPECT_NEAR(tcoords->GetComponent(p, 0), (x[0] + 0.5) / 300, 1e-5);
    EXPECT_NEAR(tcoords->GetComponent(p, 1), (x[1] + 0.5) / 300, 1e-5);
    if (std::fabs(x[1] - 100) < 20 && p < out->GetNumberOfPoints() / 2)
    {
      double best = 1e300, d[3] = { 0, 0, 0 };
      for (vtkIdType i = 0; i < axis->GetNumberOfTuples(); ++i)
      {
        if (axisPart->GetComponent(i, 0) != 0)
        {
          continue;
        }
        double a[3];
        axis->GetTuple(i, a);
        const double e = std::hypot(x[0] - a[0], x[1] - a[1], x[2] - a[2]);
        if (e < best)
        {
          best = e;
          d[0] = x[0] - a[0];
          d[1] = x[1] - a[1];
          d[2] = x[2] - a[2];
        }
      }
      if (best > 5) // a side vertex, not a cap's hub
      {
        ++sides;
        outward += (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) > 0;
      }
    }
  }
  ASSERT_GT(sides, 100);
  EXPECT_GT(outward, 0.95 * sides);

  // capping off: fewer cells, no texture without a photo
  vtkNew<vtkMonocleGeneralizedCylinder> open;
  open->SetInputConnection(scene.Fit->GetOutputPort(0));
  open->SetRingResolution(24);
  open->CappingOff();
  ASSERT_EQ(open->GetExecutive()->Update(), 1);
  EXPECT_EQ(open->GetOutput()->GetNumberOfPolys(), out->GetNumberOfPolys() - 4 * 24);
  EXPECT_EQ(open->GetOutput()->GetPointData()->GetTCoords(), nullptr);

  // FlipDepth mirrors the depth of the axis about its first point
  vtkNew<vtkMonocleGeneralizedCylinder> flipped;
  flipped->SetInputConnection(scene.Fit->GetOutputPort(0));
  flipped->FlipDepthOn();
  ASSERT_EQ(flipped->GetExecutive()->Update(), 1);
  auto* flippedAxis = flipped->GetOutput()->GetFieldData()->GetArray("Axis");
  const vtkIdType last = r0.size() - 1;
  EXPECT_NEAR(flippedAxis->GetComponent(last, 2), -axis->GetComponent(last, 2), 1e-6);
  EXPECT_GT(std::fabs(axis->GetComponent(last, 2)), 10.0);
}

namespace
{
std::string ErrorOf(vtkMonocleGeneralizedCylinder* cylinder)
{
  return monocle::testing::FailedUpdateError(cylinder);
}
} // namespace

TEST(GeneralizedCylinderFilter, InconsistentLabelsFailClearly)
{
  {
    Scene scene(false); // part 1 has no cross-section
    EXPECT_NE(ErrorOf(scene.Cylinder).find("Part 1 has 2 limb edges and 0 cross-sections"),
      std::string::npos);
  }
  {
    Scene scene;
    vtkIntArray::SafeDownCast(scene.Curves->GetCellData()->GetArray("Label"))->SetValue(2, 9);
    scene.Curves->Modified();
    EXPECT_NE(ErrorOf(scene.Cylinder).find("Label 9"), std::string::npos);
  }
  {
    Scene scene;
    scene.Curves->GetCellData()->RemoveArray("Label");
    scene.Curves->Modified();
    EXPECT_NE(ErrorOf(scene.Cylinder).find("no cell data 'Label'"), std::string::npos);
  }
  {
    // limbs that do not overlap: the second limb of part 0 moved far to the right
    Scene scene;
    for (vtkIdType i = 201; i < 402; ++i)
    {
      double x[3];
      scene.Curves->GetPoint(i, x);
      x[0] += 1000;
      scene.Curves->GetPoints()->SetPoint(i, x);
    }
    scene.Curves->Modified();
    EXPECT_NE(ErrorOf(scene.Cylinder).find("Part 0"), std::string::npos);
  }
}

TEST(GeneralizedCylinderFilter, CellsWoundWithTheirNormals)
{
  Scene scene;
  ASSERT_EQ(scene.Cylinder->GetExecutive()->Update(), 1);
  vtkPolyData* out = scene.Cylinder->GetOutput();
  auto* normals = out->GetPointData()->GetNormals();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, ids);
    double a[3], b[3], d[3], n[3];
    out->GetPoint(ids->GetId(0), a);
    out->GetPoint(ids->GetId(1), b);
    out->GetPoint(ids->GetId(2), d);
    normals->GetTuple(ids->GetId(1), n);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { d[0] - b[0], d[1] - b[1], d[2] - b[2] };
    const double g[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
      u[0] * w[1] - u[1] * w[0] };
    ASSERT_GT(g[0] * n[0] + g[1] * n[1] + g[2] * n[2], 0) << "cell " << c;
  }
}

namespace
{
// z of the first and last axis point of each part
std::vector<std::array<double, 2>> AxisEndDepths(vtkPolyData* out)
{
  auto* axis = out->GetFieldData()->GetArray("Axis");
  auto* axisPart = out->GetFieldData()->GetArray("AxisPartId");
  std::vector<std::array<double, 2>> ends;
  for (vtkIdType i = 0; i < axis->GetNumberOfTuples(); ++i)
  {
    const size_t part = size_t(axisPart->GetComponent(i, 0));
    if (ends.size() <= part)
    {
      ends.resize(part + 1, { axis->GetComponent(i, 2), 0 });
    }
    ends[part][1] = axis->GetComponent(i, 2);
  }
  return ends;
}

// A body (part 0, tilted 30°) and a second part continuing it in the image from where it ends.
struct TwoParts : Pipeline
{
  TwoParts()
  {
    this->AddCylinder(0, 50, 100, 30 * M_PI / 180, 100, 10);
    this->AddCylinder(1, 50 + 100 * std::cos(30 * M_PI / 180) + 2, 100, 45 * M_PI / 180, 60, 5);
  }
};
} // namespace

TEST(GeneralizedCylinderFilter, AttachedPartJoinsItsParentInDepth)
{
  TwoParts scene;
  ASSERT_EQ(scene.Cylinder->GetExecutive()->Update(), 1);
  const auto free = AxisEndDepths(scene.Cylinder->GetOutput());
  ASSERT_EQ(free.size(), 2u);
  EXPECT_EQ(free[1][0], 0.0); // unattached: each part at DepthOffset
  ASSERT_GT(std::fabs(free[0][1]), 20.0);

  scene.Cylinder->AddAttachment(1, 0);
  EXPECT_EQ(scene.Cylinder->GetNumberOfAttachments(), 1);
  ASSERT_EQ(scene.Cylinder->GetExecutive()->Update(), 1);
  const auto joined = AxisEndDepths(scene.Cylinder->GetOutput());
  // the joint: the child's first axis point at the depth of the parent's nearest axis point
  EXPECT_NEAR(joined[1][0], joined[0][1], 0.5);
  EXPECT_EQ(joined[0][0], free[0][0]); // the parent did not move
  // the child moved rigidly in depth
  EXPECT_NEAR(joined[1][1] - joined[1][0], free[1][1] - free[1][0], 1e-9);

  // the same relation as field data on the curves, passed through the NURBS fit
  scene.Cylinder->RemoveAllAttachments();
  vtkNew<vtkIntArray> relation;
  relation->SetName(monocle::AttachmentsArrayName);
  relation->SetNumberOfComponents(2);
  relation->InsertNextTuple2(1, 0);
  scene.Curves->GetFieldData()->AddArray(relation);
  scene.Curves->Modified();
  ASSERT_EQ(scene.Cylinder->GetExecutive()->Update(), 1);
  EXPECT_NEAR(AxisEndDepths(scene.Cylinder->GetOutput())[1][0], joined[1][0], 1e-9);
}

TEST(GeneralizedCylinderFilter, BadPartGraphsFailClearly)
{
  {
    TwoParts scene;
    scene.Cylinder->AddAttachment(1, 0);
    scene.Cylinder->AddAttachment(0, 1);
    EXPECT_NE(ErrorOf(scene.Cylinder).find("cycle"), std::string::npos);
  }
  {
    TwoParts scene;
    scene.Cylinder->AddAttachment(1, 7);
    EXPECT_NE(ErrorOf(scene.Cylinder).find("part 7, which has no curves"), std::string::npos);
  }
  {
    TwoParts scene;
    scene.Cylinder->AddAttachment(1, 1);
    EXPECT_NE(ErrorOf(scene.Cylinder).find("attached to itself"), std::string::npos);
  }
}

TEST(GeneralizedCylinderFilter, MirrorBackTextureUsesTheFrontCounterpart)
{
  Scene scene;
  scene.Cylinder->SetInputData(1, scene.Photo);
  scene.Cylinder->SetRingResolution(24);
  scene.Cylinder->CappingOff();
  ASSERT_EQ(scene.Cylinder->GetExecutive()->Update(), 1);
  vtkNew<vtkPolyData> plain;
  plain->DeepCopy(scene.Cylinder->GetOutput());
  scene.Cylinder->MirrorBackTextureOn();
  ASSERT_EQ(scene.Cylinder->GetExecutive()->Update(), 1);
  vtkPolyData* mirrored = scene.Cylinder->GetOutput();
  ASSERT_EQ(mirrored->GetNumberOfPoints(), plain->GetNumberOfPoints());
  auto* normals = mirrored->GetPointData()->GetNormals();
  auto* before = plain->GetPointData()->GetTCoords();
  auto* after = mirrored->GetPointData()->GetTCoords();
  const int R = 24;
  // without caps the points are the parts' rings, R vertices each, one after the other
  int back = 0, moved = 0;
  for (vtkIdType p = 0; p < mirrored->GetNumberOfPoints(); ++p)
  {
    const vtkIdType ring = p / R, j = p % R, mirror = ring * R + (R - 1 - j);
    const bool isBack = normals->GetComponent(p, 2) < 0 && normals->GetComponent(mirror, 2) > 0;
    for (int c = 0; c < 2; ++c)
    {
      // back vertices: the mirror's own (unmirrored) texture; the others unchanged
      EXPECT_DOUBLE_EQ(after->GetComponent(p, c), before->GetComponent(isBack ? mirror : p, c));
    }
    back += isBack;
    moved += std::fabs(after->GetComponent(p, 0) - before->GetComponent(p, 0)) > 1e-6;
  }
  EXPECT_GT(back, mirrored->GetNumberOfPoints() / 4); // about half the side faces away
  EXPECT_GT(moved, back / 2); // tilted parts: the mirror is elsewhere in the photo
}

// Issue 17 through the filter: a standing cylinder (axis 15° out of the image plane) with its
// rim and base both traced whole. The depth sign is a tie's default: field data DepthEvidence 2
// (monocle::GeneralizedCylinderDepth::UpperSectionFaces), a warning naming FlipDepth, the rim
// (upper) nearer; a part with one rim reports 0 and AxisPlaneAssumed 1. FlipDepth turns it over.
TEST(GeneralizedCylinderFilter, TwoWholeEndsReportTheDepthChoice)
{
  Pipeline p;
  const double e = 15 * M_PI / 180;
  const double origin[3] = { 100, 50, 0 }, u[3] = { 0, std::cos(e), std::sin(e) },
               v[3] = { 1, 0, 0 };
  const auto tube = monocle::testing::ProjectPlanarTube(
    origin, u, v, 100, [](double) { return 0.0; }, [](double) { return 0.0; }, 20, 200, 180);
  p.AddCurve(tube.Upper, false, monocle::LimbEdge, 0);
  p.AddCurve(tube.Lower, false, monocle::LimbEdge, 0);
  p.AddCurve(tube.Base, true, monocle::CrossSection, 0);
  p.AddCurve(tube.Rim, true, monocle::CrossSection, 0);
  p.AddCylinder(1, 50, 200, 30 * M_PI / 180, 100, 10);
  vtkNew<vtkTest::ErrorObserver> warnings;
  p.Cylinder->AddObserver(vtkCommand::WarningEvent, warnings);
  ASSERT_EQ(p.Cylinder->GetExecutive()->Update(), 1);
  EXPECT_NE(warnings->GetWarningMessage().find("Part 0: both cross-sections"), std::string::npos)
    << warnings->GetWarningMessage();
  EXPECT_NE(warnings->GetWarningMessage().find("FlipDepth"), std::string::npos);
  vtkFieldData* field = p.Cylinder->GetOutput()->GetFieldData();
  auto* evidence = field->GetArray("DepthEvidence");
  auto* assumed = field->GetArray("AxisPlaneAssumed");
  auto* axis = field->GetArray("Axis");
  auto* axisPart = field->GetArray("AxisPartId");
  ASSERT_TRUE(evidence && assumed && axis && axisPart);
  ASSERT_EQ(evidence->GetNumberOfTuples(), 2);
  EXPECT_EQ(evidence->GetComponent(0, 0), 2);
  EXPECT_EQ(evidence->GetComponent(1, 0), 0);
  EXPECT_EQ(assumed->GetComponent(1, 0), 1);
  // part 0's axis: the upper end (larger y) nearer
  const auto endsOfPart0 = [&]
  {
    vtkIdType first = -1, last = -1;
    for (vtkIdType i = 0; i < axisPart->GetNumberOfTuples(); ++i)
    {
      if (axisPart->GetComponent(i, 0) == 0)
      {
        first = first < 0 ? i : first;
        last = i;
      }
    }
    const bool firstUpper = axis->GetComponent(first, 1) > axis->GetComponent(last, 1);
    const vtkIdType upper = firstUpper ? first : last, lower = firstUpper ? last : first;
    return axis->GetComponent(upper, 2) - axis->GetComponent(lower, 2);
  };
  const double rise = endsOfPart0();
  EXPECT_NEAR(rise, 100 * std::sin(e), 0.5);
  p.Cylinder->FlipDepthOn();
  ASSERT_EQ(p.Cylinder->GetExecutive()->Update(), 1);
  field = p.Cylinder->GetOutput()->GetFieldData();
  axis = field->GetArray("Axis");
  axisPart = field->GetArray("AxisPartId");
  EXPECT_NEAR(endsOfPart0(), -rise, 1e-6);
}
