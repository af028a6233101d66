// SPDX-License-Identifier: BSD-3-Clause
// The synthetic ground-truth harness of §4.2 (exact projections), shared by the Core and filter
// tests and the benchmark: a house-like prism — a pentagonal gable profile (walls 40 high, 80
// deep, the ridge at 60) extruded across its symmetry plane X = 0 to ±30 — seen orthographically
// after a yaw about Y and a pitch about X, shifted to (150, 100) in the image.
//
// The visible edges, as a person would trace them. Right gable (X = +30): its 5 edges, curves
// 0–4. Left gable: the two roof edges (5, 6) and the upper 40 % of the front wall (7: the rest is
// hidden). Transverse edges along X (parallel to the symmetry direction): the ridge (8) and the
// front eave (9). Pairs: 0–7, 1–6, 2–5. Surfaces: 0 = the right gable (mirrored: the left one),
// 1 = the front roof panel (across the plane: its own mirror image).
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

struct ProjectedHouse
{
  static constexpr double Profile[5][2] = { { 0, 0 }, { 40, 0 }, { 60, 40 }, { 40, 80 },
    { 0, 80 } };
  static constexpr double HalfWidth = 30;

  HouseView View;
  Point2 Right[5], Left[5];                    ///< the corners' images
  std::vector<std::array<Point2, 2>> Segments; ///< the 10 visible edges (see above)
  std::vector<int> Partners;                   ///< per edge, −1 for none
  std::vector<std::vector<int>> Surfaces;      ///< surface 0, surface 1

  explicit ProjectedHouse(const HouseView& view)
    : View(view)
  {
    for (int k = 0; k < 5; ++k)
    {
      Right[k] = view.Image(HalfWidth, Profile[k][0], Profile[k][1]);
      Left[k] = view.Image(-HalfWidth, Profile[k][0], Profile[k][1]);
    }
    for (int k = 0; k < 5; ++k)
    {
      Segments.push_back({ Right[k], Right[(k + 1) % 5] });
    }
    const Point2 hidden{ Left[0][0] + 0.6 * (Left[1][0] - Left[0][0]),
      Left[0][1] + 0.6 * (Left[1][1] - Left[0][1]) };
    Segments.push_back({ Left[2], Left[3] });  // 5
    Segments.push_back({ Left[1], Left[2] });  // 6
    Segments.push_back({ hidden, Left[1] });   // 7
    Segments.push_back({ Right[2], Left[2] }); // 8 ridge
    Segments.push_back({ Right[1], Left[1] }); // 9 front eave
    Partners = { 7, 6, 5, -1, -1, 2, 1, 0, -1, -1 };
    Surfaces = { { 0, 1, 2, 3, 4 }, { 1, 8, 6, 9 } };
  }

  Point3 TrueRight(int k) const { return View.Camera(HalfWidth, Profile[k][0], Profile[k][1]); }
  Point3 TrueLeft(int k) const { return View.Camera(-HalfWidth, Profile[k][0], Profile[k][1]); }
};
} // namespace testing
} // namespace monocle

#endif
