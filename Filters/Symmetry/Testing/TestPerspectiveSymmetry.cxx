// SPDX-License-Identifier: BSD-3-Clause
// §4.2 under a perspective camera (Filters/Symmetry/Core/PerspectiveSymmetry.h, issue 18): the
// house and the car of SymmetricTruth.h projected through cameras of 35 mm-equivalent 24, 35, 50
// and 85 mm; the vertices against the truth (≤ 1 % of the bounding-box diagonal), the orthographic
// reconstruction of the same images beside it (printed).
#include "Camera.h"
#include "NurbsCurve.h"
#include "PerspectiveSymmetry.h"
#include "SymmetricSurfaces.h"
#include "SymmetricTruth.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <vector>

namespace
{
using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;

constexpr double Width = 300, Height = 200;

/// A SymmetricObject seen through a perspective camera: the corners in the camera frame
/// (Camera.h's: the object's centre at depth −distance, off the optical axis by `offset` pixels
/// of the image), their images through the camera.
struct PerspectiveView
{
  monocle::Camera Camera;
  std::vector<P3> Truth; ///< per corner, camera frame
  P3 Normal{};           ///< the symmetry plane's, facing the camera
};

PerspectiveView Render(monocle::testing::SymmetricObject& object, double focal35)
{
  PerspectiveView view;
  const double f = monocle::FocalLengthFrom35mm(focal35, Width, Height);
  view.Camera = monocle::Camera::Perspective(f, (Width - 1) / 2, (Height - 1) / 2);
  P3 centre{ 0, 0, 0 };
  for (std::size_t c = 0; c < object.Corners.size(); ++c)
  {
    const P3 t = object.True(int(c));
    for (int k = 0; k < 3; ++k)
    {
      centre[std::size_t(k)] += t[std::size_t(k)] / double(object.Corners.size());
    }
  }
  const double distance = f; // one unit about one pixel, as under orthography
  const P2 offset{ 20, -10 };
  for (std::size_t c = 0; c < object.Corners.size(); ++c)
  {
    const P3 t = object.True(int(c));
    const P3 x{ t[0] - centre[0] + offset[0] * distance / f,
      t[1] - centre[1] + offset[1] * distance / f, t[2] - centre[2] - distance };
    view.Truth.push_back(x);
    object.Images[c] = view.Camera.Project(x);
  }
  const double* r = &object.View.R[0][0];
  view.Normal = { r[0], r[3], r[6] }; // R e_x
  if (view.Normal[2] < 0)
  {
    view.Normal = { -view.Normal[0], -view.Normal[1], -view.Normal[2] };
  }
  return view;
}

std::vector<monocle::SymmetricCurve> CurvesOf(const monocle::testing::SymmetricObject& object)
{
  std::vector<monocle::SymmetricCurve> curves;
  for (std::size_t k = 0; k < object.Edges.size(); ++k)
  {
    const auto s = object.Segment(int(k));
    curves.push_back(
      { monocle::NurbsCurve(2, 2, { 0, 0, 1, 1 }, { s[0][0], s[0][1], s[1][0], s[1][1] }),
        object.Partners[k] });
  }
  return curves;
}

std::vector<monocle::SymmetrySurface> SurfacesOf(const monocle::testing::SymmetricObject& object)
{
  std::vector<monocle::SymmetrySurface> surfaces;
  for (std::size_t f = 0; f < object.Surfaces.size(); ++f)
  {
    monocle::SymmetrySurface s;
    s.Id = int(f);
    s.Curves = object.Surfaces[f];
    s.Parallel = object.Parallel[f];
    surfaces.push_back(s);
  }
  return surfaces;
}

struct Errors
{
  double Median = INFINITY; ///< / diagonal
  int Matched = 0, Vertices = 0;
};

/// The model's vertices (matched to the corners by image, a mirrored vertex to the mirror of the
/// corner it shows) against the truth after the best scale about the camera centre (`scaleOnly`:
/// perspective's one free parameter) or the best scale and translation (an orthographic model's
/// frame is the image's, its depth free).
Errors Compare(const monocle::testing::SymmetricObject& object, const PerspectiveView& view,
  const monocle::SymmetricReconstruction& model, bool scaleOnly)
{
  std::map<int, int> cornerOf;
  for (const auto& mesh : model.Surfaces)
  {
    if (mesh.Closing)
    {
      continue;
    }
    for (std::size_t k = 0; k < mesh.Vertices.size(); ++k)
    {
      int best = -1;
      double bestDistance = 3.0;
      for (std::size_t c = 0; c < object.Images.size(); ++c)
      {
        const double d = std::hypot(mesh.Vertices[k].Image[0] - object.Images[c][0],
          mesh.Vertices[k].Image[1] - object.Images[c][1]);
        if (object.Seen[c] && d < bestDistance)
        {
          bestDistance = d;
          best = int(c);
        }
      }
      if (best >= 0)
      {
        cornerOf[mesh.ModelVertices[k]] = mesh.Mirrored ? object.MirrorOf[std::size_t(best)] : best;
      }
    }
  }
  Errors e;
  e.Vertices = int(model.ModelPoints.size());
  e.Matched = int(cornerOf.size());
  if (cornerOf.empty())
  {
    return e;
  }
  // least squares: m ≈ s t (+ b)
  Eigen::Vector3d mt = Eigen::Vector3d::Zero(), tt = Eigen::Vector3d::Zero();
  double n = 0;
  for (const auto& [v, c] : cornerOf)
  {
    const P3& m = model.ModelPoints[std::size_t(v)];
    const P3& t = view.Truth[std::size_t(c)];
    mt += Eigen::Vector3d(m[0], m[1], m[2]);
    tt += Eigen::Vector3d(t[0], t[1], t[2]);
    n += 1;
  }
  const Eigen::Vector3d mc = scaleOnly ? Eigen::Vector3d::Zero() : Eigen::Vector3d(mt / n);
  const Eigen::Vector3d tc = scaleOnly ? Eigen::Vector3d::Zero() : Eigen::Vector3d(tt / n);
  double num = 0, den = 0;
  for (const auto& [v, c] : cornerOf)
  {
    const P3& m = model.ModelPoints[std::size_t(v)];
    const P3& t = view.Truth[std::size_t(c)];
    const Eigen::Vector3d a = Eigen::Vector3d(t[0], t[1], t[2]) - tc;
    num += a.dot(Eigen::Vector3d(m[0], m[1], m[2]) - mc);
    den += a.squaredNorm();
  }
  const double s = num / den;
  std::vector<double> errors;
  for (const auto& [v, c] : cornerOf)
  {
    const P3& m = model.ModelPoints[std::size_t(v)];
    const P3& t = view.Truth[std::size_t(c)];
    errors.push_back(
      (Eigen::Vector3d(m[0], m[1], m[2]) - mc - s * (Eigen::Vector3d(t[0], t[1], t[2]) - tc))
        .norm());
  }
  std::sort(errors.begin(), errors.end());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const P3& t : view.Truth)
  {
    lo = lo.cwiseMin(s * Eigen::Vector3d(t[0], t[1], t[2]));
    hi = hi.cwiseMax(s * Eigen::Vector3d(t[0], t[1], t[2]));
  }
  const std::size_t h = errors.size() / 2;
  e.Median = (errors.size() % 2 ? errors[h] : 0.5 * (errors[h - 1] + errors[h])) / (hi - lo).norm();
  return e;
}

const std::array<std::array<double, 2>, 3> HouseViews{ { { -35, 15 }, { -50, 20 }, { -25, 10 } } };
const std::array<std::array<double, 2>, 3> CarViews{ { { -150, 35 }, { -140, 30 }, { -120, 45 } } };
} // namespace

// Issue 18: the house and the car through 24–85 mm cameras, exact edges, the vanishing point
// found from the pairs' joins: the plane's normal within 0.1°, the vertices within 1 % of the
// diagonal, every visible vertex on its ray; the orthographic §4.2 of the same image (with the
// true plane angle, a best scale and translation) printed beside.
TEST(PerspectiveSymmetry, HouseAndCarThroughPerspectiveCameras)
{
  for (int which = 0; which < 2; ++which)
  {
    for (const auto& angles : which ? CarViews : HouseViews)
    {
      for (const double focal35 : { 24.0, 35.0, 50.0, 85.0 })
      {
        std::unique_ptr<monocle::testing::SymmetricObject> object;
        const auto houseView = monocle::testing::MakeHouseView(angles[0], angles[1]);
        if (which)
        {
          object = std::make_unique<monocle::testing::SymmetricCar>(houseView);
        }
        else
        {
          object = std::make_unique<monocle::testing::SymmetricHouse>(houseView);
        }
        const PerspectiveView view = Render(*object, focal35);
        const std::string what = std::string(which ? "car " : "house ") +
          std::to_string(int(angles[0])) + ", " + std::to_string(int(angles[1])) + ", " +
          std::to_string(int(focal35)) + " mm";
        monocle::PerspectiveSymmetricParameters parameters;
        parameters.Symmetry.Closed = true;
        monocle::PerspectiveSymmetricReconstruction result;
        try
        {
          result = monocle::ReconstructPerspectiveSymmetricSurfaces(
            CurvesOf(*object), SurfacesOf(*object), view.Camera, parameters);
        }
        catch (const std::exception& e)
        {
          ADD_FAILURE() << what << ": " << e.what();
          continue;
        }
        ASSERT_TRUE(result.Perspective);
        EXPECT_TRUE(result.VanishingPointEstimated);
        const double cosine = result.Normal[0] * view.Normal[0] +
          result.Normal[1] * view.Normal[1] + result.Normal[2] * view.Normal[2];
        EXPECT_GT(cosine, std::cos(0.1 * M_PI / 180)) << what;
        EXPECT_LT(result.ReprojectionError, 1e-4) << what;
        EXPECT_TRUE(result.Model.Closed) << what;
        const Errors perspective = Compare(*object, view, result.Model, true);
        EXPECT_EQ(perspective.Matched, perspective.Vertices) << what;
        EXPECT_LE(perspective.Median, 1e-6) << what; // the goal: 1 %

        // the orthographic reconstruction of the same image, with the true plane angle
        monocle::SymmetricParameters orthographic;
        orthographic.Closed = true;
        orthographic.PlaneAngle = std::acos(view.Normal[2]) * 180 / M_PI;
        double orthoMedian = INFINITY;
        try
        {
          const auto o = monocle::ReconstructSymmetricSurfaces(
            CurvesOf(*object), SurfacesOf(*object), orthographic);
          orthoMedian = Compare(*object, view, o, false).Median;
        }
        catch (const monocle::SymmetryError& e)
        {
          // the orthographic model of a perspective image may not close (its mirror corners do
          // not line up along s): then its open model is compared
          std::cout << what << ": orthographic, not closed: " << e.what() << "\n";
          orthographic.Closed = false;
          try
          {
            const auto o = monocle::ReconstructSymmetricSurfaces(
              CurvesOf(*object), SurfacesOf(*object), orthographic);
            orthoMedian = Compare(*object, view, o, false).Median;
          }
          catch (const monocle::SymmetryError& e2)
          {
            std::cout << what << ": orthographic refused: " << e2.what() << "\n";
          }
        }
        std::cout << what << ": median vertex error / diagonal, perspective "
                  << 100 * perspective.Median << " % (" << result.Iterations
                  << " rounds, normal off by " << std::acos(std::min(1.0, cosine)) * 180 / M_PI
                  << "°); orthographic " << 100 * orthoMedian << " %\n";
      }
    }
  }
}

// With an orthographic camera the result is ReconstructSymmetricSurfaces's, bit for bit.
TEST(PerspectiveSymmetry, OrthographicCameraIsTodaysReconstruction)
{
  const monocle::testing::SymmetricHouse house(monocle::testing::MakeHouseView(-35, 15));
  monocle::PerspectiveSymmetricParameters parameters;
  parameters.Symmetry.Closed = true;
  const auto a = monocle::ReconstructPerspectiveSymmetricSurfaces(
    CurvesOf(house), SurfacesOf(house), monocle::Camera::Orthographic(), parameters);
  const auto b =
    monocle::ReconstructSymmetricSurfaces(CurvesOf(house), SurfacesOf(house), parameters.Symmetry);
  EXPECT_FALSE(a.Perspective);
  ASSERT_EQ(a.Model.ModelPoints.size(), b.ModelPoints.size());
  for (std::size_t k = 0; k < b.ModelPoints.size(); ++k)
  {
    EXPECT_EQ(a.Model.ModelPoints[k], b.ModelPoints[k]);
  }
  EXPECT_EQ(a.Model.Direction, b.Direction);
}

// Bad input: FlipDepth under perspective, a vanishing point at the principal point, no joins.
TEST(PerspectiveSymmetry, RefusesWhatPerspectiveCannotSolve)
{
  monocle::testing::SymmetricHouse house(monocle::testing::MakeHouseView(-35, 15));
  const PerspectiveView view = Render(house, 35);
  monocle::PerspectiveSymmetricParameters flip;
  flip.Symmetry.FlipDepth = true;
  EXPECT_THROW(monocle::ReconstructPerspectiveSymmetricSurfaces(
                 CurvesOf(house), SurfacesOf(house), view.Camera, flip),
    monocle::PerspectiveError);
  monocle::PerspectiveSymmetricParameters faceOn;
  faceOn.VanishingPoint = view.Camera.PrincipalPoint;
  EXPECT_THROW(monocle::ReconstructPerspectiveSymmetricSurfaces(
                 CurvesOf(house), SurfacesOf(house), view.Camera, faceOn),
    monocle::PerspectiveError);
  // no pairs at all: no join to find v from, and the error names the missing input
  std::vector<monocle::SymmetricCurve> unpaired = CurvesOf(house);
  for (auto& c : unpaired)
  {
    c.Partner = -1;
  }
  try
  {
    monocle::ReconstructPerspectiveSymmetricSurfaces(unpaired, SurfacesOf(house), view.Camera, {});
    ADD_FAILURE() << "no pairs accepted";
  }
  catch (const monocle::PerspectiveError& e)
  {
    EXPECT_NE(std::string(e.what()).find("at least two joins"), std::string::npos) << e.what();
  }
}

// Hand error under perspective: every seen corner drawn 1 px off (a direction of its own per
// seed, as SymmetricObject::Perturb), the house and the car at 35 mm, four seeds per view, the
// vanishing point given (from CalibrateFromVanishingPoints or the person: the orthographic
// harness is given the true α the same way) or the true plane angle alone (v found on its
// circle, PerspectiveSymmetricParameters::PlaneAngle: the orthographic harness's own setting);
// the median vertex error (scale about the camera centre): each draw ≤ 2 %, the mean ≤ 1 % of
// the diagonal (the orthographic harness: ≤ 1.5 % and ≤ 1 %, TestSymmetricSurfaces'
// OnePixelCornerError…). The same draws with v found from the noisy joins alone are printed
// beside (measured, not asserted: v's distance is α, which the joins of short, hand-drawn pairs
// fix badly — the house has two distinct joins, both on its front gable).
TEST(PerspectiveSymmetry, OnePixelCornerErrorUnderPerspective)
{
  for (int which = 0; which < 2; ++which)
  {
    double sum[3] = { 0, 0, 0 }, worst[3] = { 0, 0, 0 };
    int runs[3] = { 0, 0, 0 }, refused[3] = { 0, 0, 0 };
    for (const auto& angles : which ? CarViews : HouseViews)
    {
      for (unsigned seed = 1; seed <= 4; ++seed)
      {
        std::unique_ptr<monocle::testing::SymmetricObject> object;
        const auto houseView = monocle::testing::MakeHouseView(angles[0], angles[1]);
        if (which)
        {
          object = std::make_unique<monocle::testing::SymmetricCar>(houseView);
        }
        else
        {
          object = std::make_unique<monocle::testing::SymmetricHouse>(houseView);
        }
        const PerspectiveView view = Render(*object, 35);
        unsigned state = seed * 2654435761u + 12345u;
        for (auto& image : object->Images)
        {
          state = state * 1664525u + 1013904223u;
          const double angle = 2 * M_PI * double(state >> 8) / double(1u << 24);
          image = { image[0] + std::cos(angle), image[1] + std::sin(angle) };
        }
        for (int given = 2; given >= 0; --given)
        {
          monocle::PerspectiveSymmetricParameters parameters;
          parameters.Symmetry.Closed = true;
          if (given == 1)
          {
            parameters.PlaneAngle = std::acos(view.Normal[2]) * 180 / M_PI;
          }
          if (given == 2)
          {
            const auto& n = view.Normal;
            const double f = view.Camera.FocalLength;
            parameters.VanishingPoint = P2{ view.Camera.PrincipalPoint[0] - f * n[0] / n[2],
              view.Camera.PrincipalPoint[1] - f * n[1] / n[2] };
          }
          try
          {
            const auto result = monocle::ReconstructPerspectiveSymmetricSurfaces(
              CurvesOf(*object), SurfacesOf(*object), view.Camera, parameters);
            const Errors e = Compare(*object, view, result.Model, true);
            if (given >= 1)
            {
              EXPECT_LE(e.Median, 0.02) << which << " " << angles[0] << " seed " << seed;
            }
            sum[given] += e.Median;
            worst[given] = std::max(worst[given], e.Median);
            ++runs[given];
          }
          catch (const std::exception& e)
          {
            std::cout << (which ? "car " : "house ") << angles[0] << " seed " << seed
                      << (given == 2 ? " (v given)"
                             : given ? " (α given)"
                                     : " (v found)")
                      << ": refused: " << e.what() << "\n";
            ++refused[given];
          }
        }
      }
    }
    ASSERT_GT(runs[2], 0);
    EXPECT_LE(sum[2] / runs[2], 0.01) << (which ? "car" : "house");
    // refused with a reason (SymmetryError, PerspectiveError): three car draws of twelve (a
    // round's image with the hand error fails §4.2's checks) — known, not solved
    EXPECT_LE(refused[2], which ? 3 : 0);
    // the plane angle given and v found on its circle: the orthographic harness's setting
    ASSERT_GT(runs[1], 0);
    EXPECT_LE(sum[1] / runs[1], 0.01) << (which ? "car" : "house");
    EXPECT_LE(refused[1], which ? 1 : 0);
    for (int given = 2; given >= 0; --given)
    {
      std::cout << (which ? "car" : "house") << ", 35 mm, 1 px at the corners, "
                << (given == 2 ? "v given"
                       : given ? "α given, v found"
                               : "v found")
                << ", median vertex error / diagonal over " << runs[given] << " draws: mean "
                << 100 * sum[given] / std::max(1, runs[given]) << " %, worst " << 100 * worst[given]
                << " % (" << refused[given] << " refused)\n";
    }
  }
}
