// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkMonocleEdgeTracer: photo -> saliency -> traced edges and junctions, seeds from a
// point set and from the list, world coordinates, refused seeds, cell-data maps, bad input.
#include "PaperSettings.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleSaliency.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageChangeInformation.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
// A 200 × 160 image: a bright rectangle [40, 159] × [30, 119] on grey (corners are L junctions).
vtkNew<vtkImageData> Rectangle()
{
  vtkNew<vtkImageData> image;
  image->SetExtent(0, 199, 0, 159, 0, 0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < 160; ++j)
    for (int i = 0; i < 200; ++i)
      p[j * 200 + i] = (i >= 40 && i < 160 && j >= 30 && j < 120) ? 220 : 60;
  return image;
}
} // namespace

TEST(vtkMonocleEdgeTracer, RectangleSidesStopAtSharedCorners)
{
  auto image = Rectangle();
  vtkNew<vtkImageChangeInformation> moved; // world = (-10, 5) + 0.5 (i, j)
  moved->SetInputData(image);
  moved->SetOutputOrigin(-10.0, 5.0, 0.0);
  moved->SetOutputSpacing(0.5, 0.5, 1.0);
  vtkNew<vtkMonocleSaliency> saliency;
  monocle::testing::UsePaperSettings(saliency); // corners stop the sides
  saliency->SetInputConnection(moved->GetOutputPort());
  vtkNew<vtkMonocleEdgeTracer> tracer;
  monocle::testing::UsePaperSettings(tracer);
  tracer->SetInputConnection(saliency->GetOutputPort());
  // a coarse click near the bottom side (j = 29.5: world y = 19.75) and one near the left side
  tracer->AddSeedPoint(-10 + 0.5 * 100, 5 + 0.5 * 27);
  tracer->AddSeedPoint(-10 + 0.5 * 37, 5 + 0.5 * 70);
  // a click on the bottom side again, elsewhere: the same edge
  tracer->AddSeedPoint(-10 + 0.5 * 70, 5 + 0.5 * 32);
  tracer->Update();
  vtkPolyData* edges = tracer->GetOutput(0);
  vtkPolyData* junctions = tracer->GetOutput(1);
  ASSERT_EQ(edges->GetNumberOfCells(), 2);
  EXPECT_EQ(tracer->GetNumberOfRefusedSeeds(), 0);
  auto* seedEdges = vtkIdTypeArray::SafeDownCast(edges->GetFieldData()->GetArray("SeedEdgeIds"));
  ASSERT_NE(seedEdges, nullptr);
  EXPECT_EQ(seedEdges->GetValue(0), seedEdges->GetValue(2));
  EXPECT_NE(seedEdges->GetValue(0), seedEdges->GetValue(1));
  auto* seedIds = vtkIdTypeArray::SafeDownCast(edges->GetCellData()->GetArray("SeedId"));
  EXPECT_EQ(seedIds->GetValue(seedEdges->GetValue(0)), 0);
  EXPECT_EQ(seedIds->GetValue(seedEdges->GetValue(1)), 1);
  // the bottom side lies at world y = 5 + 0.5 · 29.5 and spans most of x ∈ [10, 70]
  vtkIdType n;
  const vtkIdType* ids;
  vtkNew<vtkIdList> cell;
  edges->GetCellPoints(seedEdges->GetValue(0), cell);
  ASSERT_GT(cell->GetNumberOfIds(), 100);
  double xmin = 1e9, xmax = -1e9;
  for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
  {
    double p[3];
    edges->GetPoint(cell->GetId(k), p);
    EXPECT_NEAR(p[1], 5 + 0.5 * 29.5, 0.5);
    xmin = std::min(xmin, p[0]);
    xmax = std::max(xmax, p[0]);
  }
  EXPECT_LT(xmin, 14.0);
  EXPECT_GT(xmax, 66.0);
  (void)n;
  (void)ids;
  // arrays
  for (const char* name : { "Tangent", "Saliency", "PixelIndex" })
    EXPECT_NE(edges->GetPointData()->GetArray(name), nullptr) << name;
  for (const char* name : { "SeedId", "Closed", "MeanSaliency", "StartJunction", "EndJunction" })
    EXPECT_NE(edges->GetCellData()->GetArray(name), nullptr) << name;
  auto* tangent = vtkFloatArray::SafeDownCast(edges->GetPointData()->GetArray("Tangent"));
  double t[3];
  tangent->GetTuple(cell->GetId(cell->GetNumberOfIds() / 2), t);
  EXPECT_NEAR(std::fabs(t[0]), 1.0, 0.05); // the bottom side is horizontal
  auto* pixel = vtkIntArray::SafeDownCast(edges->GetPointData()->GetArray("PixelIndex"));
  const int j = pixel->GetTypedComponent(cell->GetId(10), 1);
  EXPECT_TRUE(j == 29 || j == 30) << j;
  // the two sides meet at the bottom-left corner junction: one shared junction object
  auto* start = vtkIdTypeArray::SafeDownCast(edges->GetCellData()->GetArray("StartJunction"));
  auto* end = vtkIdTypeArray::SafeDownCast(edges->GetCellData()->GetArray("EndJunction"));
  const vtkIdType a = seedEdges->GetValue(0), b = seedEdges->GetValue(1);
  bool shared = false;
  for (vtkIdType ja : { start->GetValue(a), end->GetValue(a) })
    for (vtkIdType jb : { start->GetValue(b), end->GetValue(b) })
      shared = shared || (ja >= 0 && ja == jb);
  EXPECT_TRUE(shared);
  ASSERT_GE(junctions->GetNumberOfPoints(), 3);
  EXPECT_EQ(junctions->GetNumberOfVerts(), junctions->GetNumberOfPoints());
  auto* counts = vtkIntArray::SafeDownCast(junctions->GetPointData()->GetArray("NumberOfEdges"));
  auto* edgeIds = vtkIdTypeArray::SafeDownCast(junctions->GetPointData()->GetArray("EdgeIds"));
  ASSERT_TRUE(counts && edgeIds);
  bool twoEdges = false;
  for (vtkIdType k = 0; k < junctions->GetNumberOfPoints(); ++k)
  {
    double p[3];
    junctions->GetPoint(k, p);
    if (counts->GetValue(k) == 2)
    {
      twoEdges = true;
      // the bottom-left corner, world (-10 + 0.5·39.5, 5 + 0.5·29.5)
      EXPECT_NEAR(p[0], -10 + 0.5 * 39.5, 1.5);
      EXPECT_NEAR(p[1], 5 + 0.5 * 29.5, 1.5);
    }
  }
  EXPECT_TRUE(twoEdges);
}

TEST(vtkMonocleEdgeTracer, SeedsFromAPointSetAndRefusedSeeds)
{
  auto image = Rectangle();
  vtkNew<vtkMonocleSaliency> saliency;
  monocle::testing::UsePaperSettings(saliency); // corners stop the sides
  saliency->SetInputData(image);
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(100, 122, 0); // near the top side
  points->InsertNextPoint(100, 75, 0);  // the middle of the rectangle: nothing near
  points->InsertNextPoint(500, 75, 0);  // outside the image
  seeds->SetPoints(points);
  vtkNew<vtkMonocleEdgeTracer> tracer;
  monocle::testing::UsePaperSettings(tracer);
  tracer->SetInputConnection(saliency->GetOutputPort());
  tracer->SetSeedData(seeds);
  tracer->AddSeedPoint(162, 70); // the list comes after the point set: seed 3
  vtkNew<vtkTest::ErrorObserver> warnings;
  tracer->AddObserver(vtkCommand::WarningEvent, warnings);
  tracer->Update();
  EXPECT_EQ(tracer->GetNumberOfRefusedSeeds(), 2);
  EXPECT_TRUE(warnings->GetWarning());
  EXPECT_NE(warnings->GetWarningMessage().find("2 of 4 seeds were refused"), std::string::npos)
    << warnings->GetWarningMessage();
  vtkPolyData* edges = tracer->GetOutput();
  EXPECT_EQ(edges->GetNumberOfCells(), 2);
  auto* refused = vtkIdTypeArray::SafeDownCast(edges->GetFieldData()->GetArray("RefusedSeedIds"));
  auto* reasons =
    vtkStringArray::SafeDownCast(edges->GetFieldData()->GetAbstractArray("RefusedSeedReasons"));
  ASSERT_TRUE(refused && reasons);
  ASSERT_EQ(refused->GetNumberOfTuples(), 2);
  EXPECT_EQ(refused->GetValue(0), 1);
  EXPECT_EQ(refused->GetValue(1), 2);
  EXPECT_NE(reasons->GetValue(0).find("no salient edge"), std::string::npos);
  EXPECT_NE(reasons->GetValue(1).find("outside the image"), std::string::npos);
  auto* seedEdges = vtkIdTypeArray::SafeDownCast(edges->GetFieldData()->GetArray("SeedEdgeIds"));
  EXPECT_EQ(seedEdges->GetValue(1), -1);
  EXPECT_GE(seedEdges->GetValue(3), 0);
  // no seed at all: empty outputs, no error
  vtkNew<vtkMonocleEdgeTracer> idle;
  idle->SetInputConnection(saliency->GetOutputPort());
  idle->Update();
  EXPECT_EQ(idle->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(idle->GetOutput(1)->GetNumberOfPoints(), 0);
}

// Seeds with a CurveId point-data array: the seeds of one id are one curve, in point order (the
// second click, on the left side, is joined round the corner to the first, on the bottom side);
// a negative id is a one-click curve; a CurveId of two components is an error.
TEST(vtkMonocleEdgeTracer, SeedsWithCurveIdFormOneCurve)
{
  auto image = Rectangle();
  vtkNew<vtkMonocleSaliency> saliency;
  monocle::testing::UsePaperSettings(saliency); // corners stop the sides
  saliency->SetInputData(image);
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(100, 27, 0);  // bottom side (j = 29.5)
  points->InsertNextPoint(37, 70, 0);   // left side (i = 39.5)
  points->InsertNextPoint(100, 122, 0); // top side, a curve of its own
  seeds->SetPoints(points);
  vtkNew<vtkIntArray> ids;
  ids->SetName("CurveId");
  ids->InsertNextValue(4);
  ids->InsertNextValue(4);
  ids->InsertNextValue(-1);
  seeds->GetPointData()->AddArray(ids);
  vtkNew<vtkMonocleEdgeTracer> tracer;
  monocle::testing::UsePaperSettings(tracer);
  tracer->SetInputConnection(saliency->GetOutputPort());
  tracer->SetSeedData(seeds);
  tracer->Update();
  vtkPolyData* edges = tracer->GetOutput();
  ASSERT_EQ(edges->GetNumberOfCells(), 2);
  auto* curve = vtkIntArray::SafeDownCast(edges->GetCellData()->GetArray("CurveId"));
  ASSERT_TRUE(curve);
  EXPECT_EQ(curve->GetValue(0), 4);
  EXPECT_EQ(curve->GetValue(1), -1);
  auto* seedEdges = vtkIdTypeArray::SafeDownCast(edges->GetFieldData()->GetArray("SeedEdgeIds"));
  EXPECT_EQ(seedEdges->GetValue(0), 0);
  EXPECT_EQ(seedEdges->GetValue(1), 0);
  EXPECT_EQ(seedEdges->GetValue(2), 1);
  // the curve runs along the bottom side and up the left side
  vtkNew<vtkIdList> cell;
  edges->GetCellPoints(0, cell);
  bool bottom = false, left = false;
  for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
  {
    double p[3];
    edges->GetPoint(cell->GetId(k), p);
    bottom = bottom || (std::fabs(p[1] - 29.5) < 1.0 && p[0] > 60 && p[0] < 140);
    left = left || (std::fabs(p[0] - 39.5) < 1.0 && p[1] > 50 && p[1] < 100);
  }
  EXPECT_TRUE(bottom && left);
  // a CurveId of two components is refused with an error
  vtkNew<vtkIntArray> wide;
  wide->SetName("CurveId");
  wide->SetNumberOfComponents(2);
  wide->SetNumberOfTuples(3);
  wide->FillValue(0);
  seeds->GetPointData()->RemoveArray("CurveId");
  seeds->GetPointData()->AddArray(wide);
  seeds->Modified();
  vtkNew<vtkTest::ErrorObserver> errors;
  tracer->AddObserver(vtkCommand::ErrorEvent, errors);
  tracer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  tracer->Update();
  EXPECT_TRUE(errors->GetError());
  EXPECT_NE(errors->GetErrorMessage().find("CurveId"), std::string::npos);
}

// The seed clicks (x y z: what ParaView's poly-line widget sets) come after the point set and the
// list; clicks sharing a CurveId are one curve, a click beyond the CurveId list is a curve of its
// own; their z is ignored; the API keeps placed clicks when the count grows (ParaView sets the
// count, then each click).
TEST(vtkMonocleEdgeTracer, SeedClicksWithCurveIds)
{
  auto image = Rectangle();
  vtkNew<vtkMonocleSaliency> saliency;
  monocle::testing::UsePaperSettings(saliency); // corners stop the sides
  saliency->SetInputData(image);
  vtkNew<vtkMonocleEdgeTracer> tracer;
  monocle::testing::UsePaperSettings(tracer);
  tracer->SetInputConnection(saliency->GetOutputPort());
  tracer->AddSeedPoint(162, 70); // the list: seed 0, the right side
  tracer->SetNumberOfSeedClicks(2);
  tracer->SetSeedClick(0, 100, 27, 5.0);  // bottom side (j = 29.5), z ignored
  tracer->SetSeedClick(1, 37, 70, 0.0);   // left side (i = 39.5), joined round the corner
  tracer->SetSeedClick(2, 100, 122, 0.0); // beyond the count: extends it; top side
  ASSERT_EQ(tracer->GetNumberOfSeedClicks(), 3);
  tracer->SetNumberOfSeedClickCurveIds(2);
  tracer->SetSeedClickCurveId(0, 4);
  tracer->SetSeedClickCurveId(1, 4); // the third click has no CurveId: a curve of its own
  tracer->Update();
  EXPECT_EQ(tracer->GetNumberOfRefusedSeeds(), 0);
  vtkPolyData* edges = tracer->GetOutput();
  ASSERT_EQ(edges->GetNumberOfCells(), 3);
  auto* seedEdges = vtkIdTypeArray::SafeDownCast(edges->GetFieldData()->GetArray("SeedEdgeIds"));
  ASSERT_TRUE(seedEdges);
  ASSERT_EQ(seedEdges->GetNumberOfTuples(), 4); // the list's seed, then the three clicks
  EXPECT_EQ(seedEdges->GetValue(1), seedEdges->GetValue(2)); // one curve of two clicks
  EXPECT_NE(seedEdges->GetValue(0), seedEdges->GetValue(1));
  EXPECT_NE(seedEdges->GetValue(3), seedEdges->GetValue(1));
  auto* curve = vtkIntArray::SafeDownCast(edges->GetCellData()->GetArray("CurveId"));
  ASSERT_TRUE(curve);
  EXPECT_EQ(curve->GetValue(seedEdges->GetValue(0)), -1);
  EXPECT_EQ(curve->GetValue(seedEdges->GetValue(1)), 4);
  EXPECT_EQ(curve->GetValue(seedEdges->GetValue(3)), -1);
  // each click's edge passes within a pixel of the side it was put near
  const double sides[4][2] = { { 159.5, -1 }, { -1, 29.5 }, { 39.5, -1 }, { -1, 119.5 } };
  for (int s = 0; s < 4; ++s)
  {
    vtkNew<vtkIdList> cell;
    edges->GetCellPoints(seedEdges->GetValue(s), cell);
    double nearest = 1e9;
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      double p[3];
      edges->GetPoint(cell->GetId(k), p);
      nearest = std::min(
        nearest, sides[s][0] >= 0 ? std::fabs(p[0] - sides[s][0]) : std::fabs(p[1] - sides[s][1]));
      EXPECT_EQ(p[2], 0.0); // the click's z is not the edge's
    }
    EXPECT_LT(nearest, 1.0) << "seed " << s;
  }
  double xyz[3];
  tracer->GetSeedClick(0, xyz);
  EXPECT_EQ(xyz[0], 100);
  EXPECT_EQ(xyz[2], 5.0);
  EXPECT_EQ(tracer->GetSeedClickCurveId(1), 4);
  EXPECT_EQ(tracer->GetSeedClickCurveId(2), -1);
  // ParaView sets the count, then every click: the clicks already placed stay
  tracer->SetNumberOfSeedClicks(4);
  tracer->GetSeedClick(2, xyz);
  EXPECT_EQ(xyz[1], 122);
  tracer->GetSeedClick(3, xyz);
  EXPECT_EQ(xyz[0], 0.0);
  vtkNew<vtkTest::ErrorObserver> errors;
  tracer->AddObserver(vtkCommand::ErrorEvent, errors);
  tracer->GetSeedClick(9, xyz);
  EXPECT_TRUE(errors->GetError());
  errors->Clear();
  tracer->SetSeedClick(-1, 0, 0, 0);
  EXPECT_NE(errors->GetErrorMessage().find("negative index"), std::string::npos);
  EXPECT_EQ(tracer->GetNumberOfSeedClicks(), 4);
  tracer->SetNumberOfSeedClicks(0);
  tracer->SetNumberOfSeedClickCurveIds(0);
  EXPECT_EQ(tracer->GetNumberOfSeedClicks(), 0);
  EXPECT_EQ(tracer->GetNumberOfSeedClickCurveIds(), 0);
}

// Cell-data saliency (as for ParaView's GDAL photos) gives the same edges, at the cell centres.
TEST(vtkMonocleEdgeTracer, CellDataSaliency)
{
  auto image = Rectangle();
  vtkNew<vtkMonocleSaliency> saliency;
  saliency->SetInputData(image);
  saliency->Update();
  vtkNew<vtkImageData> cells;
  cells->SetExtent(0, 200, 0, 160, 0, 0);
  cells->SetOrigin(-0.5, -0.5, 0);
  cells->GetCellData()->ShallowCopy(saliency->GetOutput()->GetPointData());
  vtkNew<vtkMonocleEdgeTracer> a, b;
  a->SetInputConnection(saliency->GetOutputPort());
  b->SetInputData(cells);
  for (auto* t : { a.Get(), b.Get() })
  {
    t->AddSeedPoint(100, 27);
    t->Update();
  }
  ASSERT_EQ(a->GetOutput()->GetNumberOfPoints(), b->GetOutput()->GetNumberOfPoints());
  ASSERT_GT(a->GetOutput()->GetNumberOfPoints(), 100);
  for (vtkIdType k = 0; k < a->GetOutput()->GetNumberOfPoints(); k += 7)
  {
    double p[3], q[3];
    a->GetOutput()->GetPoint(k, p);
    b->GetOutput()->GetPoint(k, q);
    EXPECT_NEAR(p[0], q[0], 1e-9);
    EXPECT_NEAR(p[1], q[1], 1e-9);
  }
}

TEST(vtkMonocleEdgeTracer, BadInput)
{
  vtkNew<vtkImageData> photo; // not a saliency image
  photo->SetExtent(0, 9, 0, 9, 0, 0);
  photo->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkNew<vtkMonocleEdgeTracer> tracer;
  vtkNew<vtkTest::ErrorObserver> errors;
  tracer->AddObserver(vtkCommand::ErrorEvent, errors);
  tracer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  tracer->SetInputData(photo);
  tracer->AddSeedPoint(5, 5);
  tracer->Update();
  EXPECT_NE(
    errors->GetErrorMessage().find("connect the output of vtkMonocleSaliency"), std::string::npos)
    << errors->GetErrorMessage();
  EXPECT_EQ(tracer->GetOutput()->GetNumberOfPoints(), 0);

  vtkNew<vtkImageData> volume;
  volume->SetExtent(0, 9, 0, 9, 0, 2);
  for (const char* name : { "CurveSaliency", "Lambda1", "Orientation", "JunctionSaliency" })
  {
    vtkNew<vtkFloatArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(300);
    a->Fill(0);
    volume->GetPointData()->AddArray(a);
  }
  vtkNew<vtkTest::ErrorObserver> errors3d;
  vtkNew<vtkMonocleEdgeTracer> tracer3d;
  tracer3d->AddObserver(vtkCommand::ErrorEvent, errors3d);
  tracer3d->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors3d);
  tracer3d->SetInputData(volume);
  tracer3d->Update();
  EXPECT_NE(errors3d->GetErrorMessage().find("3-D"), std::string::npos);

  double xy[2];
  vtkNew<vtkTest::ErrorObserver> errorsSeed;
  tracer->AddObserver(vtkCommand::ErrorEvent, errorsSeed);
  tracer->GetSeedPoint(7, xy);
  EXPECT_TRUE(errorsSeed->GetError());
  const double list[4] = { 1, 2, 3, 4 };
  tracer->SetSeedPoints(list, 2);
  EXPECT_EQ(tracer->GetNumberOfSeedPoints(), 2);
  tracer->GetSeedPoint(1, xy);
  EXPECT_EQ(xy[0], 3);
  tracer->RemoveAllSeedPoints();
  EXPECT_EQ(tracer->GetNumberOfSeedPoints(), 0);
}
