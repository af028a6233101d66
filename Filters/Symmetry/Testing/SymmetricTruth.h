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

/// A closed polyhedral object symmetric across X = 0, seen through `view`, with the edges a person
/// would trace and the surfaces they would group — beyond the prisms above, the general case of
/// issue 17: the faces that are their own mirror image hidden (a house's back gable and floor, a
/// car's rear and floor), a curve on the symmetry plane (a gable roof's ridge, its own partner),
/// hand error at the corners (Perturb) and any curve order (Renumber).
struct SymmetricObject
{
  HouseView View;
  std::vector<Point3> Corners; ///< object frame
  std::vector<int> MirrorOf;   ///< the corner at (−X, Y, Z), possibly itself
  std::vector<Point2> Images;  ///< where the corners are drawn (exact, or with hand error)
  std::vector<bool> Seen;      ///< the corner shows in the photo
  struct Edge
  {
    int A = 0, B = 0; ///< corners
    double From = 1;  ///< the visible part: from A + (1 − From)(B − A)... to B (1: whole)
  };
  std::vector<Edge> Edges;   ///< the traced curves, in their order
  std::vector<int> Partners; ///< per curve: −1, another curve, or itself (on the plane)
  std::vector<std::vector<int>> Surfaces; ///< curves per surface
  std::vector<bool> Parallel;             ///< per surface: the "parallel" model
  std::vector<bool> Visible;              ///< per surface: drawn (false: hidden, never given)

  Point3 True(int corner) const
  {
    const Point3& c = Corners[std::size_t(corner)];
    return View.Camera(c[0], c[1], c[2]);
  }
  std::array<Point2, 2> Segment(int curve) const
  {
    const Edge& e = Edges[std::size_t(curve)];
    const Point2& a = Images[std::size_t(e.A)];
    const Point2& b = Images[std::size_t(e.B)];
    return { Point2{ b[0] + e.From * (a[0] - b[0]), b[1] + e.From * (a[1] - b[1]) }, b };
  }
  /// Every seen corner drawn `pixels` off in a direction of its own (a fixed pseudo-random
  /// sequence from `seed`): the person's hand error; the curves run between the drawn corners.
  void Perturb(double pixels, unsigned seed)
  {
    unsigned state = seed * 2654435761u + 12345u;
    for (std::size_t c = 0; c < Images.size(); ++c)
    {
      state = state * 1664525u + 1013904223u;
      const double angle = 2 * M_PI * double(state >> 8) / double(1u << 24);
      const Point3 t = True(int(c));
      Images[c] = { t[0] + pixels * std::cos(angle), t[1] + pixels * std::sin(angle) };
    }
  }
  /// Curve k becomes curve order[k] (partners and surfaces follow).
  void Renumber(const std::vector<int>& order)
  {
    std::vector<Edge> edges(Edges.size());
    std::vector<int> partners(Partners.size());
    for (std::size_t k = 0; k < Edges.size(); ++k)
    {
      edges[std::size_t(order[k])] = Edges[k];
      partners[std::size_t(order[k])] = Partners[k] < 0 ? -1 : order[std::size_t(Partners[k])];
    }
    for (auto& s : Surfaces)
    {
      for (int& c : s)
      {
        c = order[std::size_t(c)];
      }
    }
    Edges = edges;
    Partners = partners;
  }

protected:
  explicit SymmetricObject(const HouseView& view)
    : View(view)
  {
  }
  int AddCorner(double X, double Y, double Z)
  {
    Corners.push_back({ X, Y, Z });
    Images.push_back(View.Image(X, Y, Z));
    return int(Corners.size()) - 1;
  }
  void FindMirrors()
  {
    MirrorOf.assign(Corners.size(), -1);
    for (std::size_t a = 0; a < Corners.size(); ++a)
    {
      for (std::size_t b = 0; b < Corners.size(); ++b)
      {
        if (std::fabs(Corners[a][0] + Corners[b][0]) < 1e-12 &&
          std::fabs(Corners[a][1] - Corners[b][1]) < 1e-12 &&
          std::fabs(Corners[a][2] - Corners[b][2]) < 1e-12)
        {
          MirrorOf[a] = int(b);
        }
      }
    }
  }
  int AddEdge(int a, int b, int partner = -1, double from = 1)
  {
    Edges.push_back({ a, b, from });
    Partners.push_back(partner);
    return int(Edges.size()) - 1;
  }
  void Pair(int i, int j)
  {
    Partners[std::size_t(i)] = j;
    Partners[std::size_t(j)] = i;
  }
};

/// A house whose symmetry plane holds its ridge: walls 40 high, 60 wide (X = ±30), 90 long
/// (Z from 0 at the front gable to −90), the ridge at 60. Seen from the front right, above the
/// eaves: the front gable (its own mirror image), the right wall and the right roof slope are
/// visible; the left wall and roof, the back gable and the floor are hidden. Curves: 0 the gable's
/// foot (across the plane), 1–2 its vertical edges (a pair), 3–4 its rakes (a pair), 5 the eave,
/// 6 the wall's foot, 7 the wall's back edge, 8 the ridge (on the plane: its own partner), 9 the
/// back rake. Surfaces: 0 the front gable, 1 the right wall (parallel), 2 the right roof — the
/// roof has one visible pair (the front rake), the ridge and the eave it shares with the wall.
struct SymmetricHouse : SymmetricObject
{
  enum
  {
    FrontFootRight,
    FrontEaveRight,
    FrontRidge,
    FrontEaveLeft,
    FrontFootLeft,
    BackFootRight,
    BackEaveRight,
    BackRidge,
    BackEaveLeft,
    BackFootLeft
  };
  explicit SymmetricHouse(const HouseView& view, bool ridgeOnPlane = true)
    : SymmetricObject(view)
  {
    for (const double z : { 0.0, -90.0 })
    {
      AddCorner(30, 0, z);
      AddCorner(30, 40, z);
      AddCorner(0, 60, z);
      AddCorner(-30, 40, z);
      AddCorner(-30, 0, z);
    }
    FindMirrors();
    Seen = { true, true, true, true, true, true, true, true, false, false };
    AddEdge(FrontFootRight, FrontFootLeft);                // 0
    const int v = AddEdge(FrontFootRight, FrontEaveRight); // 1
    Pair(v, AddEdge(FrontFootLeft, FrontEaveLeft));        // 2
    const int r = AddEdge(FrontEaveRight, FrontRidge);     // 3
    Pair(r, AddEdge(FrontEaveLeft, FrontRidge));           // 4
    AddEdge(FrontEaveRight, BackEaveRight);                // 5
    AddEdge(FrontFootRight, BackFootRight);                // 6
    AddEdge(BackFootRight, BackEaveRight);                 // 7
    const int ridge = AddEdge(FrontRidge, BackRidge);      // 8
    Partners[std::size_t(ridge)] = ridgeOnPlane ? ridge : -1;
    AddEdge(BackEaveRight, BackRidge); // 9
    Surfaces = { { 0, 1, 3, 4, 2 }, { 1, 5, 7, 6 }, { 3, 8, 9, 5 } };
    Parallel = { false, true, false };
    Visible = { true, true, true };
  }
};

/// The car-like prism of ProjectedCar (profile in (Y, Z), X = ±25) as a SymmetricObject: curves
/// 0–7 the right side's edges (profile edge k from vertex k to k + 1: bumper, bonnet, windscreen,
/// roof, rear window, boot, rear, floor), 8 the left half of the front bumper's edge, 9–13 the
/// left side's upper edges 1–5 (pairs with 1–5; 8 with 0), 14–18 the transverse edges at the
/// five upper corners 1–5. Surfaces: 0 the right side, 1–4 the bonnet, windscreen, roof and rear
/// window (their own mirror images); seen from the front right above (yaw in (−180°, −90°)).
/// Hidden: the left side and the faces
/// that are their own mirror images below the panels: bumper, boot, rear, floor.
struct SymmetricCar : SymmetricObject
{
  explicit SymmetricCar(const HouseView& view)
    : SymmetricObject(view)
  {
    const std::vector<Point2> profile{ { 0, 0 }, { 14, 0 }, { 16, 25 }, { 30, 40 }, { 30, 75 },
      { 18, 95 }, { 14, 110 }, { 0, 110 } };
    for (const double x : { 25.0, -25.0 })
    {
      for (const auto& p : profile)
      {
        AddCorner(x, p[0], p[1]);
      }
    }
    FindMirrors();
    const int m = int(profile.size());
    Seen.assign(Corners.size(), true);
    Seen[std::size_t(m)] = Seen[std::size_t(2 * m - 1)] = false;
    for (int k = 0; k < m; ++k)
    {
      AddEdge(k, (k + 1) % m);
    }
    Pair(0, AddEdge(m, m + 1, -1, 0.5));
    for (int k = 1; k <= 5; ++k)
    {
      Pair(k, AddEdge(m + k, m + k + 1));
    }
    for (int k = 1; k <= 5; ++k)
    {
      AddEdge(k, m + k);
    }
    Surfaces = { { 0, 1, 2, 3, 4, 5, 6, 7 } };
    for (int k = 1; k <= 4; ++k)
    {
      Surfaces.push_back({ k, 14 + k, 8 + k, 13 + k });
    }
    Parallel.assign(Surfaces.size(), false);
    Visible.assign(Surfaces.size(), true);
  }
};
} // namespace testing
} // namespace monocle

#endif
