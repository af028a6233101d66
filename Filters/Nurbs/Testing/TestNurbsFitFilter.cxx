// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkMonocleNurbsFit and vtkMonocleNurbsReader: traced edges of photos become curves
// within tolerance, the output arrays describe the curves exactly, files round-trip.
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleNurbsReader.h"
#include "vtkMonocleNurbsWriter.h"
#include "vtkMonocleSaliency.h"

#include "NurbsCurve.h"
#include "SharedData.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
// Curve c of a NurbsFit/NurbsReader output, rebuilt from its arrays.
monocle::NurbsCurve CurveOf(vtkPolyData* curves, vtkIdType c)
{
  auto* order = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray("Order"));
  auto* count = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray("NumberOfControlPoints"));
  auto* closed = vtkUnsignedCharArray::SafeDownCast(curves->GetCellData()->GetArray("Closed"));
  auto* knotOffset = vtkIdTypeArray::SafeDownCast(curves->GetCellData()->GetArray("KnotOffset"));
  auto* controlOffset =
    vtkIdTypeArray::SafeDownCast(curves->GetCellData()->GetArray("ControlPointOffset"));
  auto* knots = vtkDoubleArray::SafeDownCast(curves->GetFieldData()->GetArray("Knots"));
  auto* control = vtkDoubleArray::SafeDownCast(curves->GetFieldData()->GetArray("ControlPoints"));
  auto* weights = vtkDoubleArray::SafeDownCast(curves->GetFieldData()->GetArray("Weights"));
  EXPECT_TRUE(
    order && count && closed && knotOffset && controlOffset && knots && control && weights);
  const int d = order->GetValue(c), n = count->GetValue(c);
  std::vector<double> k, p, w;
  for (int i = 0; i < n + d; ++i)
    k.push_back(knots->GetValue(knotOffset->GetValue(c) + i));
  for (int i = 0; i < n; ++i)
  {
    const vtkIdType j = controlOffset->GetValue(c) + i;
    p.push_back(control->GetComponent(j, 0));
    p.push_back(control->GetComponent(j, 1));
    w.push_back(weights->GetValue(j));
  }
  return monocle::NurbsCurve(d, 2, k, p, w, closed->GetValue(c) != 0);
}

struct Pipeline
{
  vtkSmartPointer<vtkImageReader2> Reader;
  vtkNew<vtkMonocleSaliency> Saliency;
  vtkNew<vtkMonocleEdgeTracer> Tracer;
  vtkNew<vtkMonocleNurbsFit> Fit;
  explicit Pipeline(const std::string& photo)
  {
    this->Reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(photo.c_str()));
    this->Reader->SetFileName(photo.c_str());
    this->Saliency->SetInputConnection(this->Reader->GetOutputPort());
    this->Tracer->SetInputConnection(this->Saliency->GetOutputPort());
    this->Fit->SetInputConnection(this->Tracer->GetOutputPort());
  }
};
} // namespace

TEST(vtkMonocleNurbsFit, TracedEdgesBecomeCurvesWithinTolerance)
{
  Pipeline p(std::string(MONOCLE_DATA_DIR) + "/coffee.png");
  const double clicks[][2] = { { 300, 16 }, { 290, 381 }, { 290, 297 }, { 80, 169 }, { 478, 169 },
    { 400, 120 }, { 200, 124 }, { 405, 249 } };
  for (const auto& c : clicks)
    p.Tracer->AddSeedPoint(c[0], c[1]);
  p.Fit->SetTolerance(0.5);
  p.Fit->Update();
  vtkPolyData* edges = p.Tracer->GetOutput();
  vtkPolyData* curves = p.Fit->GetOutput(0);
  vtkPolyData* polygons = p.Fit->GetOutput(1);
  ASSERT_EQ(curves->GetNumberOfCells(), edges->GetNumberOfCells());
  EXPECT_EQ(p.Fit->GetNumberOfCurves(), edges->GetNumberOfCells());
  EXPECT_EQ(polygons->GetNumberOfCells(), edges->GetNumberOfCells());
  // the tracer's cell data is passed through
  ASSERT_NE(curves->GetCellData()->GetArray("SeedId"), nullptr);
  ASSERT_NE(curves->GetCellData()->GetArray("MeanSaliency"), nullptr);
  auto* maxError = vtkDoubleArray::SafeDownCast(curves->GetCellData()->GetArray("MaxError"));
  auto* count = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray("NumberOfControlPoints"));
  auto* curveError =
    vtkDoubleArray::SafeDownCast(curves->GetCellData()->GetArray("CurveToPolylineError"));
  auto* hausdorff = vtkDoubleArray::SafeDownCast(curves->GetCellData()->GetArray("HausdorffError"));
  ASSERT_TRUE(maxError && count && curveError && hausdorff);
  for (const char* name : { "NoiseLevel", "Fallback", "ToleranceBelowNoise" })
    EXPECT_NE(curves->GetCellData()->GetArray(name), nullptr) << name;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < curves->GetNumberOfCells(); ++c)
  {
    EXPECT_LE(maxError->GetValue(c), 0.5) << "curve " << c;
    // independently: every traced point is within the tolerance of the curve of the arrays
    const monocle::NurbsCurve curve = CurveOf(curves, c);
    edges->GetCellPoints(c, ids);
    double worst = 0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double x[3], d;
      edges->GetPoint(ids->GetId(k), x);
      curve.ClosestParameter(x, &d);
      worst = std::max(worst, d);
    }
    EXPECT_LE(worst, 0.5 + 1e-9) << "curve " << c;
    EXPECT_LT(count->GetValue(c), ids->GetNumberOfIds()) << "compact";
    // issue 20: the other half, curve → polyline, by dense sampling against every segment
    double away = 0;
    const double a = curve.GetFirstParameter(), b = curve.GetLastParameter();
    for (int k = 0; k <= 2000; ++k)
    {
      const auto q = curve.Point(a + (b - a) * k / 2000);
      double best = 1e300;
      for (vtkIdType i = 0; i + 1 < ids->GetNumberOfIds(); ++i)
      {
        double p0[3], p1[3];
        edges->GetPoint(ids->GetId(i), p0);
        edges->GetPoint(ids->GetId(i + 1), p1);
        const double dx = p1[0] - p0[0], dy = p1[1] - p0[1], l2 = dx * dx + dy * dy;
        const double t =
          l2 > 0 ? std::clamp(((q[0] - p0[0]) * dx + (q[1] - p0[1]) * dy) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(q[0] - p0[0] - t * dx, q[1] - p0[1] - t * dy));
      }
      away = std::max(away, best);
    }
    EXPECT_LE(away, 0.5 + 1e-9) << "curve " << c;
    EXPECT_LE(hausdorff->GetValue(c), 0.5) << "curve " << c;
    EXPECT_GE(curveError->GetValue(c), away - 1e-9) << "curve " << c;
  }
  for (const char* name : { "Parameter", "Tangent" })
    EXPECT_NE(curves->GetPointData()->GetArray(name), nullptr) << name;
}

// A disk's outline is traced closed and fitted closed, with no seam.
TEST(vtkMonocleNurbsFit, ClosedEdgeGivesAClosedCurve)
{
  vtkNew<vtkPolyData> circle;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> ids;
  for (int i = 0; i < 200; ++i)
  {
    const double t = 2 * M_PI * i / 200;
    ids.push_back(points->InsertNextPoint(50 + 30 * std::cos(t), 40 + 30 * std::sin(t), 2.0));
  }
  ids.push_back(ids.front()); // as the tracer closes a closed edge
  lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
  circle->SetPoints(points);
  circle->SetLines(lines);
  vtkNew<vtkMonocleNurbsFit> fit;
  fit->SetInputData(circle);
  fit->Update();
  vtkPolyData* out = fit->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), 1);
  EXPECT_EQ(
    vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("Closed"))->GetValue(0), 1);
  const monocle::NurbsCurve c = CurveOf(out, 0);
  EXPECT_TRUE(c.IsClosed());
  double a[4], b[4];
  c.Evaluate(c.GetFirstParameter(), 1, a);
  c.Evaluate(c.GetLastParameter() - 1e-12, 1, b);
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(a[k], b[k], 1e-6);
  double p[3];
  out->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[2], 2.0); // keeps its plane
}

TEST(vtkMonocleNurbsFit, OBJAndJSONFilesRoundTripThroughTheReader)
{
  Pipeline p(std::string(MONOCLE_DATA_DIR) + "/coffee.png");
  p.Tracer->AddSeedPoint(300, 16);
  p.Tracer->AddSeedPoint(290, 297);
  p.Fit->Update();
  const std::string dir = std::string(MONOCLE_TEST_OUTPUT_DIR);
  vtksys::SystemTools::MakeDirectory(dir);
  for (const char* name : { "/curves.obj", "/curves.json" })
  {
    const std::string file = dir + name;
    ASSERT_TRUE(std::string(name).find(".obj") != std::string::npos
        ? p.Fit->WriteOBJ(file.c_str())
        : p.Fit->WriteJSON(file.c_str()));
    vtkNew<vtkMonocleNurbsReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* back = reader->GetOutput();
    vtkPolyData* fitted = p.Fit->GetOutput();
    ASSERT_EQ(back->GetNumberOfCells(), fitted->GetNumberOfCells()) << name;
    ASSERT_EQ(back->GetNumberOfPoints(), fitted->GetNumberOfPoints()) << name;
    for (vtkIdType k = 0; k < back->GetNumberOfPoints(); ++k)
    {
      double a[3], b[3];
      back->GetPoint(k, a);
      fitted->GetPoint(k, b);
      ASSERT_EQ(a[0], b[0]) << name;
      ASSERT_EQ(a[1], b[1]) << name;
    }
  }
  // the writer rebuilds the exact curves from the fit's arrays
  for (const char* name : { "/written.obj", "/written.json" })
  {
    const std::string file = dir + name;
    vtkNew<vtkMonocleNurbsWriter> writer;
    writer->SetInputConnection(p.Fit->GetOutputPort());
    writer->SetFileName(file.c_str());
    ASSERT_EQ(writer->Write(), 1) << name;
    vtkNew<vtkMonocleNurbsReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    ASSERT_EQ(reader->GetOutput()->GetNumberOfPoints(), p.Fit->GetOutput()->GetNumberOfPoints());
    for (vtkIdType k = 0; k < reader->GetOutput()->GetNumberOfPoints(); k += 5)
    {
      double a[3], b[3];
      reader->GetOutput()->GetPoint(k, a);
      p.Fit->GetOutput()->GetPoint(k, b);
      ASSERT_EQ(a[0], b[0]) << name;
    }
  }
  // a writer given something else: a clear error
  {
    vtkNew<vtkPolyData> nothing;
    vtkNew<vtkMonocleNurbsWriter> writer;
    vtkNew<vtkTest::ErrorObserver> errors;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->SetInputData(nothing);
    writer->SetFileName((dir + "/nothing.obj").c_str());
    writer->Write();
    EXPECT_NE(errors->GetErrorMessage().find("no NURBS arrays"), std::string::npos);
  }
  // a malformed file: an error naming the line, empty outputs
  const std::string bad = dir + "/bad.obj";
  {
    std::ofstream out(bad);
    out << "v 0 0 0\ncstype bspline\ndeg 2\ncurv 0 1 1 9\n";
  }
  vtkNew<vtkMonocleNurbsReader> reader;
  vtkNew<vtkTest::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(bad.c_str());
  reader->Update();
  EXPECT_NE(errors->GetErrorMessage().find("line 4"), std::string::npos)
    << errors->GetErrorMessage();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkMonocleNurbsFit, DegeneratePolylinesAreReported)
{
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(5, 2, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType same[2] = { 0, 1 }, segment[2] = { 1, 2 };
  lines->InsertNextCell(2, same);
  lines->InsertNextCell(2, segment);
  data->SetPoints(points);
  data->SetLines(lines);
  vtkNew<vtkMonocleNurbsFit> fit;
  vtkNew<vtkTest::ErrorObserver> warnings;
  fit->AddObserver(vtkCommand::WarningEvent, warnings);
  fit->SetInputData(data);
  fit->Update();
  EXPECT_TRUE(warnings->GetWarning());
  EXPECT_EQ(fit->GetOutput()->GetNumberOfCells(), 1);
  auto* failed =
    vtkIdTypeArray::SafeDownCast(fit->GetOutput()->GetFieldData()->GetArray("FailedCellIds"));
  auto* reasons = vtkStringArray::SafeDownCast(
    fit->GetOutput()->GetFieldData()->GetAbstractArray("FailedCellReasons"));
  ASSERT_TRUE(failed && reasons);
  ASSERT_EQ(failed->GetNumberOfTuples(), 1);
  EXPECT_EQ(failed->GetValue(0), 0);
  EXPECT_NE(reasons->GetValue(0).find("two distinct points"), std::string::npos);
  // the segment: an order-2 straight line
  EXPECT_EQ(
    vtkIntArray::SafeDownCast(fit->GetOutput()->GetCellData()->GetArray("Order"))->GetValue(0), 2);
}

// The traced edges of the shared photos: every curve within tolerance; the control points
// against the paper's fixed count (figures in RESULTS.md).
TEST(vtkMonocleNurbsFit, SharedPhotosAgainstThePapersCount)
{
  std::vector<std::string> photos = { std::string(MONOCLE_DATA_DIR) + "/coffee.png" };
  for (const char* name : { "opencv_building.jpg", "opencv_box.png", "sklearn_china.jpg",
         "skimage_rocket.jpg", "opencv_home.jpg" })
  {
    const std::string path = monocle::testing::OpenPhoto(name); // bundled or shared
    if (!path.empty())
      photos.push_back(path);
  }
  for (const std::string& photo : photos)
  {
    Pipeline p(photo);
    p.Reader->Update();
    int dims[3];
    p.Reader->GetOutput()->GetDimensions(dims);
    for (int y = 10; y < dims[1] - 10; y += 37)
      for (int x = 10; x < dims[0] - 10; x += 41)
        p.Tracer->AddSeedPoint(x, y);
    long points = 0, tolerant = 0, paper = 0;
    double worstTolerant = 0, worstPaper = 0;
    int within = 0, curves = 0;
    for (int mode : { vtkMonocleNurbsFit::TOLERANCE, vtkMonocleNurbsFit::FIXED_COUNT })
    {
      p.Fit->SetFitMode(mode);
      p.Fit->Update();
      vtkPolyData* out = p.Fit->GetOutput();
      auto* maxError = vtkDoubleArray::SafeDownCast(out->GetCellData()->GetArray("MaxError"));
      auto* count =
        vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("NumberOfControlPoints"));
      for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
      {
        if (mode == vtkMonocleNurbsFit::TOLERANCE)
        {
          tolerant += count->GetValue(c);
          worstTolerant = std::max(worstTolerant, maxError->GetValue(c));
          within += maxError->GetValue(c) <= 0.5;
          ++curves;
        }
        else
        {
          paper += count->GetValue(c);
          worstPaper = std::max(worstPaper, maxError->GetValue(c));
        }
      }
    }
    points = p.Tracer->GetOutput()->GetNumberOfPoints();
    std::cout << photo << ": " << curves << " curves, " << points << " traced points; tolerance "
              << "mode " << tolerant << " control points (max error " << worstTolerant
              << " px), the paper's count " << paper << " (max error " << worstPaper << " px)\n";
    EXPECT_EQ(within, curves) << photo << ": 100 % within tolerance";
    EXPECT_GT(curves, 10) << photo;
  }
}

// Issue 20: a tolerance below the input's noise is said, never hidden: the curve is the order-2
// polygon of the dominant points (within the tolerance both ways, fewer points than the input),
// cell data Fallback = 1 and ToleranceBelowNoise = 1, and a warning names the cell; a smooth
// polyline in the same input is fitted as usual (Fallback = 0).
TEST(vtkMonocleNurbsFit, AToleranceBelowTheNoiseIsReported)
{
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> noisy, smooth;
  for (int i = 0; i < 200; ++i)
  {
    const double jitter = 0.3 * std::sin(12.9898 * i) * std::cos(78.233 * i); // ±0.3 px
    noisy.push_back(points->InsertNextPoint(i, 40 + 10 * std::sin(i / 20.0) + jitter, 0));
    smooth.push_back(points->InsertNextPoint(i, 100 + 10 * std::sin(i / 20.0), 0));
  }
  lines->InsertNextCell(vtkIdType(noisy.size()), noisy.data());
  lines->InsertNextCell(vtkIdType(smooth.size()), smooth.data());
  data->SetPoints(points);
  data->SetLines(lines);
  vtkNew<vtkMonocleNurbsFit> fit;
  vtkNew<vtkTest::ErrorObserver> warnings;
  fit->AddObserver(vtkCommand::WarningEvent, warnings);
  fit->SetInputData(data);
  fit->SetTolerance(0.02);
  fit->Update();
  vtkPolyData* out = fit->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), 2);
  auto* fallback = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("Fallback"));
  auto* below =
    vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("ToleranceBelowNoise"));
  auto* noise = vtkDoubleArray::SafeDownCast(out->GetCellData()->GetArray("NoiseLevel"));
  auto* hausdorff = vtkDoubleArray::SafeDownCast(out->GetCellData()->GetArray("HausdorffError"));
  auto* order = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("Order"));
  auto* count = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("NumberOfControlPoints"));
  ASSERT_TRUE(fallback && below && noise && hausdorff && order && count);
  EXPECT_EQ(fallback->GetValue(0), 1);
  EXPECT_EQ(below->GetValue(0), 1);
  EXPECT_GT(noise->GetValue(0), 0.02);
  EXPECT_EQ(order->GetValue(0), 2);
  EXPECT_LT(count->GetValue(0), 200);
  EXPECT_LE(hausdorff->GetValue(0), 0.02);
  EXPECT_TRUE(warnings->GetWarning());
  EXPECT_NE(warnings->GetWarningMessage().find("Fallback = 1"), std::string::npos)
    << warnings->GetWarningMessage();
  EXPECT_NE(warnings->GetWarningMessage().find("cell 0"), std::string::npos);
  EXPECT_EQ(fallback->GetValue(1), 0);
  EXPECT_EQ(below->GetValue(1), 0);
  EXPECT_EQ(order->GetValue(1), 3);
  EXPECT_LE(hausdorff->GetValue(1), 0.02);
  EXPECT_LT(count->GetValue(1), 50);
}

TEST(vtkMonocleNurbsFit, PrintSelf)
{
  vtkNew<vtkMonocleNurbsFit> fit;
  std::ostringstream os;
  fit->Print(os);
  for (const char* key : { "Order: 3", "Tolerance: 0.5", "FitMode: Tolerance",
         "Parameterization: ChordLength", "SamplesPerSpan: 10" })
    EXPECT_NE(os.str().find(key), std::string::npos) << key;
}
