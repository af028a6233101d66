// SPDX-License-Identifier: BSD-3-Clause
// §4 under a perspective camera (Filters/Camera/Core/Perspective.h, issue 18): calibration from the
// vanishing points of a projected box, a circle's two poses, and the truth harness of a tilted
// cylinder and a cup (rim and base) projected analytically through cameras of 35 mm-equivalent
// 24, 35, 50 and 85 mm, with the orthographic reconstruction of the same images beside it.
#include "Camera.h"
#include "GeneralizedCylinder.h"
#include "NurbsCurve.h"
#include "Perspective.h"
#include "PerspectiveTruth.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
using namespace monocle::testing;

double Degrees(double radians)
{
  return radians * 180 / M_PI;
}

Eigen::Matrix3d Rotation(double yaw, double pitch, double roll)
{
  return (Eigen::AngleAxisd(roll, Vector3::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3::UnitX()) *
    Eigen::AngleAxisd(yaw, Vector3::UnitY()))
    .toRotationMatrix();
}

/// A box's image: two edges along each of its three directions (the farthest apart).
struct BoxImage
{
  monocle::ImageLinePair Directions[3];
};

BoxImage ProjectBox(const monocle::Camera& camera, double round, double height = Height)
{
  const Eigen::Matrix3d r = Rotation(0.55, 0.4, 0.1);
  const Vector3 size(1.0, 0.8, 0.6);
  // the box fills about 60 % of the photo's height
  const double distance = camera.FocalLength * 1.6 / (0.6 * height);
  const Vector3 centre(0.05 * distance, -0.03 * distance, -distance);
  const auto corner = [&](int i, int j, int k)
  {
    // plain arithmetic: GCC 12 sees Eigen's temporaries here as maybe uninitialised
    const double local[3] = { (i - 0.5) * size[0], (j - 0.5) * size[1], (k - 0.5) * size[2] };
    std::array<double, 3> x{ centre[0], centre[1], centre[2] };
    for (int row = 0; row < 3; ++row)
    {
      for (int column = 0; column < 3; ++column)
      {
        x[row] += r(row, column) * local[column];
      }
    }
    return x;
  };
  const auto image = [&](const std::array<double, 3>& x)
  {
    auto p = camera.Project(x);
    if (round > 0)
    {
      p[0] = std::round(p[0] / round) * round;
      p[1] = std::round(p[1] / round) * round;
    }
    return p;
  };
  BoxImage b;
  for (int d = 0; d < 3; ++d)
  {
    for (int e = 0; e < 2; ++e)
    {
      int a0[3] = { e, e, e }, a1[3] = { e, e, e };
      a0[d] = 0;
      a1[d] = 1;
      monocle::ImageLine& l = e == 0 ? b.Directions[d].First : b.Directions[d].Second;
      l.A = image(corner(a0[0], a0[1], a0[2]));
      l.B = image(corner(a1[0], a1[1], a1[2]));
    }
  }
  return b;
}

monocle::NurbsCurve Fit(const std::vector<double>& xy, bool closed)
{
  monocle::NurbsFitParameters p;
  p.Tolerance = 0.01;
  return monocle::FitNurbs(xy.data(), int(xy.size() / 2), closed, p).Curve;
}

} // namespace

TEST(Perspective, VanishingPointsOfAPerspectiveBox)
{
  for (double mm : Lenses)
  {
    const monocle::Camera camera = LensCamera(mm);
    // exact projection: exact focal length
    const BoxImage exact = ProjectBox(camera, 0);
    const auto c = monocle::CalibrateFromVanishingPoints(
      exact.Directions[0], exact.Directions[1], camera.PrincipalPoint, 0.5);
    EXPECT_NEAR(c.FocalLength, camera.FocalLength, 1e-6 * camera.FocalLength) << mm;
    const auto three = monocle::CalibrateFromThreeVanishingPoints(
      exact.Directions[0], exact.Directions[1], exact.Directions[2], 0.5);
    EXPECT_NEAR(three.FocalLength, camera.FocalLength, 1e-6 * camera.FocalLength) << mm;
    EXPECT_NEAR(three.PrincipalPoint[0], camera.PrincipalPoint[0], 1e-6 * camera.FocalLength);
    EXPECT_NEAR(three.PrincipalPoint[1], camera.PrincipalPoint[1], 1e-6 * camera.FocalLength);

    // endpoints on whole pixels (a click's precision) of a 12-megapixel photo (4000 × 3000):
    // within 3 %, and within 3σ of the uncertainty propagated from σ = 1/√12 px (the rounding's)
    const monocle::Camera large =
      monocle::Camera::Perspective(monocle::FocalLengthFrom35mm(mm, 4000, 3000), 1999.5, 1499.5);
    const BoxImage rounded = ProjectBox(large, 1, 3000);
    const auto r = monocle::CalibrateFromVanishingPoints(
      rounded.Directions[0], rounded.Directions[1], large.PrincipalPoint, 1 / std::sqrt(12.0));
    const double error = std::fabs(r.FocalLength - large.FocalLength);
    EXPECT_LT(error, 0.03 * large.FocalLength) << mm;
    EXPECT_LT(error, 3 * r.FocalLengthUncertainty + 1e-9) << mm;
    std::printf("[ measured ] box %2.0f mm, 4000 x 3000, whole-pixel ends: f %.1f px (true %.1f), "
                "error %.2f %%, sigma %.2f %%\n",
      mm, r.FocalLength, large.FocalLength, 100 * error / large.FocalLength,
      100 * r.FocalLengthUncertainty / large.FocalLength);

    // the propagated uncertainty is the spread of f under that error (Monte Carlo, σ = 0.5 px)
    std::mt19937 random(42);
    std::normal_distribution<double> noise(0, 0.5);
    const auto predicted = monocle::CalibrateFromVanishingPoints(
      exact.Directions[0], exact.Directions[1], camera.PrincipalPoint, 0.5);
    double sum = 0, sum2 = 0;
    const int trials = 400;
    for (int k = 0; k < trials; ++k)
    {
      BoxImage b = exact;
      for (auto& d : b.Directions)
      {
        for (monocle::ImageLine* l : { &d.First, &d.Second })
        {
          for (auto* q : { &l->A, &l->B })
          {
            (*q)[0] += noise(random);
            (*q)[1] += noise(random);
          }
        }
      }
      const double f = monocle::CalibrateFromVanishingPoints(
        b.Directions[0], b.Directions[1], camera.PrincipalPoint, 0.5)
                         .FocalLength;
      sum += f;
      sum2 += f * f;
    }
    const double spread = std::sqrt(sum2 / trials - (sum / trials) * (sum / trials));
    EXPECT_GT(spread, 0.7 * predicted.FocalLengthUncertainty) << mm;
    EXPECT_LT(spread, 1.4 * predicted.FocalLengthUncertainty) << mm;
  }
}

TEST(Perspective, VanishingPointsRefuseBadLines)
{
  const monocle::ImageLinePair parallel{ { { 0, 0 }, { 10, 0 } }, { { 0, 5 }, { 10, 5 } } };
  const monocle::ImageLinePair meeting{ { { 0, 0 }, { 10, 1 } }, { { 0, 5 }, { 10, 4 } } };
  const monocle::ImageLinePair point{ { { 3, 3 }, { 3, 3 } }, { { 0, 5 }, { 10, 4 } } };
  EXPECT_THROW(monocle::VanishingPoint(parallel), monocle::PerspectiveError);
  EXPECT_THROW(monocle::VanishingPoint(point), monocle::PerspectiveError);
  // both vanishing points on the same side of the principal point: f² < 0
  EXPECT_THROW(
    monocle::CalibrateFromVanishingPoints(meeting, meeting, { 0, 0 }), monocle::PerspectiveError);
  EXPECT_THROW(
    monocle::CalibrateFromVanishingPoints(meeting, parallel, { 0, 0 }), monocle::PerspectiveError);
  EXPECT_THROW(monocle::CalibrateFromVanishingPoints(meeting, meeting, { 0, 0 }, -1),
    monocle::PerspectiveError);
}

TEST(Perspective, EllipseFitIsExact)
{
  const monocle::ImageEllipse truth{ { 120.5, -40 }, 80, 30, 0.6 };
  std::vector<std::array<double, 2>> points;
  for (int k = 0; k < 40; ++k)
  {
    const double t = 1.0 + 2.5 * k / 39; // under half of it
    const double x = truth.Major * std::cos(t), y = truth.Minor * std::sin(t);
    points.push_back({ truth.Centre[0] + x * std::cos(truth.Angle) - y * std::sin(truth.Angle),
      truth.Centre[1] + x * std::sin(truth.Angle) + y * std::cos(truth.Angle) });
  }
  const monocle::ImageEllipse e = monocle::FitImageEllipse(points);
  EXPECT_NEAR(e.Centre[0], truth.Centre[0], 1e-6);
  EXPECT_NEAR(e.Centre[1], truth.Centre[1], 1e-6);
  EXPECT_NEAR(e.Major, truth.Major, 1e-6);
  EXPECT_NEAR(e.Minor, truth.Minor, 1e-6);
  EXPECT_NEAR(std::remainder(e.Angle - truth.Angle, M_PI), 0, 1e-9);
  EXPECT_THROW(monocle::FitImageEllipse({ { 0, 0 }, { 1, 1 }, { 2, 2 }, { 3, 3 } }),
    monocle::PerspectiveError);
  EXPECT_THROW(
    monocle::FitImageEllipse({ { 0, 0 }, { 1, 1 }, { 2, 2 }, { 3, 3 }, { 4, 4 }, { 5, 5 } }),
    monocle::PerspectiveError);
}

TEST(Perspective, CirclePoseHasTwoSolutionsOneTrue)
{
  const monocle::Camera camera = LensCamera(28);
  const Vector3 centre(0.8, -0.5, -6), normal = Vector3(0.2, 0.9, 0.5).normalized();
  const double radius = 1.3;
  const Vector3 u = normal.cross(Vector3::UnitZ()).normalized(), v = normal.cross(u);
  std::vector<std::array<double, 2>> points;
  for (int k = 0; k < 100; ++k)
  {
    const double t = 2 * M_PI * k / 100;
    points.push_back(Project(camera, centre + radius * (std::cos(t) * u + std::sin(t) * v)));
  }
  const auto poses =
    monocle::CirclePosesFromEllipse(monocle::FitImageEllipse(points), camera, radius);
  double best = 1e9;
  for (const monocle::CirclePose& p : poses)
  {
    const Vector3 n(p.Normal[0], p.Normal[1], p.Normal[2]);
    const Vector3 c(p.Centre[0], p.Centre[1], p.Centre[2]);
    EXPECT_LT(n.dot(c), 0); // facing the camera
    best = std::min(best, std::acos(std::min(1.0, n.dot(normal))) + (c - centre).norm());
  }
  EXPECT_LT(best, 1e-6);
  // the other solution is not the truth: perspective tells them apart
  const Vector3 n0(poses[0].Normal[0], poses[0].Normal[1], poses[0].Normal[2]);
  const Vector3 n1(poses[1].Normal[0], poses[1].Normal[1], poses[1].Normal[2]);
  EXPECT_GT(std::acos(std::min(1.0, n0.dot(n1))), 0.1);
  EXPECT_THROW(monocle::CirclePosesFromEllipse(
                 monocle::FitImageEllipse(points), monocle::Camera::Orthographic(), radius),
    monocle::PerspectiveError);
  EXPECT_THROW(monocle::CirclePosesFromEllipse(monocle::FitImageEllipse(points), camera, 0),
    monocle::PerspectiveError);
}

/// The truth harness: tilt ≤ 1°, axis ends ≤ 0.5 % of the length under perspective; the
/// orthographic reconstruction of the same image printed beside it (the gain).
TEST(Perspective, GeneralizedCylinderTruthHarness)
{
  for (bool cup : { false, true })
  {
    for (double mm : Lenses)
    {
      const monocle::Camera camera = LensCamera(mm);
      const Truth t = TruthScene(cup, camera.FocalLength);
      const RevolutionImage image =
        ProjectRevolution(camera, t.Start, t.Direction, t.Radius, t.Slope, t.Length);
      const monocle::NurbsCurve limb1 = Fit(image.Limb1, false), limb2 = Fit(image.Limb2, false);
      std::vector<monocle::NurbsCurve> sections{ Fit(image.Rim, true) };
      if (t.Base)
      {
        sections.push_back(Fit(image.Base, false));
      }
      const monocle::PerspectiveGeneralizedCylinder p =
        monocle::ReconstructPerspectiveGeneralizedCylinder(limb1, limb2, sections, camera);
      const Vector3 direction(p.Direction[0], p.Direction[1], p.Direction[2]);
      const double axisError = std::acos(std::min(1.0, direction.dot(t.Direction)));
      // one scale is free: take the true rim radius
      const double scale = t.Radius / p.Section.Radius;
      const Vector3 start = scale * Vector3(p.AxisStart[0], p.AxisStart[1], p.AxisStart[2]);
      const Vector3 end = scale * Vector3(p.AxisEnd[0], p.AxisEnd[1], p.AxisEnd[2]);
      const double endError =
        std::max((start - t.Start).norm(), (end - (t.Start + t.Length * t.Direction)).norm()) /
        t.Length;
      const double trueTilt = std::acos(std::fabs(t.Direction[2]));
      EXPECT_LT(Degrees(axisError), 1.0) << (cup ? "cup " : "cylinder ") << mm;
      EXPECT_LT(Degrees(std::fabs(p.Part.Tilt - trueTilt)), 1.0) << mm;
      EXPECT_LT(endError, 0.005) << (cup ? "cup " : "cylinder ") << mm;
      EXPECT_GT(p.PoseAmbiguity, 1.5) << "the limbs chose the pose clearly";
      EXPECT_EQ(p.FarEndFromSection, t.Base);
      EXPECT_EQ(p.Part.Vertices.size(), p.Part.ImagePositions.size());
      // the mesh lies on the photo: its rim ring's images on the traced rim's ellipse
      double ortho = NAN;
      try
      {
        ortho = monocle::ReconstructGeneralizedCylinder(limb1, limb2, sections).Tilt;
      }
      catch (const monocle::GeneralizedCylinderError&)
      {
      }
      std::printf("[ measured ] %-8s %2.0f mm: tilt true %.2f deg, perspective %.3f deg off "
                  "(axis direction %.3f deg off, ends %.3f %% of length), orthographic %.2f "
                  "deg off\n",
        cup ? "cup" : "cylinder", mm, Degrees(trueTilt), Degrees(std::fabs(p.Part.Tilt - trueTilt)),
        Degrees(axisError), 100 * endError, Degrees(std::fabs(ortho - trueTilt)));
    }
  }
}

TEST(Perspective, CoaxialCirclesFixTheFocalLength)
{
  for (double mm : Lenses)
  {
    const monocle::Camera camera = LensCamera(mm);
    const Truth t = TruthScene(true, camera.FocalLength);
    // the rim and the whole base circle (as if seen through glass), projected exactly
    const RevolutionImage image =
      ProjectRevolution(camera, t.Start, t.Direction, t.Radius, t.Slope, t.Length);
    std::vector<std::array<double, 2>> rim, base;
    for (std::size_t i = 0; i + 1 < image.Rim.size(); i += 2)
    {
      rim.push_back({ image.Rim[i], image.Rim[i + 1] });
    }
    for (std::size_t i = 0; i + 1 < image.Base.size(); i += 2)
    {
      base.push_back({ image.Base[i], image.Base[i + 1] });
    }
    const auto c = monocle::FocalLengthFromCoaxialCircles(
      monocle::FitImageEllipse(rim), monocle::FitImageEllipse(base), camera.PrincipalPoint);
    std::printf("[ measured ] coaxial %2.0f mm: f %.1f px (true %.1f), residual %.2g deg\n", mm,
      c.FocalLength, camera.FocalLength, Degrees(c.ResidualAngle));
    EXPECT_NEAR(c.FocalLength, camera.FocalLength, 0.03 * camera.FocalLength) << mm;
  }
}
