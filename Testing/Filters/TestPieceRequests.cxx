// SPDX-License-Identifier: BSD-3-Clause
// Piece requests, UpdatePiece(p, n, ghost), as ParaView and pvserver on n ranks ask: the saliency
// of piece p equals that part of the whole-image field (its voting margin, or the whole photo for
// the hysteresis, are asked from upstream by extent), also from a reader that cannot split its
// image (ParaView's GDAL reader gives nothing on pieces > 0 when asked for a piece, and its rows
// top first: they are flipped into the image frame); the serial
// filters (tracing, NURBS fit) gather: piece 0 is the whole result, the others are empty.
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSaliency.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageAlgorithm.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace
{
const std::string Coffee = std::string(MONOCLE_DATA_DIR) + "/coffee.png";

// A source that, like ParaView's GDAL reader, gives a cell-data photo and cannot split it: no
// CAN_PRODUCE_SUB_EXTENT, so the executive does not run it for a piece > 0 of a piece request.
class WholeImageSource : public vtkImageAlgorithm
{
public:
  static WholeImageSource* New();
  vtkTypeMacro(WholeImageSource, vtkImageAlgorithm);
  vtkSmartPointer<vtkImageData> Image;

protected:
  WholeImageSource() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(
    vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    out->GetInformationObject(0)->Set(
      vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Image->GetExtent(), 6);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkImageData::GetData(out)->ShallowCopy(this->Image);
    return 1;
  }
};
vtkStandardNewMacro(WholeImageSource);

// coffee.png as ParaView's GDAL raster reader gives it: one cell per pixel, the photo's top row
// first (y down), and the field array MAP_PROJECTION that reader adds.
vtkSmartPointer<vtkImageData> GdalPhoto()
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(Coffee.c_str());
  reader->Update();
  vtkDataArray* rgb = reader->GetOutput()->GetPointData()->GetScalars();
  auto rows = vtkSmartPointer<vtkDataArray>::Take(rgb->NewInstance());
  rows->SetName("Elevation");
  rows->SetNumberOfComponents(rgb->GetNumberOfComponents());
  rows->SetNumberOfTuples(rgb->GetNumberOfTuples());
  for (vtkIdType j = 0; j < 400; ++j)
    for (vtkIdType i = 0; i < 600; ++i)
      rows->SetTuple(j * 600 + i, (399 - j) * 600 + i, rgb);
  auto cells = vtkSmartPointer<vtkImageData>::New();
  cells->SetExtent(0, 600, 0, 400, 0, 0);
  cells->GetCellData()->SetScalars(rows);
  vtkNew<vtkStringArray> projection;
  projection->SetName("MAP_PROJECTION");
  projection->InsertNextValue("");
  cells->GetFieldData()->AddArray(projection);
  return cells;
}

// The extent of piece p of n with `ghost` levels, as the executive splits it.
void Piece(const int whole[6], int p, int n, int ghost, int ext[6])
{
  vtkNew<vtkExtentTranslator> t;
  int all[6];
  std::copy(whole, whole + 6, all);
  t->PieceToExtentThreadSafe(p, n, ghost, all, ext, vtkExtentTranslator::BLOCK_MODE, 0);
}

struct Difference
{
  // max |piece - whole| over Lambda1, Lambda2 and CurveSaliency (not JunctionSaliency, a ratio
  // λ1λ2/(λ1+λ2)² that float rounding moves anywhere in [0, 1/4] where both are near 0)
  double Worst = 0;
  double Top = 0; // max Lambda1 of the whole image
  vtkIdType Compared = 0;
};

// `piece` against `whole` over the piece's pixels (cells when `cells`).
Difference Compare(vtkImageData* piece, vtkImageData* whole, bool cells)
{
  Difference d;
  int pe[6], we[6];
  piece->GetExtent(pe);
  whole->GetExtent(we);
  const int s = cells ? 1 : 0;
  auto attributes = [cells](vtkImageData* image) -> vtkDataSetAttributes*
  {
    return cells ? static_cast<vtkDataSetAttributes*>(image->GetCellData()) : image->GetPointData();
  };
  const int pw = pe[1] - pe[0] + 1 - s, ww = we[1] - we[0] + 1 - s;
  d.Top = vtkFloatArray::SafeDownCast(attributes(whole)->GetArray("Lambda1"))->GetRange()[1];
  for (const char* name : { "Lambda1", "Lambda2", "CurveSaliency" })
  {
    auto* a = vtkFloatArray::SafeDownCast(attributes(piece)->GetArray(name));
    auto* b = vtkFloatArray::SafeDownCast(attributes(whole)->GetArray(name));
    EXPECT_TRUE(a && b) << name;
    if (!a || !b)
    {
      d.Worst = 1e300;
      return d;
    }
    for (int y = pe[2]; y <= pe[3] - s; ++y)
      for (int x = pe[0]; x <= pe[1] - s; ++x)
      {
        const float u = a->GetValue(vtkIdType(y - pe[2]) * pw + (x - pe[0]));
        const float v = b->GetValue(vtkIdType(y - we[2]) * ww + (x - we[0]));
        d.Worst = std::max(d.Worst, double(std::fabs(u - v)));
        ++d.Compared;
      }
  }
  return d;
}
} // namespace

// UpdatePiece(p, n, ghost) against Update(), for the PNG reader (point data, splits its image)
// and a GDAL-like source (cell data, cannot split), with and without hysteresis.
TEST(PieceRequests, SaliencyPiecesEqualTheWholeImage)
{
  const auto cellPhoto = GdalPhoto();
  for (bool cells : { false, true })
    for (bool local : { false, true })
    {
      auto make = [&](vtkAlgorithm*& source)
      {
        auto s = vtkSmartPointer<vtkMonocleSaliency>::New();
        if (cells)
        {
          auto* w = WholeImageSource::New();
          w->Image = cellPhoto;
          source = w;
        }
        else
        {
          auto* r = vtkPNGReader::New();
          r->SetFileName(Coffee.c_str());
          source = r;
        }
        s->SetInputConnection(source->GetOutputPort());
        s->SetScale(4.0);
        if (local)
          s->SetLowThreshold(s->GetHighThreshold());
        return s;
      };
      vtkAlgorithm* source = nullptr;
      auto reference = make(source);
      reference->Update();
      source->Delete();
      vtkImageData* whole = reference->GetOutput();
      int we[6];
      whole->GetExtent(we);
      ASSERT_EQ(we[1], 600 - (cells ? 0 : 1));
      ASSERT_EQ(we[3], 400 - (cells ? 0 : 1));
      double worstRatio = 0;
      for (int n : { 2, 3, 4 })
        for (int ghost : { 0, 2 })
        {
          // a new pipeline per request, as on a rank of its own
          for (int p = 0; p < n; ++p)
          {
            auto s = make(source);
            vtkNew<vtkTest::ErrorObserver> errors;
            s->AddObserver(vtkCommand::ErrorEvent, errors);
            s->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
            s->UpdatePiece(p, n, ghost);
            source->Delete();
            const std::string what = std::string(cells ? "cells" : "points") +
              (local ? " local" : " hysteresis") + " piece " + std::to_string(p) + "/" +
              std::to_string(n) + " ghost " + std::to_string(ghost);
            EXPECT_FALSE(errors->GetError()) << what << ": " << errors->GetErrorMessage();
            int expected[6], got[6];
            Piece(we, p, n, ghost, expected);
            s->GetOutput()->GetExtent(got);
            for (int k = 0; k < 4; ++k)
              ASSERT_EQ(got[k], expected[k]) << what << " extent " << k;
            const Difference d = Compare(s->GetOutput(), whole, cells);
            EXPECT_GT(d.Compared, 0) << what;
            EXPECT_LE(d.Worst, 1e-5 * d.Top) << what;
            worstRatio = std::max(worstRatio, d.Worst / d.Top);
          }
        }
      std::cout << (cells ? "cells" : "points") << (local ? " local" : " hysteresis")
                << ": max |piece - whole| / max Lambda1 = " << worstRatio << "\n";
    }
}

// The tracer and the NURBS fit gather: asked for piece 0 of n they trace and fit on the whole
// saliency (the same edges as Update()); asked for another piece they give nothing, quietly.
TEST(PieceRequests, TracingAndFittingRunOnPieceZeroOnly)
{
  const double clicks[][2] = { { 300, 16 }, { 290, 381 }, { 80, 169 }, { 478, 169 } };
  auto make = [&](vtkNew<vtkPNGReader>& reader, vtkNew<vtkMonocleSaliency>& saliency,
                vtkNew<vtkMonocleEdgeTracer>& tracer, vtkNew<vtkMonocleNurbsFit>& fit)
  {
    reader->SetFileName(Coffee.c_str());
    saliency->SetInputConnection(reader->GetOutputPort());
    tracer->SetInputConnection(saliency->GetOutputPort());
    for (const auto& c : clicks)
      tracer->AddSeedPoint(c[0], c[1]);
    fit->SetInputConnection(tracer->GetOutputPort());
    fit->SetTolerance(0.5);
  };
  vtkNew<vtkPNGReader> r0;
  vtkNew<vtkMonocleSaliency> s0;
  vtkNew<vtkMonocleEdgeTracer> t0;
  vtkNew<vtkMonocleNurbsFit> f0;
  make(r0, s0, t0, f0);
  f0->Update();
  vtkPolyData* edges = t0->GetOutput();
  vtkPolyData* curves = f0->GetOutput(0);
  ASSERT_EQ(edges->GetNumberOfCells(), 4);
  ASSERT_EQ(curves->GetNumberOfCells(), 4);
  for (int n : { 2, 4 })
    for (int p = 0; p < n; ++p)
    {
      vtkNew<vtkPNGReader> r;
      vtkNew<vtkMonocleSaliency> s;
      vtkNew<vtkMonocleEdgeTracer> t;
      vtkNew<vtkMonocleNurbsFit> f;
      make(r, s, t, f);
      vtkNew<vtkTest::ErrorObserver> errors;
      for (vtkAlgorithm* a : { static_cast<vtkAlgorithm*>(s), static_cast<vtkAlgorithm*>(t),
             static_cast<vtkAlgorithm*>(f) })
      {
        a->AddObserver(vtkCommand::ErrorEvent, errors);
        a->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
      }
      f->UpdatePiece(p, n, 0);
      const std::string what = "piece " + std::to_string(p) + "/" + std::to_string(n);
      EXPECT_FALSE(errors->GetError()) << what << ": " << errors->GetErrorMessage();
      EXPECT_EQ(t->GetNumberOfRefusedSeeds(), 0) << what;
      vtkPolyData* e = t->GetOutput();
      vtkPolyData* c = f->GetOutput(0);
      if (p > 0)
      {
        EXPECT_EQ(e->GetNumberOfPoints(), 0) << what;
        EXPECT_EQ(c->GetNumberOfPoints(), 0) << what;
        EXPECT_EQ(f->GetOutput(1)->GetNumberOfCells(), 0) << what;
        continue;
      }
      // bit for bit: the same whole saliency, the same traces and curves
      ASSERT_EQ(e->GetNumberOfPoints(), edges->GetNumberOfPoints()) << what;
      ASSERT_EQ(e->GetNumberOfCells(), edges->GetNumberOfCells()) << what;
      for (vtkIdType i = 0; i < e->GetNumberOfPoints(); ++i)
        for (int k = 0; k < 3; ++k)
          ASSERT_EQ(e->GetPoint(i)[k], edges->GetPoint(i)[k]) << what << " point " << i;
      ASSERT_EQ(c->GetNumberOfPoints(), curves->GetNumberOfPoints()) << what;
      for (vtkIdType i = 0; i < c->GetNumberOfPoints(); ++i)
        for (int k = 0; k < 3; ++k)
          ASSERT_EQ(c->GetPoint(i)[k], curves->GetPoint(i)[k]) << what << " curve point " << i;
    }
}

// ParaView's GDAL reader gives the photo y down: the saliency flips its rows, so the field (cell
// (i, j) = the PNG reader's point (i, j)) and the README's seed (300, 16), the saucer's rim, give
// the same as with the PNG reader, bit for bit.
TEST(PieceRequests, GdalRasterRowsAreFlippedIntoTheImageFrame)
{
  vtkNew<vtkPNGReader> png;
  png->SetFileName(Coffee.c_str());
  vtkNew<WholeImageSource> gdal;
  gdal->Image = GdalPhoto();
  vtkNew<vtkMonocleSaliency> a, b;
  a->SetInputConnection(png->GetOutputPort());
  b->SetInputConnection(gdal->GetOutputPort());
  vtkNew<vtkMonocleEdgeTracer> ta, tb;
  ta->SetInputConnection(a->GetOutputPort());
  tb->SetInputConnection(b->GetOutputPort());
  ta->AddSeedPoint(300, 16);
  tb->AddSeedPoint(300, 16);
  ta->Update();
  tb->Update();
  EXPECT_FALSE(a->GetFlippedRows());
  EXPECT_TRUE(b->GetFlippedRows());
  for (const char* name : { "Lambda1", "CurveSaliency", "Orientation" })
  {
    auto* x = vtkFloatArray::SafeDownCast(a->GetOutput()->GetPointData()->GetArray(name));
    auto* y = vtkFloatArray::SafeDownCast(b->GetOutput()->GetCellData()->GetArray(name));
    ASSERT_TRUE(x && y) << name;
    ASSERT_EQ(x->GetNumberOfTuples(), y->GetNumberOfTuples());
    for (vtkIdType k = 0; k < x->GetNumberOfTuples(); ++k)
      ASSERT_EQ(x->GetValue(k), y->GetValue(k)) << name << " " << k;
  }
  // The same edge: the GDAL grid's cell centres are at (i + 0.5, j + 0.5), so the traced points
  // may sit half a pixel off the PNG grid's; their bounds agree within a pixel.
  vtkPolyData* ea = ta->GetOutput();
  vtkPolyData* eb = tb->GetOutput();
  ASSERT_GT(ea->GetNumberOfPoints(), 100);
  ASSERT_GT(eb->GetNumberOfPoints(), 100);
  double ba[6], bb[6];
  ea->GetBounds(ba);
  eb->GetBounds(bb);
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(ba[k], bb[k], 1.0) << "bound " << k;
  // the saucer's rim, near the photo's bottom (y up), not the cup's rim near its top
  EXPECT_LT(ba[3], 200.0);
  std::cout << "seed (300, 16): PNG edge x " << ba[0] << ".." << ba[1] << " y " << ba[2] << ".."
            << ba[3] << "; GDAL edge x " << bb[0] << ".." << bb[1] << " y " << bb[2] << ".."
            << bb[3] << "\n";
}
