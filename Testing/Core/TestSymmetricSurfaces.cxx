// SPDX-License-Identifier: BSD-3-Clause
// §4.2 ground truth: a house-like prism (a pentagonal gable profile extruded across its
// symmetry plane X = 0) seen orthographically from a non-accidental view. Its exactly projected
// edges, some partly occluded, are reconstructed by monocle::ReconstructSymmetricSurfaces and
// compared with the true 3-D corners, the hidden ones included.
#include "SymmetricSurfaces.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;

// the profile in the object's (Y, Z) plane: walls 40 high, 80 deep, the ridge at 60
const double Profile[5][2] = { { 0, 0 }, { 40, 0 }, { 60, 40 }, { 40, 80 }, { 0, 80 } };
constexpr double HalfWidth = 30;

struct View
{
  double R[3][3];
  P3 Camera(double X, double Y, double Z) const
  {
    P3 c{};
    for (int i = 0; i < 3; ++i)
    {
      c[i] = R[i][0] * X + R[i][1] * Y + R[i][2] * Z;
    }
    c[0] += 150;
    c[1] += 100;
    return c;
  }
  P2 Image(double X, double Y, double Z) const
  {
    const P3 c = this->Camera(X, Y, Z);
    return { c[0], c[1] };
  }
  // the true symmetry direction and angle (normal R e_x, turned to face the viewer)
  void Symmetry(P2& s, double& alpha) const
  {
    double n[3] = { R[0][0], R[1][0], R[2][0] };
    if (n[2] < 0)
    {
      n[0] = -n[0];
      n[1] = -n[1];
      n[2] = -n[2];
    }
    const double h = std::hypot(n[0], n[1]);
    s = { n[0] / h, n[1] / h };
    alpha = std::acos(n[2]) * 180 / M_PI;
  }
};

View MakeView(double yawDegrees, double pitchDegrees)
{
  const double y = yawDegrees * M_PI / 180, p = pitchDegrees * M_PI / 180;
  // R = Rx(pitch) · Ry(yaw)
  const double ry[3][3] = { { std::cos(y), 0, std::sin(y) }, { 0, 1, 0 },
    { -std::sin(y), 0, std::cos(y) } };
  const double rx[3][3] = { { 1, 0, 0 }, { 0, std::cos(p), -std::sin(p) },
    { 0, std::sin(p), std::cos(p) } };
  View v{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        v.R[i][j] += rx[i][k] * ry[k][j];
      }
    }
  }
  return v;
}

monocle::NurbsCurve Segment(const P2& a, const P2& b)
{
  return monocle::NurbsCurve(2, 2, { 0, 0, 1, 1 }, { a[0], a[1], b[0], b[1] });
}

P2 Lerp(const P2& a, const P2& b, double t)
{
  return { a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t };
}

double Distance(const P3& a, const P3& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The visible edges. Right gable (X = +30): its 5 edges, curves 0–4. Left gable: the two roof
// edges (curves 5, 6, complete) and the front wall's upper 40 % (curve 7; the rest is hidden).
// Transverse edges along X (parallel to the symmetry direction): ridge (8), front eave (9).
// Pairs: 1–6, 2–5 (roof edges), 0–7 (front wall). Surfaces: 0 = right gable (mirrored: the left
// gable), 1 = front roof panel (across the plane: its own mirror image).
struct House
{
  View Camera;
  std::vector<monocle::SymmetricCurve> Curves;
  std::vector<monocle::SymmetrySurface> Surfaces;
  P2 Right[5], Left[5];

  explicit House(const View& view)
    : Camera(view)
  {
    for (int k = 0; k < 5; ++k)
    {
      Right[k] = view.Image(HalfWidth, Profile[k][0], Profile[k][1]);
      Left[k] = view.Image(-HalfWidth, Profile[k][0], Profile[k][1]);
    }
    for (int k = 0; k < 5; ++k)
    {
      Curves.push_back({ Segment(Right[k], Right[(k + 1) % 5]), -1 });
    }
    Curves.push_back({ Segment(Left[2], Left[3]), 2 });                     // 5 ↔ 2
    Curves.push_back({ Segment(Left[1], Left[2]), 1 });                     // 6 ↔ 1
    Curves.push_back({ Segment(Lerp(Left[0], Left[1], 0.6), Left[1]), 0 }); // 7 ↔ 0
    Curves[0].Partner = 7;
    Curves[1].Partner = 6;
    Curves[2].Partner = 5;
    Curves.push_back({ Segment(Right[2], Left[2]), -1 }); // 8 ridge
    Curves.push_back({ Segment(Right[1], Left[1]), -1 }); // 9 front eave
    Surfaces.push_back({ 0, { 0, 1, 2, 3, 4 }, true });
    Surfaces.push_back({ 1, { 1, 8, 6, 9 }, true });
  }

  P3 TrueRight(int k) const { return Camera.Camera(HalfWidth, Profile[k][0], Profile[k][1]); }
  P3 TrueLeft(int k) const { return Camera.Camera(-HalfWidth, Profile[k][0], Profile[k][1]); }
};

// the vertex of `mesh` shown at image position p
const monocle::SymmetricPoint* VertexAt(const monocle::SymmetricSurfaceMesh& mesh, const P2& p)
{
  const monocle::SymmetricPoint* best = nullptr;
  double bestDistance = 1e-6;
  for (const auto& v : mesh.Vertices)
  {
    const double d = std::hypot(v.Image[0] - p[0], v.Image[1] - p[1]);
    if (d < bestDistance)
    {
      bestDistance = d;
      best = &v;
    }
  }
  return best;
}
} // namespace

TEST(SymmetricSurfaces, HouseCornersAndHiddenGableFromExactEdges)
{
  for (const auto& angles : { std::array<double, 2>{ 35, 40 }, std::array<double, 2>{ -50, 40 },
         std::array<double, 2>{ 60, 35 } })
  {
    House house(MakeView(angles[0], angles[1]));
    P2 s;
    double trueAlpha;
    house.Camera.Symmetry(s, trueAlpha);
    // α from one known length ratio: the width (60, across the plane) over the depth of the
    // eaves (80, in the plane): the ridge's mirror ends, and the midpoints of the eaves' ends
    const P2 m0 = Lerp(house.Right[1], house.Left[1], 0.5);
    const P2 m1 = Lerp(house.Right[3], house.Left[3], 0.5);
    const double alpha = monocle::PlaneAngleFromLengthRatio(
      s, { house.Right[2], house.Left[2] }, { m0, m1 }, 60.0 / 80.0);
    EXPECT_NEAR(alpha, trueAlpha, 1e-6) << angles[0] << ", " << angles[1];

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
    ASSERT_EQ(result.Surfaces.size(), 3u); // the gable, its mirror, the roof panel (its own)
    const auto& gable = result.Surfaces[0];
    const auto& hidden = result.Surfaces[1];
    ASSERT_TRUE(hidden.Mirrored);
    EXPECT_FALSE(result.Surfaces[2].Mirrored);

    // every corner: the visible gable's and (hidden) its mirror's; depth known up to a shift
    std::vector<P3> got, truth;
    for (int k = 0; k < 5; ++k)
    {
      const auto* v = VertexAt(gable, house.Right[k]);
      const auto* w = VertexAt(hidden, house.Right[k]);
      ASSERT_TRUE(v && w);
      got.push_back(v->Position);
      truth.push_back(house.TrueRight(k));
      got.push_back(w->Position);
      truth.push_back(house.TrueLeft(k));
    }
    double shift = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
    {
      shift += (truth[i][2] - got[i][2]) / double(got.size());
    }
    double lo[3] = { 1e9, 1e9, 1e9 }, hi[3] = { -1e9, -1e9, -1e9 }, sum = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
    {
      got[i][2] += shift;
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

    // the left front wall's hidden lower part: curve 7's occluded points reach the true corner
    const auto& wall = result.Edges[7];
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

// §4.2.3's claim: α is only an aspect ratio. Along the symmetry axis lengths stay, in the plane
// across the axis they scale as 1 / cos α, across the plane as 1 / sin α.
TEST(SymmetricSurfaces, PlaneAngleOnlyChangesTheAspectRatio)
{
  House house(MakeView(35, 40));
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
  House house(MakeView(35, 40));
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
  EXPECT_THROW(monocle::PlaneAngleFromLengthRatio(
                 s, { P2{ 0, 0 }, P2{ 10, 0 } }, { P2{ 0, 0 }, P2{ 0, 10 } }, 1e-6),
    monocle::SymmetryError);
}
