// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §4.1.2 (Filters/Cylinders/Core/GeneralizedCylinder.h), issue 17: tubes
// whose axis plane is oblique to the view, from their exact projections (ProjectPlanarTube).
#include "GeneralizedCylinder.h"
#include "GeneralizedCylinderTruth.h"
#include "NurbsCurve.h"
#include "SharedData.h"
#include "TestGeneralizedCylinderHelpers.h"
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace
{
// Issue 17: how far a reconstructed part is from a ProjectPlanarTube truth. Each recovered
// axis point is compared with the true axis point nearest it in the image (the projected axes
// coincide), in 3-D after the free depth offset (the mean z difference); `necker` compares
// with the truth's depth reversal (z → −z) instead. Also the end tangents' angles (degrees)
// and the worst radius error.
struct TubeError
{
  double AxisRms = 0, Tangent0 = 0, Tangent1 = 0, Radius = 0;
};

TubeError CompareTube(const GeneralizedCylinderPart& part,
  const monocle::testing::ProjectedTube& tube, double r, bool necker = false)
{
  const double s = necker ? -1 : 1;
  const std::size_t n = tube.Axis.size() / 3;
  std::vector<std::array<double, 3>> matched;
  for (const auto& p : part.Axis)
  {
    double best = 1e300;
    std::array<double, 3> q{};
    for (std::size_t i = 0; i + 1 < n; ++i)
    {
      const double* a = &tube.Axis[3 * i];
      const double* b = &tube.Axis[3 * i + 3];
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const double t =
        std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      const double ex = a[0] + t * dx - p[0], ey = a[1] + t * dy - p[1];
      if (ex * ex + ey * ey < best)
      {
        best = ex * ex + ey * ey;
        q = { a[0] + t * dx, a[1] + t * dy, s * (a[2] + t * (b[2] - a[2])) };
      }
    }
    matched.push_back(q);
  }
  double shift = 0;
  for (std::size_t i = 0; i < matched.size(); ++i)
  {
    shift += (part.Axis[i][2] - matched[i][2]) / double(matched.size());
  }
  TubeError e;
  double sum = 0;
  for (std::size_t i = 0; i < matched.size(); ++i)
  {
    const auto& p = part.Axis[i];
    const auto& q = matched[i];
    sum += (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
      (p[2] - shift - q[2]) * (p[2] - shift - q[2]);
  }
  e.AxisRms = std::sqrt(sum / double(matched.size()));
  const double t0[3] = { tube.Tangent0[0], tube.Tangent0[1], s * tube.Tangent0[2] };
  const double t1[3] = { tube.Tangent1[0], tube.Tangent1[1], s * tube.Tangent1[2] };
  const auto angle = [](const std::array<double, 3>& a, const double b[3]) {
    return std::acos(std::clamp(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], -1.0, 1.0)) * 180 / M_PI;
  };
  e.Tangent0 = angle(part.EndTangents[0], t0);
  e.Tangent1 = angle(part.EndTangents[1], t1);
  for (double radius : part.Radii)
  {
    e.Radius = std::max(e.Radius, std::fabs(radius - r) / r);
  }
  return e;
}

// a ring curve as a person traces it: closed when whole, open when a visible half
NurbsCurve FitRing(const std::vector<double>& xy, std::size_t whole)
{
  return Fit(xy, xy.size() == whole);
}

void ExpectTubeGoals(const TubeError& e, double length)
{
  EXPECT_LE(e.AxisRms, 0.005 * length); // issue 17's goals: axis ≤ 0.5 % of the length,
  EXPECT_LE(e.Radius, 0.01);            // radius ≤ 1 %,
  EXPECT_LE(e.Tangent0, 1.0);           // end tilt ≤ 1°
  EXPECT_LE(e.Tangent1, 1.0);
}

struct PlaneOfAxis
{
  double Origin[3], U[3], V[3];
};

// the axis plane spanned by u = (cos e, 0, sin e) (elevation e out of the image plane) and
// v = cos β ŷ + sin β (−sin e, 0, cos e): β = 0 is the plane whose slope runs along the chord
// (the only one the old straight depth ramp could reproduce), any other β an oblique one
PlaneOfAxis ObliquePlane(double elevationDegrees, double betaDegrees)
{
  const double e = elevationDegrees * M_PI / 180, b = betaDegrees * M_PI / 180;
  return { { 50, 100, 0 }, { std::cos(e), 0, std::sin(e) },
    { -std::sin(b) * std::sin(e), std::cos(b), std::sin(b) * std::cos(e) } };
}
} // namespace

// Issue 17, item 1: an arched tube (w = 25 sin πt over 100, radius 6) whose axis plane is
// oblique (e = 35°, β = 40°): the old ramp along the chord came out a tenth of the length off.
// Both ends as they are seen: the last end's cap faces the viewer (its ring whole), the first
// end's does not (the visible half of its ring). The ellipses fix the plane; the ring seen
// whole fixes the sign (Coverage).
TEST(GeneralizedCylinder, ObliqueBentTubeFromBothEnds)
{
  const PlaneOfAxis plane = ObliquePlane(35, 40);
  const auto tube = monocle::testing::ProjectPlanarTube(
    plane.Origin, plane.U, plane.V, 100, [](double t) { return 25 * std::sin(M_PI * t); },
    [](double t) { return 25 * M_PI * std::cos(M_PI * t); }, 6);
  ASSERT_GT(tube.Tangent0[2], 0); // the truth is the case described: the base faces away,
  ASSERT_GT(tube.Tangent1[2], 0); // the rim towards the viewer
  ASSERT_LT(tube.BaseSeen.size(), tube.Base.size());
  ASSERT_EQ(tube.RimSeen.size(), tube.Rim.size());
  const NurbsCurve limb1 = Fit(tube.Upper, false), limb2 = Fit(tube.Lower, false);
  const auto part = ReconstructGeneralizedCylinder(limb1, limb2,
    std::vector<NurbsCurve>{
      FitRing(tube.BaseSeen, tube.Base.size()), FitRing(tube.RimSeen, tube.Rim.size()) });
  const TubeError e = CompareTube(part, tube, 6);
  std::cout << "oblique arch: axis RMS " << e.AxisRms << " px (" << 100 * e.AxisRms / tube.Length
            << " % of " << tube.Length << "), end tangents " << e.Tangent0 << "° / " << e.Tangent1
            << "°, radius " << 100 * e.Radius << " %\n";
  ExpectTubeGoals(e, tube.Length);
  EXPECT_EQ(part.Depth, GeneralizedCylinderDepth::Coverage);
  EXPECT_FALSE(part.AxisPlaneAssumed);
  EXPECT_FALSE(part.DepthFlipped);
  // the rim, seen whole, gives the shape
  EXPECT_NEAR(part.EllipseCentre[0], tube.Axis[tube.Axis.size() - 3], 0.5);

  // both rings given whole: coverage ties, the sign is the documented default (the ring on
  // the right, the ends being level, faces the viewer) and is reported; the shape is the truth
  // or its depth reversal, and FlipDepth gives the other
  const std::vector<NurbsCurve> whole{ Fit(tube.Base, true), Fit(tube.Rim, true) };
  const auto tie = ReconstructGeneralizedCylinder(limb1, limb2, whole);
  EXPECT_EQ(tie.Depth, GeneralizedCylinderDepth::UpperSectionFaces);
  GeneralizedCylinderParameters flip;
  flip.FlipDepth = true;
  const auto flipped = ReconstructGeneralizedCylinder(limb1, limb2, whole, flip);
  EXPECT_TRUE(flipped.DepthFlipped);
  const bool reversed = CompareTube(tie, tube, 6).AxisRms > CompareTube(tie, tube, 6, true).AxisRms;
  ExpectTubeGoals(CompareTube(tie, tube, 6, reversed), tube.Length);
  ExpectTubeGoals(CompareTube(flipped, tube, 6, !reversed), tube.Length);
}

// Issue 17, item 1: a helix-free S-bend (w = 15 sin 2πt (1 − t/2): one inflection, end
// directions 43° and 25° from the chord in the plane) in a tilted, oblique plane (e = 30°,
// β = −35°); and a symmetric S (w = 10 sin 2πt, parallel ends) in the plane sloping along the
// chord, where the ends measure nothing across the chord and the plane is assumed (reported).
TEST(GeneralizedCylinder, SBendInATiltedPlane)
{
  {
    const PlaneOfAxis plane = ObliquePlane(30, -35);
    const auto tube = monocle::testing::ProjectPlanarTube(
      plane.Origin, plane.U, plane.V, 100,
      [](double t) { return 15 * std::sin(2 * M_PI * t) * (1 - t / 2); },
      [](double t) {
        return 15 * (2 * M_PI * std::cos(2 * M_PI * t) * (1 - t / 2) - std::sin(2 * M_PI * t) / 2);
      },
      5);
    const auto part = ReconstructGeneralizedCylinder(Fit(tube.Upper, false), Fit(tube.Lower, false),
      std::vector<NurbsCurve>{
        FitRing(tube.BaseSeen, tube.Base.size()), FitRing(tube.RimSeen, tube.Rim.size()) });
    const TubeError e = CompareTube(part, tube, 5);
    std::cout << "oblique S-bend: axis RMS " << e.AxisRms << " px ("
              << 100 * e.AxisRms / tube.Length << " %), end tangents " << e.Tangent0 << "° / "
              << e.Tangent1 << "°, radius " << 100 * e.Radius << " %, evidence " << int(part.Depth)
              << "\n";
    ExpectTubeGoals(e, tube.Length);
    EXPECT_FALSE(part.AxisPlaneAssumed);
  }
  {
    const PlaneOfAxis plane = ObliquePlane(30, 0);
    const auto tube = monocle::testing::ProjectPlanarTube(
      plane.Origin, plane.U, plane.V, 100, [](double t) { return 10 * std::sin(2 * M_PI * t); },
      [](double t) { return 20 * M_PI * std::cos(2 * M_PI * t); }, 5);
    const auto part = ReconstructGeneralizedCylinder(Fit(tube.Upper, false), Fit(tube.Lower, false),
      std::vector<NurbsCurve>{
        FitRing(tube.BaseSeen, tube.Base.size()), FitRing(tube.RimSeen, tube.Rim.size()) });
    const TubeError e = CompareTube(part, tube, 5);
    std::cout << "symmetric S-bend: axis RMS " << e.AxisRms << " px ("
              << 100 * e.AxisRms / tube.Length << " %), end tangents " << e.Tangent0 << "° / "
              << e.Tangent1 << "°\n";
    ExpectTubeGoals(e, tube.Length);
    EXPECT_TRUE(part.AxisPlaneAssumed);
    EXPECT_EQ(part.Depth, GeneralizedCylinderDepth::Coverage);
  }
}

// Issue 17, item 2: a cylinder standing upright seen slightly from above (axis 15° out of the
// image plane, rim ratio 0.26), its rim and its base both traced whole, with 0.3 px of hand
// noise. Coverage ties (≈ 1 each) and used to decide the depth on the noise (29 % / 24 % axis
// error); now the section higher in the image faces the viewer, on every noise draw, reported
// as UpperSectionFaces, and FlipDepth turns it over.
TEST(GeneralizedCylinder, TwoWholeEndsDoNotFlipOnNoise)
{
  const double e = 15 * M_PI / 180;
  const double origin[3] = { 100, 50, 0 }, u[3] = { 0, std::cos(e), std::sin(e) },
               v[3] = { 1, 0, 0 };
  const auto tube = monocle::testing::ProjectPlanarTube(
    origin, u, v, 100, [](double) { return 0.0; }, [](double) { return 0.0; }, 20);
  for (unsigned seed = 1; seed <= 8; ++seed)
  {
    SCOPED_TRACE(seed);
    unsigned state = seed * 2654435761u;
    const auto noisy = [&](std::vector<double> xy)
    {
      for (double& c : xy)
      {
        state = state * 1664525u + 1013904223u;
        c += 0.3 * (double(state >> 8) / double(1u << 24) * 2 - 1);
      }
      return Fit(xy, true);
    };
    const std::vector<NurbsCurve> sections{ noisy(tube.Base), noisy(tube.Rim) };
    const NurbsCurve limb1 = Fit(tube.Upper, false), limb2 = Fit(tube.Lower, false);
    const auto part = ReconstructGeneralizedCylinder(limb1, limb2, sections);
    EXPECT_EQ(part.Depth, GeneralizedCylinderDepth::UpperSectionFaces);
    const TubeError error = CompareTube(part, tube, 20);
    if (seed == 1)
    {
      std::cout << "two whole ends: axis RMS " << error.AxisRms << " px, end tangents "
                << error.Tangent0 << "° / " << error.Tangent1 << "°\n";
    }
    EXPECT_LE(error.AxisRms, 0.005 * tube.Length);
    EXPECT_LE(error.Radius, 0.01);
    EXPECT_GT(part.Axis.back()[2], part.Axis.front()[2]); // the rim (upper) is nearer
    GeneralizedCylinderParameters flip;
    flip.FlipDepth = true;
    const auto flipped = ReconstructGeneralizedCylinder(limb1, limb2, sections, flip);
    EXPECT_TRUE(flipped.DepthFlipped);
    EXPECT_LT(flipped.Axis.back()[2], flipped.Axis.front()[2]);
    EXPECT_LE(CompareTube(flipped, tube, 20, true).AxisRms, 0.005 * tube.Length);
  }
}

// Issue 17, item 3: a cross-section traced as a shallow 13-point arc fits an ellipse of no
// width; it read as a tilt of 90° and a flat axis. It is refused with the reason.
TEST(GeneralizedCylinder, NearLineCrossSectionIsRefused)
{
  const Truth truth = Straight(30 * M_PI / 180, 100, [](double) { return 10.0; });
  // a parabola's shallow arc, and three collinear runs bent by a hundredth of a pixel
  std::vector<double> arc, kinked;
  for (int k = 0; k < 13; ++k)
  {
    arc.insert(arc.end(), { 136 + 0.001 * k * k, 90 + 20.0 * k / 12 });
    kinked.insert(kinked.end(), { 136 + (k == 6 ? 0.01 : 0.0), 90 + 20.0 * k / 12 });
  }
  for (const auto* points : { &arc, &kinked })
  {
    try
    {
      const auto part =
        ReconstructGeneralizedCylinder(truth.Limb1, truth.Limb2, Fit(*points, false));
      ADD_FAILURE() << "accepted: tilt " << part.Tilt * 180 / M_PI << "°, ratio "
                    << part.EllipseMinor / part.EllipseMajor;
    }
    catch (const GeneralizedCylinderError& e)
    {
      std::cout << "refused: " << e.what() << "\n";
      EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
    }
  }
}

// Issue 17, item 1, one end seen: the oblique arch of ObliqueBentTubeFromBothEnds with its rim
// alone. One ellipse measures the slope along its end's direction only; the plane's slope across
// the chord is assumed zero, and the result says so (AxisPlaneAssumed, Depth OneSection). The
// rim's ellipse still fixes the axis' direction at its own end (within 1°). An axis that turns
// more than 60° from its chord at the section's end is refused with what to do.
TEST(GeneralizedCylinder, OneEndStatesItsAssumptionOrRefuses)
{
  const PlaneOfAxis plane = ObliquePlane(35, 40);
  const auto arch = monocle::testing::ProjectPlanarTube(
    plane.Origin, plane.U, plane.V, 100, [](double t) { return 25 * std::sin(M_PI * t); },
    [](double t) { return 25 * M_PI * std::cos(M_PI * t); }, 6);
  const auto part = ReconstructGeneralizedCylinder(
    Fit(arch.Upper, false), Fit(arch.Lower, false), Fit(arch.Rim, true));
  EXPECT_TRUE(part.AxisPlaneAssumed);
  EXPECT_EQ(part.Depth, GeneralizedCylinderDepth::OneSection);
  const TubeError e = CompareTube(part, arch, 6);
  std::cout << "oblique arch, rim alone: axis RMS " << e.AxisRms << " px ("
            << 100 * e.AxisRms / arch.Length << " %), rim's end tangent " << e.Tangent1 << "°\n";
  EXPECT_LE(e.Tangent1, 1.0);
  EXPECT_LE(e.Radius, 0.01);

  // a half-circle arch in the image plane: its ends run at 90° to the chord
  const double origin[3] = { 50, 100, 0 }, u[3] = { 1, 0, 0 }, v[3] = { 0, 0.9, 0.436 };
  const auto bow = monocle::testing::ProjectPlanarTube(
    origin, u, v, 100, [](double t) { return 80 * std::sin(M_PI * t); },
    [](double t) { return 80 * M_PI * std::cos(M_PI * t); }, 5);
  try
  {
    ReconstructGeneralizedCylinder(
      Fit(bow.Upper, false), Fit(bow.Lower, false), Fit(bow.Rim, true));
    ADD_FAILURE() << "a section at 60° or more from the chord was accepted";
  }
  catch (const GeneralizedCylinderError& error)
  {
    EXPECT_NE(std::string(error.what()).find("other end"), std::string::npos) << error.what();
  }
}

// Issue 17 asks for scenes the project was not tuned on: 60 random planar tubes (seeded) —
// arches w = b sin πt and asymmetric S-bends w = b sin 2πt (1 − t/2), b in [8, 20] over 100,
// radius 5 — in random oblique planes (e in [15°, 50°], β in [−60°, 60°]), both ends traced as
// seen (whole when the cap faces the viewer, the visible half otherwise). Every one the contract
// reads (ends' image directions 12° or more apart, and not both caps facing the viewer, which is
// read as monotonic) meets the goals; a cap within 1.4° of edge-on, whose ellipse is a line, is
// refused, if at all, with the reason; the rest are counted (measured, not asserted).
TEST(GeneralizedCylinder, RandomObliqueTubesAsSeen)
{
  unsigned state = 17;
  const auto uniform = [&](double lo, double hi)
  {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * double(state >> 8) / double(1u << 24);
  };
  int read = 0, met = 0, parallel = 0, bothFacing = 0, edgeOn = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const double e = uniform(15, 50), beta = uniform(-60, 60), bend = uniform(8, 20);
    const bool arch = trial % 2 == 1;
    const PlaneOfAxis plane = ObliquePlane(e, beta);
    const auto w = [&](double t)
    { return arch ? bend * std::sin(M_PI * t) : bend * std::sin(2 * M_PI * t) * (1 - t / 2); };
    const auto dw = [&](double t)
    {
      return arch
        ? bend * M_PI * std::cos(M_PI * t)
        : bend * (2 * M_PI * std::cos(2 * M_PI * t) * (1 - t / 2) - std::sin(2 * M_PI * t) / 2);
    };
    const auto tube =
      monocle::testing::ProjectPlanarTube(plane.Origin, plane.U, plane.V, 100, w, dw, 5);
    const double a0 = std::atan2(tube.Tangent0[1], tube.Tangent0[0]);
    const double a1 = std::atan2(tube.Tangent1[1], tube.Tangent1[0]);
    const double apart = std::fabs(std::remainder(a1 - a0, 2 * M_PI)) * 180 / M_PI;
    if (apart < 12)
    {
      ++parallel;
      continue;
    }
    if (tube.Tangent0[2] < 0 && tube.Tangent1[2] > 0)
    {
      ++bothFacing;
      continue;
    }
    SCOPED_TRACE("trial " + std::to_string(trial) + ": e " + std::to_string(e) + ", beta " +
      std::to_string(beta) + ", bend " + std::to_string(bend) + (arch ? ", arch" : ", S"));
    if (std::min(std::fabs(tube.Tangent0[2]), std::fabs(tube.Tangent1[2])) < 0.025)
    {
      // a cap seen edge-on (under 1.4° from it): its ellipse is a line, refused with the reason
      ++edgeOn;
      try
      {
        ReconstructGeneralizedCylinder(Fit(tube.Upper, false), Fit(tube.Lower, false),
          std::vector<NurbsCurve>{
            FitRing(tube.BaseSeen, tube.Base.size()), FitRing(tube.RimSeen, tube.Rim.size()) });
      }
      catch (const GeneralizedCylinderError& x)
      {
        EXPECT_NE(std::string(x.what()).find("line"), std::string::npos) << x.what();
      }
      continue;
    }
    ++read;
    GeneralizedCylinderPart part;
    try
    {
      part = ReconstructGeneralizedCylinder(Fit(tube.Upper, false), Fit(tube.Lower, false),
        std::vector<NurbsCurve>{
          FitRing(tube.BaseSeen, tube.Base.size()), FitRing(tube.RimSeen, tube.Rim.size()) });
    }
    catch (const GeneralizedCylinderError& x)
    {
      ADD_FAILURE() << x.what() << " (end elevations " << std::asin(tube.Tangent0[2]) * 180 / M_PI
                    << "°, " << std::asin(tube.Tangent1[2]) * 180 / M_PI << "°)";
      continue;
    }
    const TubeError error = CompareTube(part, tube, 5);
    ExpectTubeGoals(error, tube.Length);
    met += error.AxisRms <= 0.005 * tube.Length && error.Radius <= 0.01 && error.Tangent0 <= 1 &&
      error.Tangent1 <= 1;
  }
  std::cout << "random oblique tubes: " << met << " of " << read << " read by the contract meet "
            << "the goals; " << parallel << " with parallel ends, " << bothFacing
            << " with both caps facing the viewer (not read), " << edgeOn
            << " with a cap edge-on (refused or read)\n";
  // the figures docs/FILTERS.md quotes (the tubes are seeded: the same 60 every run)
  EXPECT_EQ(read, 47);
  EXPECT_EQ(met, read);
  EXPECT_EQ(parallel, 10);
  EXPECT_EQ(bothFacing, 1);
  EXPECT_EQ(edgeOn, 2);
}

// Issue 17: an arch bulging towards the viewer (its depth turns back: both caps face away), both
// ends traced as seen — two visible halves. Read as BothSeenInPart, within the goals.
TEST(GeneralizedCylinder, ArchTurningBackInDepthFromTwoHalves)
{
  const double origin[3] = { 50, 100, 0 }, u[3] = { 1, 0, 0 }, v[3] = { 0, 0.6, 0.8 };
  const auto arch = monocle::testing::ProjectPlanarTube(
    origin, u, v, 100, [](double t) { return 30 * std::sin(M_PI * t); },
    [](double t) { return 30 * M_PI * std::cos(M_PI * t); }, 5);
  ASSERT_GT(arch.Tangent0[2], 0); // both caps face away: −T₀ and T₁ point from the viewer
  ASSERT_LT(arch.Tangent1[2], 0);
  ASSERT_LT(arch.BaseSeen.size(), arch.Base.size());
  ASSERT_LT(arch.RimSeen.size(), arch.Rim.size());
  const auto part = ReconstructGeneralizedCylinder(Fit(arch.Upper, false), Fit(arch.Lower, false),
    std::vector<NurbsCurve>{ Fit(arch.BaseSeen, false), Fit(arch.RimSeen, false) });
  EXPECT_EQ(part.Depth, GeneralizedCylinderDepth::BothSeenInPart);
  const TubeError e = CompareTube(part, arch, 5);
  std::cout << "arch turning back: axis RMS " << e.AxisRms << " px, end tangents " << e.Tangent0
            << "° / " << e.Tangent1 << "°\n";
  ExpectTubeGoals(e, arch.Length);
}
