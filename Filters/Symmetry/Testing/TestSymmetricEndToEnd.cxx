// SPDX-License-Identifier: BSD-3-Clause
// §4.2 end to end from a rendered image (case (b) of the ground-truth harness): the house of
// SymmetricTruth.h, three times larger, rendered with flat-shaded faces by an orthographic camera
// from a non-accidental view; the rendering's saliency (§2.1), edges traced from coarse clicks
// 2 px off each visible edge (§2.2–2.3), NURBS curves (§3), and the symmetric reconstruction with
// α fixed from the width/depth ratio of the traced corners. Prints and checks the figures: the
// RMS distance of the reconstructed corners — the hidden gable's included — to the truth, as a
// fraction of the house's diagonal. Needs an X display (xvfb-run).
#include "MonocleEndToEnd.h"
#include "NurbsCurve.h"
#include "SymmetricSurfaces.h"
#include "SymmetricTruth.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleSaliency.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

using monocle::testing::Point2;
using monocle::testing::Point3;

namespace
{
// The house rendered in a 640 × 560 window (written to MONOCLE_KEEP_RENDERING when set)
vtkSmartPointer<vtkImageData> RenderHouse(
  const std::vector<Point3>& right, const std::vector<Point3>& left)
{
  // the faces, flat shaded in distinct greys: the gables and the five quads around the profile
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  const auto face = [&](const std::vector<Point3>& corners, unsigned char grey)
  {
    polys->InsertNextCell(vtkIdType(corners.size()));
    for (const auto& c : corners)
    {
      polys->InsertCellPoint(points->InsertNextPoint(c.data()));
    }
    colours->InsertNextTuple3(grey, grey, grey);
  };
  face(right, 200);
  face(left, 200);
  const unsigned char greys[5] = { 120, 235, 160, 90, 60 };
  for (int k = 0; k < 5; ++k)
  {
    face({ right[std::size_t(k)], right[std::size_t((k + 1) % 5)], left[std::size_t((k + 1) % 5)],
           left[std::size_t(k)] },
      greys[k]);
  }
  vtkNew<vtkPolyData> house;
  house->SetPoints(points);
  house->SetPolys(polys);
  house->GetCellData()->SetScalars(colours);
  const int W = 640, H = 560;
  vtkSmartPointer<vtkImageData> image = monocle::testing::RenderFlat(house, W, H);
  if (const char* keep = std::getenv("MONOCLE_KEEP_RENDERING"))
  {
    vtkNew<vtkPNGWriter> png;
    png->SetFileName(keep);
    png->SetInputData(image);
    png->Write();
  }
  return image;
}

// a visible edge from its corner A to B, and the index of its symmetric partner (-1: none)
struct Edge
{
  Point3 A, B;
  int Partner;
};

// The rendering's saliency (§2.1), an edge traced from a coarse click 2 px off each edge
// (§2.2–2.3), trimmed to the straight piece clicked and fitted (§3); false when a click traced
// no edge
bool TraceCurves(
  vtkImageData* image, const std::vector<Edge>& edges, std::vector<monocle::SymmetricCurve>& curves)
{
  vtkNew<vtkMonocleSaliency> saliency;
  saliency->SetInputData(image);
  saliency->SetScale(2);
  vtkNew<vtkMonocleEdgeTracer> tracer;
  tracer->SetInputConnection(saliency->GetOutputPort());
  for (const Edge& e : edges)
  {
    // a coarse click: 2 px off the middle of the edge
    const double mx = 0.5 * (e.A[0] + e.B[0]), my = 0.5 * (e.A[1] + e.B[1]);
    const double dx = e.B[0] - e.A[0], dy = e.B[1] - e.A[1], n = std::hypot(dx, dy);
    tracer->AddSeedPoint(mx - 2 * dy / n, my + 2 * dx / n);
  }
  tracer->SetSearchRadius(6);
  tracer->Update();
  vtkPolyData* traced = tracer->GetOutput();
  vtkDataArray* seedEdges = traced->GetFieldData()->GetArray("SeedEdgeIds");
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    const vtkIdType cell = seedEdges ? vtkIdType(seedEdges->GetComponent(vtkIdType(k), 0)) : -1;
    if (cell < 0)
    {
      std::cerr << "click " << k << " traced no edge\n";
      return false;
    }
    // trimmed to the straight piece clicked (MonocleEndToEnd.h)
    vtkCell* c = traced->GetCell(cell);
    std::vector<cv::Point2f> chain;
    for (vtkIdType i = 0; i < c->GetNumberOfPoints(); ++i)
    {
      double x[3];
      traced->GetPoint(c->GetPointId(i), x);
      chain.emplace_back(float(x[0]), float(x[1]));
    }
    const auto piece = monocle::testing::TrimAtCorners(chain,
      cv::Point2f(float(0.5 * (edges[k].A[0] + edges[k].B[0])),
        float(0.5 * (edges[k].A[1] + edges[k].B[1]))));
    std::vector<double> xy;
    for (const auto& q : piece)
    {
      xy.push_back(q.x);
      xy.push_back(q.y);
    }
    if (std::getenv("MONOCLE_DEBUG"))
    {
      std::cout << "edge " << k << ": expected (" << edges[k].A[0] << ", " << edges[k].A[1]
                << ") - (" << edges[k].B[0] << ", " << edges[k].B[1] << "), traced (" << xy[0]
                << ", " << xy[1] << ") - (" << xy[xy.size() - 2] << ", " << xy.back() << ")\n";
    }
    monocle::NurbsFitParameters fit;
    fit.Tolerance = 0.5;
    curves.push_back(
      { monocle::FitNurbs(xy.data(), int(xy.size() / 2), false, fit).Curve, edges[k].Partner });
  }
  return true;
}

// The gable's corners (visible) and its mirror's (hidden) against the truth with the free depth
// offset removed: their RMS and worst distances and the diagonal of the true corners
void CornerError(const monocle::SymmetricSurfaceMesh& gable,
  const monocle::SymmetricSurfaceMesh& hidden, const std::vector<Point3>& right,
  const std::vector<Point3>& left, double& rms, double& worst, double& diagonal)
{
  std::vector<Point3> got, truth;
  for (int k = 0; k < 5; ++k)
  {
    const Point3& t = right[std::size_t(k)];
    std::size_t best = 0;
    double bestDistance = 1e9;
    for (std::size_t v = 0; v < gable.Vertices.size(); ++v)
    {
      const double d =
        std::hypot(gable.Vertices[v].Image[0] - t[0], gable.Vertices[v].Image[1] - t[1]);
      if (d < bestDistance)
      {
        bestDistance = d;
        best = v;
      }
    }
    got.push_back(gable.Vertices[best].Position);
    truth.push_back(t);
    got.push_back(hidden.Vertices[best].Position);
    truth.push_back(left[std::size_t(k)]);
  }
  double dz = 0;
  for (std::size_t i = 0; i < got.size(); ++i)
  {
    dz += (truth[i][2] - got[i][2]) / double(got.size());
  }
  double sum = 0;
  worst = 0;
  double lo[3] = { 1e9, 1e9, 1e9 }, hi[3] = { -1e9, -1e9, -1e9 };
  for (std::size_t i = 0; i < got.size(); ++i)
  {
    got[i][2] += dz;
    double d2 = 0;
    for (int c = 0; c < 3; ++c)
    {
      d2 += (got[i][std::size_t(c)] - truth[i][std::size_t(c)]) *
        (got[i][std::size_t(c)] - truth[i][std::size_t(c)]);
      lo[c] = std::min(lo[c], truth[i][std::size_t(c)]);
      hi[c] = std::max(hi[c], truth[i][std::size_t(c)]);
    }
    sum += d2;
    worst = std::max(worst, std::sqrt(d2));
  }
  diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  rms = std::sqrt(sum / double(got.size()));
}
} // namespace

int main(int, char*[])
{
  const double S = 3;             // scale
  const Point2 shift{ 100, 260 }; // keeps the house inside the 640 × 560 window
  const auto view = monocle::testing::MakeHouseView(-35, 40);
  const double profile[5][2] = { { 0, 0 }, { 40, 0 }, { 60, 40 }, { 40, 80 }, { 0, 80 } };
  const auto camera = [&](double X, double Y, double Z)
  {
    Point3 c = view.Camera(S * X, S * Y, S * Z); // shifted by (150, 100), then by `shift`
    c[0] += shift[0];
    c[1] += shift[1];
    return c;
  };
  std::vector<Point3> right, left;
  for (const auto& p : profile)
  {
    right.push_back(camera(30, p[0], p[1]));
    left.push_back(camera(-30, p[0], p[1]));
  }

  vtkSmartPointer<vtkImageData> image = RenderHouse(right, left);

  // the visible edges from this view: the right gable's five; the left gable's roof edges and
  // back wall edge (silhouettes); the transverse edges at the eaves, the ridge and the back foot
  const std::vector<Edge> edges = {
    { right[0], right[1], -1 }, { right[1], right[2], 5 }, { right[2], right[3], 6 },
    { right[3], right[4], 7 }, { right[4], right[0], -1 },                     // 0–4
    { left[1], left[2], 1 }, { left[2], left[3], 2 }, { left[3], left[4], 3 }, // 5–7
    { right[1], left[1], -1 }, { right[2], left[2], -1 }, { right[3], left[3], -1 },
    { right[4], left[4], -1 }, // 8–11
  };
  const std::vector<monocle::SymmetrySurface> surfaces = { { 0, { 0, 1, 2, 3, 4 }, true },
    { 1, { 1, 9, 5, 8 }, true }, { 2, { 2, 10, 6, 9 }, true }, { 3, { 3, 11, 7, 10 }, true } };

  std::vector<monocle::SymmetricCurve> curves;
  if (!TraceCurves(image, edges, curves))
  {
    return EXIT_FAILURE;
  }

  // α from the traced corners: the width (60 S) of the ridge over the eaves' depth (80 S)
  Point2 s;
  double trueAlpha;
  view.Symmetry(s, trueAlpha);
  const auto end = [&](int curve, bool last)
  {
    const auto& c = curves[std::size_t(curve)].Curve;
    const auto p = c.Point(last ? c.GetLastParameter() : c.GetFirstParameter());
    return Point2{ p[0], p[1] };
  };
  monocle::SymmetricParameters parameters;
  try
  {
    const auto mid = [](const Point2& a, const Point2& b) {
      return Point2{ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]) };
    };
    // the traced ends near the corners: the ridge (curve 9) and the eaves (curves 8 and 10)
    parameters.PlaneAngle = monocle::PlaneAngleFromLengthRatio(s, { end(9, false), end(9, true) },
      { mid(end(8, false), end(8, true)), mid(end(10, false), end(10, true)) }, 60.0 / 80.0);
  }
  catch (const std::exception& e)
  {
    std::cerr << "α: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  monocle::SymmetricReconstruction result;
  try
  {
    result = monocle::ReconstructSymmetricSurfaces(curves, surfaces, parameters);
    if (result.Direction[0] * s[0] + result.Direction[1] * s[1] < 0)
    {
      parameters.FlipDepth = true; // the person flips an inside-out model
      result = monocle::ReconstructSymmetricSurfaces(curves, surfaces, parameters);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "reconstruction: " << e.what() << "\n";
    return EXIT_FAILURE;
  }

  // the gable's corners (visible) and its mirror's (hidden) against the truth, up to a z shift
  const auto& gable = result.Surfaces[0];
  const auto& hidden = result.Surfaces[1];
  double rms, worst, diagonal;
  CornerError(gable, hidden, right, left, rms, worst, diagonal);
  std::cout << "§4.2 end to end from the rendered image: alpha " << parameters.PlaneAngle
            << " degrees (true " << trueAlpha << "), direction residual "
            << result.DirectionResidual << " degrees, corner RMS " << rms
            << " px = " << 100 * rms / diagonal << " % of the diagonal (" << diagonal
            << " px), worst " << worst << " px\n";
  // the figures docs/FILTERS.md quotes: corners within 1.5 % of the diagonal, α within 1.7°
  if (!(rms < 0.015 * diagonal) || !(std::fabs(parameters.PlaneAngle - trueAlpha) < 1.7))
  {
    std::cerr << "the corners are more than 1.5 % of the diagonal off, or α more than 1.7°\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
