// SPDX-License-Identifier: BSD-3-Clause
// The synthetic ground-truth harness of §4.2 (exact projections), shared by the Core and filter
// tests and the benchmark: prisms — a polygonal profile extruded across the symmetry plane X = 0
// (a house, a car) — seen orthographically after a yaw about Y and a pitch about X, shifted to
// (150, 100) in the image, with the edges a person would trace (some partly hidden).
#ifndef monocle_SymmetricTruth_h
#define monocle_SymmetricTruth_h

#include <array>
#include <cmath>
#include <vector>

namespace monocle
{
namespace testing
{
using Point2 = std::array<double, 2>;
using Point3 = std::array<double, 3>;

struct HouseView
{
  double R[3][3] = {};

  /// object (X, Y, Z) → camera frame (image x, y, depth z)
  Point3 Camera(double X, double Y, double Z) const
  {
    Point3 c{};
    for (int i = 0; i < 3; ++i)
    {
      c[i] = R[i][0] * X + R[i][1] * Y + R[i][2] * Z;
    }
    c[0] += 150;
    c[1] += 100;
    return c;
  }
  Point2 Image(double X, double Y, double Z) const
  {
    const Point3 c = this->Camera(X, Y, Z);
    return { c[0], c[1] };
  }
  /// the true symmetry direction and plane angle (the normal R e_x, turned to face the viewer)
  void Symmetry(Point2& s, double& alphaDegrees) const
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
    alphaDegrees = std::acos(n[2]) * 180 / M_PI;
  }
};

/// R = Rx(pitch) · Ry(yaw)
inline HouseView MakeHouseView(double yawDegrees, double pitchDegrees)
{
  const double y = yawDegrees * M_PI / 180, p = pitchDegrees * M_PI / 180;
  const double ry[3][3] = { { std::cos(y), 0, std::sin(y) }, { 0, 1, 0 },
    { -std::sin(y), 0, std::cos(y) } };
  const double rx[3][3] = { { 1, 0, 0 }, { 0, std::cos(p), -std::sin(p) },
    { 0, std::sin(p), std::cos(p) } };
  HouseView v;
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

/// A prism: a polygonal profile in the object's (Y, Z) plane extruded to X = ±HalfWidth, seen
/// through `view`. Its visible edges, in this order: the right face's N edges (curve k joins
/// profile vertices k and k + 1); the left face's edges whose Visible fraction is > 0, by edge
/// (a fraction f < 1 keeps the part next to vertex k + 1: the rest is hidden); the transverse
/// edges (along X, parallel to the symmetry direction) at the Transverse vertices. Pairs: right
/// edge k with left edge k. Surfaces: the right face (mirrored: the left face), then per Panel
/// edge k the panel between the two copies of edge k and the transverse edges at its ends (its
/// own mirror image).
struct ProjectedPrism
{
  HouseView View;
  std::vector<Point2> Profile; ///< (Y, Z)
  double HalfWidth = 30;
  std::vector<Point2> Right, Left;             ///< the corners' images
  std::vector<std::array<Point2, 2>> Segments; ///< the visible edges (see above)
  std::vector<int> Partners;                   ///< per edge, −1 for none
  std::vector<std::vector<int>> Surfaces;

  ProjectedPrism(const HouseView& view, const std::vector<Point2>& profile, double halfWidth,
    const std::vector<double>& visible, const std::vector<int>& transverse,
    const std::vector<int>& panels)
    : View(view)
    , Profile(profile)
    , HalfWidth(halfWidth)
  {
    const int n = int(profile.size());
    for (int k = 0; k < n; ++k)
    {
      Right.push_back(
        view.Image(halfWidth, profile[std::size_t(k)][0], profile[std::size_t(k)][1]));
      Left.push_back(
        view.Image(-halfWidth, profile[std::size_t(k)][0], profile[std::size_t(k)][1]));
    }
    std::vector<int> leftOf(std::size_t(n), -1), transverseAt(std::size_t(n), -1);
    for (int k = 0; k < n; ++k)
    {
      Segments.push_back({ Right[std::size_t(k)], Right[std::size_t((k + 1) % n)] });
      Partners.push_back(-1);
    }
    for (int k = 0; k < n; ++k)
    {
      const double f = visible[std::size_t(k)];
      if (f <= 0)
      {
        continue;
      }
      const Point2& a = Left[std::size_t(k)];
      const Point2& b = Left[std::size_t((k + 1) % n)];
      leftOf[std::size_t(k)] = int(Segments.size());
      Partners[std::size_t(k)] = int(Segments.size());
      Partners.push_back(k);
      Segments.push_back({ Point2{ b[0] + f * (a[0] - b[0]), b[1] + f * (a[1] - b[1]) }, b });
    }
    for (int v : transverse)
    {
      transverseAt[std::size_t(v)] = int(Segments.size());
      Segments.push_back({ Right[std::size_t(v)], Left[std::size_t(v)] });
      Partners.push_back(-1);
    }
    std::vector<int> face;
    for (int k = 0; k < n; ++k)
    {
      face.push_back(k);
    }
    Surfaces.push_back(face);
    for (int k : panels)
    {
      Surfaces.push_back({ k, transverseAt[std::size_t((k + 1) % n)], leftOf[std::size_t(k)],
        transverseAt[std::size_t(k)] });
    }
  }

  Point3 TrueRight(int k) const
  {
    return View.Camera(HalfWidth, Profile[std::size_t(k)][0], Profile[std::size_t(k)][1]);
  }
  Point3 TrueLeft(int k) const
  {
    return View.Camera(-HalfWidth, Profile[std::size_t(k)][0], Profile[std::size_t(k)][1]);
  }
};

/// The house: walls 40 high, 80 deep, the ridge at 60, 60 wide. Curves 0–4 the right gable, 5 the
/// upper 40 % of the left front wall, 6 and 7 the left roof edges, 8 the front eave, 9 the ridge.
/// Surfaces: the right gable, the front roof panel.
struct ProjectedHouse : ProjectedPrism
{
  explicit ProjectedHouse(const HouseView& view)
    : ProjectedPrism(view, { { 0, 0 }, { 40, 0 }, { 60, 40 }, { 40, 80 }, { 0, 80 } }, 30,
        { 0.4, 1, 1, 0, 0 }, { 1, 2 }, { 1 })
  {
  }
};

/// A car-like prism, 50 wide and 110 long: bumper, bonnet, windscreen, roof, rear window, boot,
/// rear, floor. The left side shows everything above the bumpers and half of the front bumper;
/// transverse edges at the five upper corners; the four upper panels as surfaces. 19 curves.
struct ProjectedCar : ProjectedPrism
{
  explicit ProjectedCar(const HouseView& view)
    : ProjectedPrism(view,
        { { 0, 0 }, { 14, 0 }, { 16, 25 }, { 30, 40 }, { 30, 75 }, { 18, 95 }, { 14, 110 },
          { 0, 110 } },
        25, { 0.5, 1, 1, 1, 1, 1, 0, 0 }, { 1, 2, 3, 4, 5 }, { 1, 2, 3, 4 })
  {
  }
};
/// A chair-like frame, 40 wide: front legs to the seat (height 40), back legs running on as the
/// posts of the backrest (height 90), the seat 40 deep. Curves: 0–1 the right and left front legs,
/// 2–3 the back legs below the seat, 4–5 the posts above it, 6–7 the seat's sides (pairs: 0–1,
/// 2–3, 4–5, 6–7), 8 the seat's front, 9 its back, 10 the backrest's top rail (transverse).
/// Surfaces: the seat (6, 8, 7, 9) and the backrest (4, 10, 5, 9), both across the plane. Every
/// edge is fully visible; Ends holds each curve's object-space end points.
struct ProjectedChair
{
  HouseView View;
  std::vector<std::array<Point3, 2>> Ends;
  std::vector<std::array<Point2, 2>> Segments;
  std::vector<int> Partners{ 1, 0, 3, 2, 5, 4, 7, 6, -1, -1, -1 };
  std::vector<std::vector<int>> Surfaces{ { 6, 8, 7, 9 }, { 4, 10, 5, 9 } };

  explicit ProjectedChair(const HouseView& view)
    : View(view)
  {
    const double W = 20, H = 40, D = 40, T = 90;
    for (const double x : { W, -W })
    {
      Ends.push_back({ Point3{ x, 0, 0 }, Point3{ x, H, 0 } }); // 0, 1: front legs
    }
    for (const double x : { W, -W })
    {
      Ends.push_back({ Point3{ x, 0, D }, Point3{ x, H, D } }); // 2, 3: back legs
    }
    for (const double x : { W, -W })
    {
      Ends.push_back({ Point3{ x, H, D }, Point3{ x, T, D } }); // 4, 5: posts
    }
    for (const double x : { W, -W })
    {
      Ends.push_back({ Point3{ x, H, 0 }, Point3{ x, H, D } }); // 6, 7: seat sides
    }
    Ends.push_back({ Point3{ W, H, 0 }, Point3{ -W, H, 0 } }); // 8: seat front
    Ends.push_back({ Point3{ W, H, D }, Point3{ -W, H, D } }); // 9: seat back
    Ends.push_back({ Point3{ W, T, D }, Point3{ -W, T, D } }); // 10: top rail
    for (const auto& e : Ends)
    {
      Segments.push_back(
        { view.Image(e[0][0], e[0][1], e[0][2]), view.Image(e[1][0], e[1][1], e[1][2]) });
    }
  }

  Point3 True(const Point3& object) const { return View.Camera(object[0], object[1], object[2]); }
};
} // namespace testing
} // namespace monocle

#endif
