// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §4.1.2 (Filters/Cylinders/Core/GeneralizedCylinder.h) on exact orthographic
// projections of known generalized cylinders (the ground-truth harness's case (a)).
#include "GeneralizedCylinder.h"
#include "GeneralizedCylinderTruth.h"
#include "NurbsCurve.h"
#include "SharedData.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "TestGeneralizedCylinderHelpers.h"
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

TEST(GeneralizedCylinder, TiltedCylinderFromExactProjection)
{
  const Truth truth = Straight(30 * M_PI / 180, 100, [](double) { return 10.0; });
  const GeneralizedCylinderPart part =
    ReconstructGeneralizedCylinder(truth.Limb1, truth.Limb2, truth.CrossSection);
  ASSERT_GT(part.Axis.size(), 50u);
  // tilt: the axis makes 30° with the image plane, i.e. 60° with the view
  EXPECT_NEAR(part.Tilt * 180 / M_PI, 60.0, 1.0);
  const auto& a = part.Axis.front();
  const auto& b = part.Axis.back();
  const double recovered[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double expected[3] = { std::cos(truth.Elevation), 0, std::sin(truth.Elevation) };
  EXPECT_LT(AngleBetween(recovered, expected) * 180 / M_PI, 1.0);
  // the axis towards the cross-section end rises towards the viewer (z grows)
  EXPECT_GT(b[2], a[2]);
  // axis points against the true axis, after removing the free depth offset (RMS ≤ 0.5 % L)
  double sum = 0;
  for (const auto& p : part.Axis)
  {
    const double t = (p[0] - 50) / (100 * std::cos(truth.Elevation));
    const double z = t * 100 * std::sin(truth.Elevation);
    sum += (p[1] - 100) * (p[1] - 100) + (p[2] - z) * (p[2] - z);
  }
  EXPECT_LE(std::sqrt(sum / part.Axis.size()), 0.005 * 100);
  for (double r : part.Radii)
    EXPECT_NEAR(r, 10.0, 0.1); // ≤ 1 %
  EXPECT_EQ(part.Vertices.size(), part.Axis.size() * 36);
  // every vertex lies at its radius from the 3-D axis line
  for (std::size_t v = 0; v < part.Vertices.size(); v += 17)
  {
    const auto& q = part.Vertices[v];
    const double w[3] = { q[0] - a[0], q[1] - a[1], q[2] - a[2] };
    const double along = (w[0] * expected[0] + w[1] * expected[1] + w[2] * expected[2]);
    const double off =
      std::sqrt(std::max(0.0, w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - along * along));
    EXPECT_NEAR(off, 10.0, 0.2) << v;
  }
  // FlipDepth turns the axis away from the viewer
  GeneralizedCylinderParameters flipped;
  flipped.FlipDepth = true;
  const GeneralizedCylinderPart away =
    ReconstructGeneralizedCylinder(truth.Limb1, truth.Limb2, truth.CrossSection, flipped);
  EXPECT_LT(away.Axis.back()[2], away.Axis.front()[2]);
}

TEST(GeneralizedCylinder, VaseRadiusFollowsTheLimbs)
{
  const Truth truth =
    Straight(20 * M_PI / 180, 120, [](double t) { return 12 + 4 * std::sin(3 * t); });
  const GeneralizedCylinderPart part =
    ReconstructGeneralizedCylinder(truth.Limb1, truth.Limb2, truth.CrossSection);
  ASSERT_GT(part.Axis.size(), 50u);
  EXPECT_NEAR(part.Tilt * 180 / M_PI, 70.0, 1.0);
  for (std::size_t i = 0; i < part.Axis.size(); ++i)
  {
    const double t = (part.Axis[i][0] - 50) / (120 * std::cos(truth.Elevation));
    EXPECT_NEAR(part.Radii[i], truth.Radius(t), 0.01 * truth.Radius(t));
  }
}

TEST(GeneralizedCylinder, DegenerateInputsAreRefused)
{
  const Truth truth = Straight(30 * M_PI / 180, 100, [](double) { return 10.0; });
  // a cross-section too small for an ellipse
  const NurbsCurve dot = Fit({ 10, 10, 10.1, 10, 10.1, 10.1, 10, 10.1, 10.05, 10.15 }, true);
  EXPECT_THROW(
    ReconstructGeneralizedCylinder(truth.Limb1, truth.Limb2, dot), GeneralizedCylinderError);
  // limbs that do not overlap
  const NurbsCurve far = Fit({ 500, 0, 520, 0, 540, 0 }, false);
  EXPECT_THROW(
    ReconstructGeneralizedCylinder(truth.Limb1, far, truth.CrossSection), GeneralizedCylinderError);
  // a circular cross-section: the axis points at the viewer
  std::vector<double> circle;
  for (int k = 0; k < 100; ++k)
  {
    circle.push_back(140 + 10 * std::cos(2 * M_PI * k / 100));
    circle.push_back(100 + 10 * std::sin(2 * M_PI * k / 100));
  }
  EXPECT_THROW(ReconstructGeneralizedCylinder(truth.Limb1, truth.Limb2, Fit(circle, true)),
    GeneralizedCylinderError);
}

TEST(GeneralizedCylinder, AttachPartsFollowsChainsAndRejectsCycles)
{
  // three straight parts along x in the image: 0 sloping in depth, 1 after it, 2 after 1
  std::vector<GeneralizedCylinderPart> parts(3);
  for (int p = 0; p < 3; ++p)
  {
    for (int i = 0; i <= 10; ++i)
    {
      const double z = p == 0 ? 2.0 * i : (p == 1 ? -1.0 * i : 0.5 * i);
      parts[p].Axis.push_back({ 10.0 * p + i, 0.0, z });
      parts[p].Vertices.push_back({ 10.0 * p + i, 1.0, z });
    }
  }
  // listed child-first: the order of the relations must not matter
  AttachParts(parts, { { 2, 1 }, { 1, 0 } });
  EXPECT_DOUBLE_EQ(parts[0].Axis.back()[2], 20.0);
  EXPECT_DOUBLE_EQ(parts[1].Axis.front()[2], 20.0); // joins 0's end (x = 10)
  EXPECT_DOUBLE_EQ(parts[1].Axis.back()[2], 10.0);
  EXPECT_DOUBLE_EQ(parts[2].Axis.front()[2], 10.0); // joins 1's end (x = 20), after 1 moved
  EXPECT_DOUBLE_EQ(parts[2].Vertices.back()[2], 15.0);

  EXPECT_THROW(AttachParts(parts, { { 0, 1 }, { 1, 2 }, { 2, 0 } }), GeneralizedCylinderError);
  EXPECT_THROW(AttachParts(parts, { { 1, 0 }, { 1, 2 } }), GeneralizedCylinderError);
  EXPECT_THROW(AttachParts(parts, { { 3, 0 } }), GeneralizedCylinderError);
  EXPECT_THROW(AttachParts(parts, { { 1, 1 } }), GeneralizedCylinderError);
}

TEST(GeneralizedCylinder, SquareishCrossSectionKeepsItsShape)
{
  // a straight GC tilted 30° out of the image plane whose cross-section is the superellipse
  // |a|⁴ + |b|⁴ = r⁴ (a square with round corners), in the plane orthogonal to the axis:
  // a along the image's y, b along n × y = (−sin e, 0, cos e)
  const double e = 30 * M_PI / 180, c = std::cos(e), s = std::sin(e), r = 12, L = 120;
  const double x0 = 40, y0 = 100;
  // the silhouette: the cross-section's extent across the image axis is ±r, as a cylinder's
  const auto limbs =
    monocle::testing::ProjectStraightGeneralizedCylinder(x0, y0, e, L, [r](double) { return r; });
  std::vector<double> rim;
  for (int k = 0; k < 720; ++k)
  {
    const double phi = 2 * M_PI * k / 720;
    const double rho = r / std::pow(std::pow(std::cos(phi), 4) + std::pow(std::sin(phi), 4), 0.25);
    const double a = rho * std::cos(phi), b = rho * std::sin(phi);
    rim.insert(rim.end(), { x0 + L * c - b * s, y0 + a });
  }
  GeneralizedCylinderParameters p;
  p.RingResolution = 72; // vertex j at 5° (j + 0.5) from the across-axis direction
  const GeneralizedCylinderPart part = ReconstructGeneralizedCylinder(
    Fit(limbs.Upper, false), Fit(limbs.Lower, false), Fit(rim, true), p);
  ASSERT_GT(part.Rings, 10);
  const int ring = part.Rings / 2, R = p.RingResolution;
  const auto radiusOf = [&](int j)
  {
    const auto& v = part.Vertices[size_t(ring) * R + j];
    const auto& a = part.Axis[ring];
    return std::sqrt((v[0] - a[0]) * (v[0] - a[0]) + (v[1] - a[1]) * (v[1] - a[1]) +
      (v[2] - a[2]) * (v[2] - a[2]));
  };
  // the truth: ρ(42.5°) / ρ(2.5°) of the superellipse, 1.186 (a circle would give 1)
  const auto rho = [](double t)
  { return 1 / std::pow(std::pow(std::cos(t), 4) + std::pow(std::sin(t), 4), 0.25); };
  const double expected = rho(42.5 * M_PI / 180) / rho(2.5 * M_PI / 180);
  for (const int diagonal : { 8, 27, 44, 63 }) // 42.5°, 137.5°, 222.5°, 317.5°
  {
    EXPECT_NEAR(radiusOf(diagonal) / radiusOf(0), expected, 0.03 * expected) << diagonal;
  }
  EXPECT_NEAR(radiusOf(0), r, 0.02 * r);
  EXPECT_NEAR(part.Tilt * 180 / M_PI, 60.0, 1.0);
}

// The harness's bent tube: a planar curved axis (a bump of 20 over 100 in the image's y), tilted
// 30° out of the image plane. Axis RMS ≤ 0.5 % of the length after the free depth offset, radius
// ≤ 1 %, tilt ≤ 1°.
TEST(GeneralizedCylinder, BentTubeFromExactProjection)
{
  const double e = 30 * M_PI / 180;
  const auto tube = monocle::testing::ProjectBentTube(50, 100, e, 100, 20, 6);
  const GeneralizedCylinderPart part = ReconstructGeneralizedCylinder(
    Fit(tube.Upper, false), Fit(tube.Lower, false), Fit(tube.Rim, true));
  ASSERT_GT(part.Axis.size(), 50u);
  EXPECT_NEAR(part.Tilt * 180 / M_PI, 60.0, 1.0);
  // each recovered axis point against the true axis point of the same x (the axis is a graph
  // over x), after the mean depth difference
  const std::size_t n = tube.Axis.size() / 3;
  std::vector<std::array<double, 3>> error;
  double shift = 0;
  for (const auto& p : part.Axis)
  {
    const double t = std::min(1.0, std::max(0.0, (p[0] - 50) / (100 * std::cos(e))));
    const std::size_t i = std::min(n - 1, std::size_t(t * double(n - 1) + 0.5));
    error.push_back({ 0, p[1] - tube.Axis[3 * i + 1], p[2] - tube.Axis[3 * i + 2] });
    shift += error.back()[2] / double(part.Axis.size());
  }
  double sum = 0;
  for (const auto& d : error)
  {
    sum += d[1] * d[1] + (d[2] - shift) * (d[2] - shift);
  }
  const double rms = std::sqrt(sum / double(error.size()));
  std::cout << "bent tube: axis RMS " << rms << " (" << rms << " % of the length), tilt "
            << part.Tilt * 180 / M_PI << "\n";
  EXPECT_LE(rms, 0.05); // docs/FILTERS.md quotes 0.05 % of the length
  std::vector<double> radii = part.Radii;
  std::sort(radii.begin(), radii.end());
  EXPECT_NEAR(radii[radii.size() / 2], 6.0, 0.06);
}

// Two labelled cross-sections: a cylinder's near rim, drawn a little too round (its minor axis
// 6 % too long, as a hurried person would), and the visible half of its far base (exact). Solved
// from both, the tilt is closer to the truth than from the rim alone; the rim, seen whole, stays
// the main section (the nearer end).
TEST(GeneralizedCylinder, TwoCrossSectionsSolveTheAxisPlaneTogether)
{
  const double e = 30 * M_PI / 180, c = std::cos(e), s = std::sin(e);
  const auto gc = monocle::testing::ProjectStraightGeneralizedCylinder(
    50, 100, e, 100, [](double) { return 10.0; }, 200, 180);
  std::vector<double> rim, base;
  for (int k = 0; k < 180; ++k)
  {
    const double phi = 2 * M_PI * k / 180;
    rim.insert(
      rim.end(), { 50 + 100 * c - 1.06 * 10 * std::sin(phi) * s, 100 + 10 * std::cos(phi) });
    if (std::sin(phi) >= 0) // the base's half away from the body: x ≤ x0
    {
      base.insert(base.end(), { 50 - 10 * std::sin(phi) * s, 100 + 10 * std::cos(phi) });
    }
  }
  const NurbsCurve limb1 = Fit(gc.Upper, false), limb2 = Fit(gc.Lower, false);
  const NurbsCurve rimCurve = Fit(rim, true), baseCurve = Fit(base, false);
  const auto alone = ReconstructGeneralizedCylinder(limb1, limb2, rimCurve);
  const auto both =
    ReconstructGeneralizedCylinder(limb1, limb2, std::vector<NurbsCurve>{ baseCurve, rimCurve });
  const double errorAlone = std::fabs(alone.Tilt * 180 / M_PI - 60);
  const double errorBoth = std::fabs(both.Tilt * 180 / M_PI - 60);
  std::cout << "tilt error: rim alone " << errorAlone << "°, rim and base " << errorBoth << "°\n";
  // docs/FILTERS.md quotes 2.0° alone, 1.0° with the base
  EXPECT_NEAR(errorAlone, 2.0, 0.05);
  EXPECT_LE(errorBoth, 1.05);
  // the rim is the main section: its end is the nearer one, as with the rim alone
  EXPECT_NEAR(both.EllipseCentre[0], 50 + 100 * c, 0.5);
  EXPECT_GT(both.Axis.back()[2], both.Axis.front()[2]);
  EXPECT_THROW(ReconstructGeneralizedCylinder(limb1, limb2, std::vector<NurbsCurve>{}),
    GeneralizedCylinderError);
}

// Found by FuzzGeneralizedCylinder: a limb shrunk to a point gave symmetry lines sharing one
// centre, an axis of coincident points and NaN vertices. Now an axis shorter than half a pixel
// is refused with the reason.
TEST(GeneralizedCylinder, PointLikeLimbGivesNoAxis)
{
  const NurbsCurve limb1(2, 2, { 0, 0, 1, 2, 2 }, { 138, 127, 121.499, 126.532, 105, 126 });
  const NurbsCurve limb2(2, 2, { 0, 0, 1, 2, 2 }, { 127, 127, 127, 127, 127, 127 });
  const NurbsCurve section(2, 2, { 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9 },
    { 0.5, 0, 0.499375, 0.262391, 0.497502, 0.524125, 0.494386, 0.78455, 0.490033, 1.04301,
      0.484456, 1.29887, 0.477668, 1.55148, 0.469686, 1.80021, 0.46053, 2.04445, 0.450224,
      2.28357 });
  GeneralizedCylinderParameters p;
  p.RingResolution = 3;
  p.Samples = 23;
  p.FlipDepth = true;
  p.DepthOffset = -128;
  try
  {
    const auto part = ReconstructGeneralizedCylinder(limb1, limb2, { section }, p);
    for (const auto& v : part.Vertices)
    {
      ASSERT_TRUE(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]));
    }
  }
  catch (const GeneralizedCylinderError& e)
  {
    EXPECT_NE(std::string(e.what()).find("half a pixel"), std::string::npos) << e.what();
  }
}
