// SPDX-License-Identifier: BSD-3-Clause
// What the §4.2 Core tests (TestSymmetricSurfaces*.cxx) share: straight NURBS segments,
// points and distances, the ground-truth harness's edges as labelled curves, a mesh's vertex at a
// point.
#ifndef monocle_TestSymmetricSurfacesHelpers_h
#define monocle_TestSymmetricSurfacesHelpers_h

#include "SymmetricSurfaces.h"
#include "SymmetricTruth.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <memory>

namespace
{
using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;

inline monocle::NurbsCurve Segment(const P2& a, const P2& b)
{
  return monocle::NurbsCurve(2, 2, { 0, 0, 1, 1 }, { a[0], a[1], b[0], b[1] });
}

inline P2 Lerp(const P2& a, const P2& b, double t)
{
  return { a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t };
}

inline double Distance(const P3& a, const P3& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

using monocle::testing::MakeHouseView;

// the harness's edges as straight NURBS curves
template <class Truth>
struct Labelled : Truth
{
  std::vector<monocle::SymmetricCurve> Curves;
  std::vector<monocle::SymmetrySurface> Surfaces;
  const monocle::testing::HouseView& Camera = this->View;

  explicit Labelled(const monocle::testing::HouseView& view)
    : Truth(view)
  {
    for (std::size_t k = 0; k < this->Segments.size(); ++k)
    {
      Curves.push_back({ Segment(this->Segments[k][0], this->Segments[k][1]), this->Partners[k] });
    }
    for (std::size_t f = 0; f < Truth::Surfaces.size(); ++f)
    {
      Surfaces.push_back({ int(f), Truth::Surfaces[f], true });
    }
  }
};
using House = Labelled<monocle::testing::ProjectedHouse>;
using Car = Labelled<monocle::testing::ProjectedCar>;

// the vertex of `mesh` shown at image position p
inline const monocle::SymmetricPoint* VertexAt(
  const monocle::SymmetricSurfaceMesh& mesh, const P2& p)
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

#endif
