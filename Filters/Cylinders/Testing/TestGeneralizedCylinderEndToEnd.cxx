// SPDX-License-Identifier: BSD-3-Clause
// §4.1 end to end from a rendered image (case (b) of the ground-truth harness): a straight
// cylinder (radius 40, axis 300 long, tilted 30° out of the image plane, its far end capped)
// rendered by an orthographic camera; the rendering's saliency (§2.1), its limb edges traced from
// one coarse click each (trimmed to the straight piece clicked, between the corners of the chain's
// polygonal approximation), its rim from a click on it (the part of the traced outline beyond the
// limbs: the rim's back half), NURBS curves (§3) and the reconstruction (§4.1). Prints and checks
// the figures: the tilt, the radius, and the axis RMS error (after the free depth offset) as a
// fraction of the axis length. Needs an X display (xvfb-run).
//
// `TestGeneralizedCylinderEndToEnd soft` is the low-contrast case: the same cylinder softly
// shaded (its side 0.55–0.57 grey, shading that varies smoothly round it, its cap 0.62) on a
// background of 0.50, so that its limbs are 0.05 grey levels off the background — no edge token
// at the absolute Canny thresholds; the saliency's contrast-relative thresholds (Saliency.h,
// "Low-contrast photos") find them, from the same four clicks.
#include "GeneralizedCylinder.h"
#include "MonocleEndToEnd.h"
#include "NurbsCurve.h"
#include "PaperSettings.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleSaliency.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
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
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const double X0 = 100, Y0 = 200, L = 300, R = 40, E = 30 * M_PI / 180;

std::array<double, 3> Surface(double t, double phi)
{
  const double c = std::cos(E), s = std::sin(E);
  return { X0 + t * L * c - R * std::sin(phi) * s, Y0 + R * std::cos(phi),
    t * L * s + R * std::sin(phi) * c };
}

// the traced chain of seed k as points
std::vector<cv::Point2f> Chain(vtkPolyData* traced, vtkDataArray* seedEdges, int k)
{
  std::vector<cv::Point2f> chain;
  const vtkIdType cell = seedEdges ? vtkIdType(seedEdges->GetComponent(k, 0)) : -1;
  if (cell < 0)
  {
    return chain;
  }
  vtkCell* c = traced->GetCell(cell);
  for (vtkIdType i = 0; i < c->GetNumberOfPoints(); ++i)
  {
    double x[3];
    traced->GetPoint(c->GetPointId(i), x);
    chain.emplace_back(float(x[0]), float(x[1]));
  }
  return chain;
}

monocle::NurbsCurve Fit(const std::vector<cv::Point2f>& chain, bool closed)
{
  std::vector<double> xy;
  for (const auto& p : chain)
  {
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  monocle::NurbsFitParameters fit;
  fit.Tolerance = 0.5;
  return monocle::FitNurbs(xy.data(), int(chain.size()), closed, fit).Curve;
}

// The cylinder rendered in a 480 × 400 window: flat-shaded (its side grey, its far cap white) or,
// soft, with point colours of low contrast
vtkSmartPointer<vtkImageData> RenderCylinder(bool soft)
{
  // the cylinder's side (grey) and its far cap (white); soft: point colours, low contrast
  const auto grey = [](double g)
  {
    const double v = std::round(255 * g);
    return std::array<double, 3>{ v, v, v };
  };
  const int rings = 60, around = 90;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  for (int i = 0; i <= rings; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      const double phi = 2 * M_PI * j / around;
      points->InsertNextPoint(Surface(double(i) / rings, phi).data());
      if (soft) // lighter towards the viewer (sin φ > 0 faces +z): 0.55 at the limbs, 0.57
      {
        colours->InsertNextTuple(grey(0.55 + 0.02 * std::max(0.0, std::sin(phi))).data());
      }
    }
  }
  for (int i = 0; i < rings; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      const vtkIdType q[4] = { i * around + j, i * around + (j + 1) % around,
        (i + 1) * around + (j + 1) % around, (i + 1) * around + j };
      polys->InsertNextCell(4, q);
      if (!soft)
      {
        colours->InsertNextTuple3(150, 150, 150);
      }
    }
  }
  // the far end's centre, on the axis
  // soft: the cap has its own rim points (its colour must not blend into the side's)
  const vtkIdType rim0 = soft ? points->GetNumberOfPoints() : rings * around;
  if (soft)
  {
    for (int j = 0; j < around; ++j)
    {
      points->InsertNextPoint(points->GetPoint(rings * around + j));
      colours->InsertNextTuple(grey(0.62).data());
    }
  }
  const vtkIdType centre = points->InsertNextPoint(X0 + L * std::cos(E), Y0, L * std::sin(E));
  if (soft)
  {
    colours->InsertNextTuple(grey(0.62).data());
  }
  for (int j = 0; j < around; ++j)
  {
    const vtkIdType t[3] = { centre, rim0 + j, rim0 + (j + 1) % around };
    polys->InsertNextCell(3, t);
    if (!soft)
    {
      colours->InsertNextTuple3(250, 250, 250);
    }
  }
  vtkNew<vtkPolyData> cylinder;
  cylinder->SetPoints(points);
  cylinder->SetPolys(polys);
  (soft ? static_cast<vtkDataSetAttributes*>(cylinder->GetPointData())
        : static_cast<vtkDataSetAttributes*>(cylinder->GetCellData()))
    ->SetScalars(colours);
  const int W = 480, H = 400;
  vtkSmartPointer<vtkImageData> image =
    monocle::testing::RenderFlat(cylinder, W, H, soft ? 0.5 : 0.05);
  return image;
}

// soft: whether the rendering is a low-contrast photo (the token counts printed)
bool IsLowContrast(vtkImageData* image, vtkMonocleSaliency* saliency)
{
  // the case is only a low-contrast one if the absolute thresholds would have found nothing
  vtkNew<vtkMonocleSaliency> absolute;
  absolute->SetInputData(image);
  absolute->SetScale(2);
  monocle::testing::UsePaperSettings(absolute);
  absolute->SetContrastReference(0);
  absolute->Update();
  std::cout << "soft shading: " << absolute->GetNumberOfTokens()
            << " tokens at the absolute thresholds, " << saliency->GetNumberOfTokens()
            << " with the thresholds scaled by " << saliency->GetThresholdScale() << "\n";
  if (absolute->GetNumberOfTokens() != 0 || !(saliency->GetThresholdScale() < 1))
  {
    std::cerr << "the soft-shaded rendering is not a low-contrast photo\n";
    return false;
  }
  return true;
}

// the rim, from the traced outline round the far end beyond the limbs' far ends
std::vector<cv::Point2f> RimBeyondLimbs(const std::vector<cv::Point2f>& outline,
  const std::vector<cv::Point2f>& limb1, const std::vector<cv::Point2f>& limb2)
{
  const float farEnd =
    std::min(std::max(limb1.front().x, limb1.back().x), std::max(limb2.front().x, limb2.back().x));
  std::vector<cv::Point2f> rim;
  std::size_t start = 0;
  while (start < outline.size() && outline[start].x >= farEnd)
  {
    ++start; // begin outside the arc, so that it comes out in one piece
  }
  for (std::size_t i = 0; i < outline.size(); ++i)
  {
    const auto& q = outline[(start + i) % outline.size()];
    if (q.x >= farEnd)
    {
      rim.push_back(q);
    }
  }
  return rim;
}

// the RMS distance of the part's axis to the true one, its depth up to an offset
double AxisRms(const monocle::GeneralizedCylinderPart& part)
{
  double shift = 0;
  std::vector<std::array<double, 2>> residual; // y, z errors
  for (const auto& a : part.Axis)
  {
    const double t = (a[0] - X0) / (L * std::cos(E));
    residual.push_back({ a[1] - Y0, a[2] - t * L * std::sin(E) });
    shift += residual.back()[1] / double(part.Axis.size());
  }
  double sum = 0;
  for (auto& r : residual)
  {
    sum += r[0] * r[0] + (r[1] - shift) * (r[1] - shift);
  }
  return std::sqrt(sum / double(residual.size()));
}
} // namespace

int main(int argc, char* argv[])
{
  const bool soft = argc > 1 && std::string(argv[1]) == "soft";
  vtkSmartPointer<vtkImageData> image = RenderCylinder(soft);

  // clicks, 2 px off: the limbs' middles, the rim's top and bottom (far end)
  const double xEnd = X0 + L * std::cos(E);
  const std::vector<cv::Point2f> clicks = { { float(X0 + 0.5 * L * std::cos(E)),
                                              float(Y0 + R + 2) },
    { float(X0 + 0.5 * L * std::cos(E)), float(Y0 - R - 2) },
    { float(xEnd + R * std::sin(E) + 2), float(Y0) },
    { float(xEnd - R * std::sin(E) - 2), float(Y0) } };
  // The paper's §2.1–2.3 settings (Sobel tokens at 0.25/0.6, voted tangents, every junction
  // stops a curve), for which the clicks and the bounds below were made; the defaults are the
  // photo settings, whose lower thresholds find the soft limbs without the contrast scaling.
  vtkNew<vtkMonocleSaliency> saliency;
  saliency->SetInputData(image);
  saliency->SetScale(2);
  monocle::testing::UsePaperSettings(saliency);
  vtkNew<vtkMonocleEdgeTracer> tracer;
  tracer->SetInputConnection(saliency->GetOutputPort());
  tracer->SetSearchRadius(6);
  monocle::testing::UsePaperSettings(tracer);
  for (const auto& c : clicks)
  {
    tracer->AddSeedPoint(c.x, c.y);
  }
  tracer->Update();
  if (soft && !IsLowContrast(image, saliency))
  {
    return EXIT_FAILURE;
  }
  vtkPolyData* traced = tracer->GetOutput();
  vtkDataArray* seedEdges = traced->GetFieldData()->GetArray("SeedEdgeIds");
  std::vector<std::vector<cv::Point2f>> chains;
  for (int k = 0; k < 4; ++k)
  {
    chains.push_back(Chain(traced, seedEdges, k));
    if (chains.back().size() < 5)
    {
      std::cerr << "click " << k << " traced no edge\n";
      return EXIT_FAILURE;
    }
  }
  const auto limb1 = monocle::testing::TrimAtCorners(chains[0], clicks[0]),
             limb2 = monocle::testing::TrimAtCorners(chains[1], clicks[1]);
  if (const char* debug = std::getenv("MONOCLE_DEBUG"))
  {
    vtkNew<vtkPNGWriter> png; // MONOCLE_DEBUG=FILE.png also writes the rendering
    png->SetInputData(image);
    png->SetFileName(debug);
    if (std::string(debug).size() > 4)
    {
      png->Write();
    }
    for (int k = 0; k < 4; ++k)
    {
      cv::Rect2f box = cv::boundingRect(chains[std::size_t(k)]);
      std::cout << "chain " << k << " edge " << seedEdges->GetComponent(k, 0) << ": "
                << chains[std::size_t(k)].size() << " points, box " << box << "\n";
    }
    std::cout << "limbs " << limb1.size() << " " << limb2.size() << "\n";
  }
  // the rim: the tracer follows the outline round the far end (the limbs meet the rim's back
  // half tangentially: no corner, no junction), so the rim is what the outline holds beyond the
  // limbs' far ends — the back half of the ellipse, which fitEllipseDirect completes
  const std::vector<cv::Point2f> rim = RimBeyondLimbs(chains[2], limb1, limb2);
  monocle::GeneralizedCylinderPart part;
  try
  {
    part = monocle::ReconstructGeneralizedCylinder(
      Fit(limb1, false), Fit(limb2, false), Fit(rim, false));
  }
  catch (const std::exception& e)
  {
    std::cerr << "reconstruction: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  const double tilt = part.Tilt * 180 / M_PI;
  std::vector<double> radii = part.Radii;
  std::nth_element(radii.begin(), radii.begin() + long(radii.size() / 2), radii.end());
  const double radius = radii[radii.size() / 2];
  // the axis against the truth (x0 + t L cos e, y0, t L sin e), depth up to an offset
  const double axisRms = AxisRms(part);
  std::cout << "§4.1 end to end from the rendered image: tilt " << tilt << " degrees (true 60), "
            << "radius " << radius << " (true " << R << ", " << 100 * std::fabs(radius - R) / R
            << " %), axis RMS " << axisRms << " px = " << 100 * axisRms / L << " % of its length, "
            << part.Axis.size() << " axis points\n";
  // The bounds are the figures docs/FILTERS.md quotes: the flat cylinder's tilt 63.4° for 60°,
  // radius within 0.01 %, axis within 1.8 % of its length; the low-contrast one is held to the
  // issue's goal, 1 % of the axis (measured 0.81 %; its radius 1.25 %, tilt 61.5°).
  const double axisBound = soft ? 0.01 : 0.018;
  const double radiusBound = soft ? 0.0125 : 1e-4;
  const double tiltBound = soft ? 1.6 : 3.4;
  const bool ok = std::fabs(tilt - 60) < tiltBound && std::fabs(radius - R) < radiusBound * R &&
    axisRms < axisBound * L;
  if (!ok)
  {
    std::cerr << "outside the bounds checked here (tilt ±" << tiltBound << "°, radius ±"
              << 100 * radiusBound << " %, axis " << 100 * axisBound << " %)\n";
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
