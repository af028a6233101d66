// SPDX-License-Identifier: BSD-3-Clause
// §4.2 ground truth: a house-like prism (a pentagonal gable profile extruded across its
// symmetry plane X = 0) seen orthographically from a non-accidental view. Its exactly projected
// edges, some partly occluded, are reconstructed by monocle::ReconstructSymmetricSurfaces and
// compared with the true 3-D corners, the hidden ones included.
#include "SymmetricSurfaces.h"
#include "SymmetricTruth.h"

#include <gtest/gtest.h>

#include "TestSymmetricSurfacesHelpers.h"
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

// Every corner of the prism's right face (`face`) and of its hidden mirror (`hidden`): the
// reconstructed positions with the free depth offset removed (`shift`, the mean depth
// difference, added) and the true ones. False when a corner has no vertex.
template <class Prism>
bool FaceCorners(const Prism& house, const monocle::SymmetricSurfaceMesh& face,
  const monocle::SymmetricSurfaceMesh& hidden, std::vector<P3>& got, std::vector<P3>& truth,
  double& shift)
{
  for (int k = 0; k < int(house.Profile.size()); ++k)
  {
    const auto* v = VertexAt(face, house.Right[std::size_t(k)]);
    const auto* w = VertexAt(hidden, house.Right[std::size_t(k)]);
    if (!v || !w)
    {
      return false;
    }
    got.push_back(v->Position);
    truth.push_back(house.TrueRight(k));
    got.push_back(w->Position);
    truth.push_back(house.TrueLeft(k));
  }
  shift = 0;
  for (std::size_t i = 0; i < got.size(); ++i)
  {
    shift += (truth[i][2] - got[i][2]) / double(got.size());
  }
  for (P3& p : got)
  {
    p[2] += shift;
  }
  return true;
}

// Reconstructs `house` with α fixed from the known ratio of its width to the in-plane distance
// between profile vertices a and b, and compares every corner (the hidden ones included) and the
// hidden part of the partly visible left edge 0 with the truth.
template <class Prism>
void CheckPrism(const Prism& house, int a, int b, const std::array<double, 2>& angles)
{
  {
    P2 s;
    double trueAlpha;
    house.Camera.Symmetry(s, trueAlpha);
    // α from one known length ratio: the width (60, across the plane) over the depth of the
    // eaves (80, in the plane): the ridge's mirror ends, and the midpoints of the eaves' ends
    const P2 m0 = Lerp(house.Right[std::size_t(a)], house.Left[std::size_t(a)], 0.5);
    const P2 m1 = Lerp(house.Right[std::size_t(b)], house.Left[std::size_t(b)], 0.5);
    const double inPlane =
      std::hypot(house.Profile[std::size_t(a)][0] - house.Profile[std::size_t(b)][0],
        house.Profile[std::size_t(a)][1] - house.Profile[std::size_t(b)][1]);
    const double alpha = monocle::PlaneAngleFromLengthRatio(
      s, { house.Right[0], house.Left[0] }, { m0, m1 }, 2 * house.HalfWidth / inPlane);
    EXPECT_NEAR(alpha, trueAlpha, 1e-6) << angles[0] << ", " << angles[1];
    // the same α from the camera's tilt: the prism stands on level ground (its Y is up), the
    // camera pitched by angles[1], so its viewing direction is 90° − pitch from the vertical
    EXPECT_NEAR(monocle::PlaneAngleFromCameraPolarAngle(s, 90 - angles[1]), trueAlpha, 1e-9);
    EXPECT_NEAR(monocle::PlaneAngleFromCameraPolarAngle({ -s[0], s[1] }, 90 - angles[1]), trueAlpha,
      1e-9); // the image's y convention does not matter

    monocle::SymmetricParameters parameters;
    parameters.PlaneAngle = alpha;
    auto result = monocle::ReconstructSymmetricSurfaces(house.Curves, house.Surfaces, parameters);
    EXPECT_TRUE(result.DirectionEstimated);
    // the image fixes s up to its sign (the Necker reversal): the person flips if needed
    const double agreement = result.Direction[0] * s[0] + result.Direction[1] * s[1];
    EXPECT_LT(std::acos(std::min(1.0, std::fabs(agreement))) * 180 / M_PI, 0.01);
    EXPECT_LT(result.DirectionResidual, 0.01);
    if (agreement < 0)
    {
      parameters.FlipDepth = true;
      result = monocle::ReconstructSymmetricSurfaces(house.Curves, house.Surfaces, parameters);
    }
    ASSERT_EQ(result.Surfaces.size(), house.Surfaces.size() + 1); // the face's mirror added
    const auto& gable = result.Surfaces[0];
    const auto& hidden = result.Surfaces[1];
    ASSERT_TRUE(hidden.Mirrored);
    EXPECT_FALSE(result.Surfaces.back().Mirrored); // the panels are their own mirror images

    // every corner: the visible gable's and (hidden) its mirror's; depth known up to a shift
    std::vector<P3> got, truth;
    double shift = 0;
    ASSERT_TRUE(FaceCorners(house, gable, hidden, got, truth, shift));
    double lo[3] = { 1e9, 1e9, 1e9 }, hi[3] = { -1e9, -1e9, -1e9 }, sum = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
    {
      sum += Distance(got[i], truth[i]) * Distance(got[i], truth[i]);
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], truth[i][c]);
        hi[c] = std::max(hi[c], truth[i][c]);
      }
    }
    const double diagonal = Distance({ lo[0], lo[1], lo[2] }, { hi[0], hi[1], hi[2] });
    const double rms = std::sqrt(sum / double(got.size()));
    EXPECT_LT(rms, 0.01 * diagonal);
    EXPECT_LT(rms, 1e-6 * diagonal) << "exact edges give the exact corners";

    // the hidden part of left edge 0: its occluded points reach the true corner
    const auto& wall = result.Edges[house.Profile.size()]; // left edge 0, partly hidden
    double nearest = 1e9;
    for (const auto& p : wall.Points)
    {
      if (p.Source == monocle::SymmetricPoint::Occluded)
      {
        P3 q = p.Position;
        q[2] += shift;
        nearest = std::min(nearest, Distance(q, house.TrueLeft(0)));
      }
    }
    EXPECT_LT(nearest, 0.01 * diagonal);
    // triangles face the viewer on the visible gable (counter-clockwise in the image)
    for (const auto& t : gable.Triangles)
    {
      const auto& a = gable.Vertices[std::size_t(t[0])].Image;
      const auto& b = gable.Vertices[std::size_t(t[1])].Image;
      const auto& c = gable.Vertices[std::size_t(t[2])].Image;
      EXPECT_GT((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]), 0);
    }
  }
}

TEST(SymmetricSurfaces, HouseCornersAndHiddenGableFromExactEdges)
{
  // α from the width (60) over the eaves' depth (80, vertices 1 and 3)
  for (const auto& angles : { std::array<double, 2>{ 35, 40 }, std::array<double, 2>{ -50, 40 },
         std::array<double, 2>{ 60, 35 } })
  {
    CheckPrism(House(MakeHouseView(angles[0], angles[1])), 1, 3, angles);
  }
}

TEST(SymmetricSurfaces, CarCornersAndHiddenSideFromExactEdges)
{
  // 19 edges; α from the width (50) over the roof's length (35, vertices 3 and 4)
  for (const auto& angles : { std::array<double, 2>{ 20, 25 }, std::array<double, 2>{ -25, 20 },
         std::array<double, 2>{ 60, 45 } })
  {
    CheckPrism(Car(MakeHouseView(angles[0], angles[1])), 3, 4, angles);
  }
}

// Beyond the paper: a face parallel to the symmetry plane (the gable) whose only visible partner is
// one edge (the rest of its edges unpaired) cannot be fitted as a plane (its known points lie on
// one line), but as a plane parallel to the symmetry plane it comes out exact.
TEST(SymmetricSurfaces, ParallelSurfaceNeedsOnlyOneVisiblePair)
{
  House house(MakeHouseView(35, 40));
  P2 s;
  double alpha;
  house.Camera.Symmetry(s, alpha);
  // keep the right roof edge 1 of the gable paired; the other left edges go (they would have no
  // depth), the other right ones stay as unpaired bounds of the gable
  const int kept = 1;
  std::vector<int> index(house.Curves.size(), -1);
  std::vector<monocle::SymmetricCurve> curves;
  for (std::size_t k = 0; k < house.Curves.size(); ++k)
  {
    const int partner = house.Curves[k].Partner;
    const bool leftEdge = k >= house.Profile.size() && partner >= 0;
    if (!leftEdge || partner == kept)
    {
      index[k] = int(curves.size());
      curves.push_back(house.Curves[k]);
    }
  }
  const int keptPartner = house.Curves[std::size_t(kept)].Partner;
  for (std::size_t k = 0; k < house.Curves.size(); ++k)
  {
    if (index[k] >= 0)
    {
      curves[std::size_t(index[k])].Partner = int(k) == kept ? index[std::size_t(keptPartner)]
        : int(k) == keptPartner                              ? index[std::size_t(kept)]
                                                             : -1;
    }
  }
  for (auto& f : house.Surfaces)
  {
    for (int& c : f.Curves)
    {
      c = index[std::size_t(c)];
    }
  }
  house.Curves = curves;
  monocle::SymmetricParameters parameters;
  parameters.Direction = s;
  parameters.PlaneAngle = alpha;
  try
  {
    monocle::ReconstructSymmetricSurfaces(house.Curves, house.Surfaces, parameters);
    ADD_FAILURE() << "a plane through one line was accepted";
  }
  catch (const monocle::SymmetryError& e)
  {
    EXPECT_NE(std::string(e.what()).find("three off one line"), std::string::npos) << e.what();
  }
  house.Surfaces[0].Parallel = true;
  const auto result =
    monocle::ReconstructSymmetricSurfaces(house.Curves, house.Surfaces, parameters);
  const auto& gable = result.Surfaces[0];
  const auto& hidden = result.Surfaces[1];
  ASSERT_TRUE(hidden.Mirrored);
  std::vector<P3> got, truth;
  double shift = 0;
  ASSERT_TRUE(FaceCorners(house, gable, hidden, got, truth, shift));
  for (std::size_t i = 0; i < got.size(); ++i)
  {
    EXPECT_LT(Distance(got[i], truth[i]), 1e-6 * 100) << i;
  }
  // its normal is the symmetry plane's, on the visible gable and (reflected) its mirror
  const double sinA = std::sin(alpha * M_PI / 180), cosA = std::cos(alpha * M_PI / 180);
  for (const auto& n : gable.Normals)
  {
    EXPECT_NEAR(std::fabs(n[0] * sinA * s[0] + n[1] * sinA * s[1] + n[2] * cosA), 1.0, 1e-9);
  }
  // a side bounded by one straight curve encloses nothing: an error, not a flood through a
  // one-dimensional triangulation (found by Fuzz.SymmetricSurfaces: a null face, SIGSEGV)
  {
    auto sides = house.Surfaces;
    sides.push_back(sides[0]);
    sides.back().Id = 7;
    sides.back().Curves = { kept };
    try
    {
      monocle::ReconstructSymmetricSurfaces(house.Curves, sides, parameters);
      ADD_FAILURE() << "a side on one line was accepted";
    }
    catch (const monocle::SymmetryError& e)
    {
      EXPECT_NE(std::string(e.what()).find("do not enclose a region"), std::string::npos)
        << e.what();
    }
  }
  // without any point of known depth it is a clear error, not a guess
  for (auto& c : house.Curves)
  {
    c.Partner = -1;
  }
  house.Surfaces.resize(1);
  try
  {
    monocle::ReconstructSymmetricSurfaces(house.Curves, house.Surfaces, parameters);
    ADD_FAILURE() << "a parallel surface without a known depth was accepted";
  }
  catch (const monocle::SymmetryError& e)
  {
    EXPECT_NE(std::string(e.what()).find("no point of known depth"), std::string::npos) << e.what();
  }
}

// §4.2.3's claim: α is only an aspect ratio. Along the symmetry axis lengths stay, in the plane
// across the axis they scale as 1 / cos α, across the plane as 1 / sin α.
TEST(SymmetricSurfaces, PlaneAngleOnlyChangesTheAspectRatio)
{
  House house(MakeHouseView(35, 40));
  P2 s;
  double trueAlpha;
  house.Camera.Symmetry(s, trueAlpha);
  struct Measures
  {
    double AlongAxis, InPlane, Across;
  };
  const auto measure = [&](double alpha)
  {
    monocle::SymmetricParameters parameters;
    parameters.PlaneAngle = alpha;
    parameters.Direction = s;
    const auto result =
      monocle::ReconstructSymmetricSurfaces(house.Curves, house.Surfaces, parameters);
    const P3 a = VertexAt(result.Surfaces[0], house.Right[2])->Position; // ridge front, right
    const P3 b = VertexAt(result.Surfaces[1], house.Right[2])->Position; // … its mirror
    const P3 c = VertexAt(result.Surfaces[0], house.Right[4])->Position; // back bottom, right
    const P3 d = VertexAt(result.Surfaces[1], house.Right[4])->Position;
    const P3 m1{ (a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2 };
    const P3 m2{ (c[0] + d[0]) / 2, (c[1] + d[1]) / 2, (c[2] + d[2]) / 2 };
    const double sa = std::sin(alpha * M_PI / 180), ca = std::cos(alpha * M_PI / 180);
    const P3 eu{ -s[1], s[0], 0 }, ev{ ca * s[0], ca * s[1], -sa };
    const P3 dm{ m2[0] - m1[0], m2[1] - m1[1], m2[2] - m1[2] };
    return Measures{ dm[0] * eu[0] + dm[1] * eu[1] + dm[2] * eu[2],
      std::fabs(dm[0] * ev[0] + dm[1] * ev[1] + dm[2] * ev[2]), Distance(a, b) };
  };
  const Measures m30 = measure(30), m60 = measure(60);
  EXPECT_GT(std::fabs(m30.AlongAxis), 10);
  EXPECT_NEAR(m30.AlongAxis, m60.AlongAxis, 1e-9 * std::fabs(m30.AlongAxis));
  EXPECT_NEAR(
    m30.InPlane / m60.InPlane, std::cos(60 * M_PI / 180) / std::cos(30 * M_PI / 180), 1e-9);
  EXPECT_NEAR(m30.Across / m60.Across, std::sin(60 * M_PI / 180) / std::sin(30 * M_PI / 180), 1e-9);
}

TEST(SymmetricSurfaces, ClearErrors)
{
  House house(MakeHouseView(35, 40));
  const auto fails = [](const std::vector<monocle::SymmetricCurve>& curves,
                       const std::vector<monocle::SymmetrySurface>& surfaces,
                       const monocle::SymmetricParameters& parameters, const char* expected)
  {
    try
    {
      monocle::ReconstructSymmetricSurfaces(curves, surfaces, parameters);
    }
    catch (const monocle::SymmetryError& e)
    {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted; expected: " << expected;
  };
  monocle::SymmetricParameters p;
  // a pair whose partner lies off every line along s
  auto curves = house.Curves;
  curves[5].Curve = Segment({ 400, 400 }, { 420, 380 });
  P2 s;
  double alpha;
  house.Camera.Symmetry(s, alpha);
  p.Direction = s;
  fails(curves, {}, p, "no correspondence");
  // a surface with fewer than three points of known depth: the right gable's back wall alone
  fails(house.Curves, { { 7, { 3 }, true } }, p, "surface 7 has");
  // the symmetry direction along the pair's edges
  p.Direction = P2{ house.Right[1][0] - house.Right[0][0], house.Right[1][1] - house.Right[0][1] };
  fails(house.Curves, {}, p, "runs along the symmetry direction");
  p.Direction.reset();
  // nothing to estimate the direction from
  std::vector<monocle::SymmetricCurve> lonely{ { Segment({ 0, 0 }, { 1, 1 }), -1 } };
  fails(lonely, {}, p, "no curve has a symmetric partner");
  // one-sided partner, plane angles out of range
  curves = house.Curves;
  curves[5].Partner = 3;
  fails(curves, {}, p, "does not name it back");
  p.PlaneAngle = 90;
  fails(house.Curves, {}, p, "(0°, 90°)");
  p.PlaneAngle = 45;
  // a curve with no depth at all: not paired and in no surface
  fails(house.Curves, {}, p, "curve 3 has no depth");
  // a pair of closed curves around the same centre: no direction to estimate (found by
  // FuzzSymmetricSurfaces, which read past an empty vector here)
  std::vector<double> ring;
  for (int k = 0; k < 40; ++k)
  {
    ring.push_back(50 + 10 * std::cos(2 * M_PI * k / 40));
    ring.push_back(50 + 10 * std::sin(2 * M_PI * k / 40));
  }
  monocle::NurbsFitParameters fit;
  const auto circle = monocle::FitNurbs(ring.data(), 40, true, fit).Curve;
  fails({ { circle, 1 }, { circle, 0 } }, {}, p, "ends coincide");
  EXPECT_THROW(monocle::PlaneAngleFromLengthRatio(
                 s, { P2{ 0, 0 }, P2{ 10, 0 } }, { P2{ 0, 0 }, P2{ 0, 10 } }, 1e-6),
    monocle::SymmetryError);
  EXPECT_THROW(monocle::PlaneAngleFromCameraPolarAngle({ 0, 0 }, 35), monocle::SymmetryError);
  EXPECT_THROW(monocle::PlaneAngleFromCameraPolarAngle(s, 0), monocle::SymmetryError);
  EXPECT_THROW(monocle::PlaneAngleFromCameraPolarAngle(s, 91), monocle::SymmetryError);
  EXPECT_THROW(monocle::PlaneAngleFromCameraPolarAngle(s, std::nan("")), monocle::SymmetryError);
  // a level camera: a level normal shown along the image's y would point at the viewer (the
  // plane face-on); one along its x lies in the image (the plane edge-on)
  EXPECT_THROW(monocle::PlaneAngleFromCameraPolarAngle({ 0, 1 }, 90), monocle::SymmetryError);
  EXPECT_THROW(monocle::PlaneAngleFromCameraPolarAngle({ 1, 0 }, 90), monocle::SymmetryError);
}

// Beyond the paper: a curved panel. A barrel roof Y = 40 + c (W² − X²) between Z = 0 and Z = 80,
// symmetric across X = 0, bounded by its two straight side edges (a pair) and its front and back
// arcs, each traced as two halves (pairs). A plane cannot hold it; the quadric does, to within
// 2.5 % of the object's size along the roof's crown (which no curve touches), 8 times closer
// than the plane.
TEST(SymmetricSurfaces, CurvedRoofNeedsTheQuadric)
{
  const double W = 30, c = 0.01, L = 80;
  const auto view = MakeHouseView(35, 40);
  const auto roof = [&](double X, double Z) { return view.Camera(X, 40 + c * (W * W - X * X), Z); };
  const auto image = [&](double X, double Z)
  {
    const auto p = roof(X, Z);
    return P2{ p[0], p[1] };
  };
  // a polyline fitted as a NURBS curve
  const auto curve = [&](double X0, double Z0, double X1, double Z1)
  {
    std::vector<double> xy;
    for (int i = 0; i <= 40; ++i)
    {
      const P2 p = image(X0 + (X1 - X0) * i / 40, Z0 + (Z1 - Z0) * i / 40);
      xy.push_back(p[0]);
      xy.push_back(p[1]);
    }
    monocle::NurbsFitParameters fit;
    fit.Tolerance = 0.01;
    return monocle::FitNurbs(xy.data(), 41, false, fit).Curve;
  };
  std::vector<monocle::SymmetricCurve> curves = {
    { curve(W, 0, W, L), 1 }, { curve(-W, 0, -W, L), 0 }, // the side edges
    { curve(0, 0, W, 0), 3 }, { curve(0, 0, -W, 0), 2 },  // the front arc's halves
    { curve(0, L, W, L), 5 }, { curve(0, L, -W, L), 4 },  // the back arc's halves
  };
  P2 s;
  double alpha;
  view.Symmetry(s, alpha);
  monocle::SymmetricParameters parameters;
  parameters.Direction = s;
  parameters.PlaneAngle = alpha;
  double errors[2];
  for (int quadric = 0; quadric < 2; ++quadric)
  {
    const auto result = monocle::ReconstructSymmetricSurfaces(
      curves, { { 0, { 0, 2, 3, 1, 5, 4 }, false, quadric == 1 } }, parameters);
    ASSERT_EQ(result.Surfaces.size(), 1u);
    const auto& mesh = result.Surfaces[0];
    EXPECT_EQ(mesh.Normals.size(), mesh.Vertices.size());
    const auto depth = [&](double x, double y)
    {
      const auto& m = mesh.Model;
      return m[0] * x * x + m[1] * x * y + m[2] * y * y + m[3] * x + m[4] * y + m[5];
    };
    // the depth offset: the first side edge's paired points are exact
    const P3 corner = roof(W, L / 2);
    const double shift = corner[2] - depth(corner[0], corner[1]);
    double worst = 0;
    for (int i = 0; i <= 20; ++i)
    {
      const P3 crown = roof(0, L * i / 20);
      worst = std::max(worst, std::fabs(depth(crown[0], crown[1]) + shift - crown[2]));
    }
    errors[quadric] = worst;
    if (quadric)
    {
      EXPECT_GT(mesh.Vertices.size(), 50u); // inner vertices for the curvature
    }
  }
  const double size = std::hypot(2 * W, L);
  EXPECT_LT(errors[1], 0.025 * size) << "quadric"; // 1.8 % measured: z(x, y) of a tilted barrel is
  // not exactly quadratic
  EXPECT_GT(errors[0], 5 * errors[1]) << "a plane should not hold the barrel roof";
  std::cout << "crown depth error: plane " << errors[0] << ", quadric " << errors[1] << " (size "
            << size << ")\n";
}

// A chair-like frame (sticks, not a solid): every paired edge's ends — legs, posts, seat sides —
// and the seat and backrest surfaces come back exactly, with α fixed from the seat's width over
// its depth.
TEST(SymmetricSurfaces, ChairFrameFromExactEdges)
{
  for (const auto& angles : { std::array<double, 2>{ 35, 40 }, std::array<double, 2>{ -50, 30 } })
  {
    const monocle::testing::ProjectedChair chair(MakeHouseView(angles[0], angles[1]));
    std::vector<monocle::SymmetricCurve> curves;
    for (std::size_t k = 0; k < chair.Segments.size(); ++k)
    {
      curves.push_back({ Segment(chair.Segments[k][0], chair.Segments[k][1]), chair.Partners[k] });
    }
    P2 s;
    double trueAlpha;
    chair.View.Symmetry(s, trueAlpha);
    // width 40 (the seat's front corners) over depth 40 (the seat sides' midpoints' line)
    const P2 m0 = Lerp(chair.Segments[8][0], chair.Segments[8][1], 0.5);
    const P2 m1 = Lerp(chair.Segments[9][0], chair.Segments[9][1], 0.5);
    monocle::SymmetricParameters parameters;
    parameters.Direction = s;
    parameters.PlaneAngle = monocle::PlaneAngleFromLengthRatio(
      s, { chair.Segments[8][0], chair.Segments[8][1] }, { m0, m1 }, 1.0);
    EXPECT_NEAR(parameters.PlaneAngle, trueAlpha, 1e-6);
    const auto result = monocle::ReconstructSymmetricSurfaces(
      curves, { { 0, chair.Surfaces[0], true }, { 1, chair.Surfaces[1], true } }, parameters);
    ASSERT_EQ(result.Surfaces.size(), 2u); // both across the plane: no mirror images
    double shift = 0, sum = 0, lo[3] = { 1e9, 1e9, 1e9 }, hi[3] = { -1e9, -1e9, -1e9 };
    std::vector<std::pair<P3, P3>> pairs; // (got, truth)
    for (int c = 0; c < 8; ++c)
    {
      // every paired point against the true point of the stick it shows
      const auto& seg = chair.Segments[std::size_t(c)];
      const auto& ends = chair.Ends[std::size_t(c)];
      int paired = 0;
      for (const auto& point : result.Edges[std::size_t(c)].Points)
      {
        if (point.Source != monocle::SymmetricPoint::Paired)
        {
          continue;
        }
        const P2 d{ seg[1][0] - seg[0][0], seg[1][1] - seg[0][1] };
        const double t =
          ((point.Image[0] - seg[0][0]) * d[0] + (point.Image[1] - seg[0][1]) * d[1]) /
          (d[0] * d[0] + d[1] * d[1]);
        pairs.push_back({ point.Position,
          chair.True({ ends[0][0] + t * (ends[1][0] - ends[0][0]),
            ends[0][1] + t * (ends[1][1] - ends[0][1]),
            ends[0][2] + t * (ends[1][2] - ends[0][2]) }) });
        ++paired;
      }
      EXPECT_GT(paired, 150) << "curve " << c;
    }
    for (const auto& p : pairs)
    {
      shift += (p.second[2] - p.first[2]) / double(pairs.size());
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], p.second[std::size_t(k)]);
        hi[k] = std::max(hi[k], p.second[std::size_t(k)]);
      }
    }
    for (auto& p : pairs)
    {
      p.first[2] += shift;
      sum += Distance(p.first, p.second) * Distance(p.first, p.second);
    }
    const double diagonal = Distance({ lo[0], lo[1], lo[2] }, { hi[0], hi[1], hi[2] });
    EXPECT_LT(std::sqrt(sum / double(pairs.size())), 1e-6 * diagonal);
    // the seat is flat and horizontal in the object: its plane holds the true seat corners
    const auto& seat = result.Surfaces[0];
    for (int c : { 6, 7 })
    {
      for (int end = 0; end < 2; ++end)
      {
        const P3 t = chair.True(chair.Ends[std::size_t(c)][std::size_t(end)]);
        const double z = seat.Plane[0] * t[0] + seat.Plane[1] * t[1] + seat.Plane[2] + shift;
        EXPECT_NEAR(z, t[2], 1e-6 * diagonal);
      }
    }
  }
}
