// SPDX-License-Identifier: BSD-3-Clause
// SymmetricParameters::Closed, beyond the paper (§4.2 builds what the photo shows and its
// mirror): the holes left are the hidden faces that are their own mirror image (a house's back
// gable and floor, a car's rear and floor). Each is a boundary loop that the mirror maps onto
// itself; it is closed by the ladder of segments and their mirror images (the quadrilaterals a
// prism's faces across the plane are made of), from one fixed point of the loop (a vertex on the
// plane or an edge across it) to the other. A loop whose mirror is another loop is triangulated
// (CGAL, in its least-squares plane) and its mirror gets the mirror image.
#include "SymmetricSurfacesInternal.h"

#include <Eigen/Dense>

#include <algorithm>
#include <string>

namespace monocle
{
namespace symmetry
{
namespace
{
SymmetryError CannotClose(const std::string& why)
{
  return SymmetryError("the model cannot be closed: " + why +
    " (every surface must meet its neighbours along whole curves, through shared corners)");
}

/// The k for which the mirror maps the loop's i-th vertex onto its ((k − i) mod m)-th, or −1.
template <typename Mirror>
int LoopReflection(const std::vector<int>& L, const Mirror& mu)
{
  const int m = int(L.size());
  int reflection = -1; // σ(i) = (k − i) mod m
  for (int k = 0; k < m && reflection < 0; ++k)
  {
    bool all = true;
    for (int i = 0; i < m && all; ++i)
    {
      all = mu(L[std::size_t(i)]) == L[std::size_t(((k - i) % m + m) % m)];
    }
    reflection = all ? k : -1;
  }
  return reflection;
}

/// A loop its own mirror image closed by the ladder of its segments and their mirror images.
std::vector<std::array<int, 3>> LadderTriangles(const std::vector<int>& L, int reflection)
{
  const int m = int(L.size());
  std::vector<std::array<int, 3>> triangles;
  const auto addQuad = [&](int a, int b, int c, int d)
  {
    for (const auto& t : { std::array<int, 3>{ a, b, c }, std::array<int, 3>{ a, c, d } })
    {
      if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
      {
        triangles.push_back(t);
      }
    }
  };
  if (reflection >= 0)
  {
    const auto sigma = [&](int i) { return ((reflection - i) % m + m) % m; };
    const auto at = [&](int i) { return L[std::size_t(((i % m) + m) % m)]; };
    int start = -1;
    for (int i = 0; i < m && start < 0; ++i)
    {
      if (sigma(i) == i || sigma(i) == (i - 1 + m) % m)
      {
        start = i; // a vertex on the plane, or the far end of an edge across it
      }
    }
    for (int i = start, steps = 0; start >= 0 && steps < m; ++i, ++steps)
    {
      if (sigma(i % m) == (i + 1) % m)
      {
        break; // reached the edge across the plane
      }
      addQuad(at(i), at(i + 1), at(sigma((i + 1) % m)), at(sigma(i % m)));
      if (sigma((i + 1) % m) == (i + 1) % m)
      {
        break; // reached the vertex on the plane
      }
    }
  }
  return triangles;
}
} // namespace

/// The mirror image's index in ModelPoints of a model vertex, −1 when it has none.
int Reconstruction::mu(int id) const
{
  auto it = modelIndex.find(mirrorKey(keyOfModel[std::size_t(id)]));
  return it == modelIndex.end() ? -1 : it->second;
}

/// How many triangles run along each directed edge of the model.
void Reconstruction::CountEdges(std::map<std::pair<int, int>, int>& directed) const
{
  directed.clear();
  for (const auto& mesh : result.Surfaces)
  {
    for (const auto& t : mesh.Triangles)
    {
      for (int e = 0; e < 3; ++e)
      {
        const int a = mesh.ModelVertices[std::size_t(t[std::size_t(e)])];
        const int b = mesh.ModelVertices[std::size_t(t[std::size_t((e + 1) % 3)])];
        if (a != b)
        {
          ++directed[{ a, b }];
        }
      }
    }
  }
}

/// The rims of the model's holes, each a loop of model vertices.
std::vector<std::vector<int>> Reconstruction::HoleLoops(
  const std::map<std::pair<int, int>, int>& directed) const
{
  std::map<int, int> next;
  for (const auto& e : directed)
  {
    if (e.second > 1)
    {
      throw CannotClose("an edge is shared by more than two faces, or two surfaces overlap");
    }
    if (!directed.count({ e.first.second, e.first.first }))
    {
      if (next.count(e.first.second))
      {
        throw CannotClose("two holes touch at one vertex");
      }
      next[e.first.second] = e.first.first; // the hole runs against its rim's half-edges
    }
  }
  std::vector<std::vector<int>> loops;
  while (!next.empty())
  {
    std::vector<int> loop{ next.begin()->first };
    for (;;)
    {
      auto it = next.find(loop.back());
      if (it == next.end())
      {
        throw CannotClose("a hole's rim is not a closed loop");
      }
      const int v = it->second;
      next.erase(it);
      if (v == loop.front())
      {
        break;
      }
      loop.push_back(v);
    }
    loops.push_back(loop);
  }
  return loops;
}

/// A hole whose mirror is another hole, triangulated in its least-squares plane.
std::vector<std::array<int, 3>> Reconstruction::HoleTriangles(const std::vector<int>& L) const
{
  const int m = int(L.size());
  std::vector<std::array<int, 3>> triangles;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int v : L)
  {
    const P3& x = result.ModelPoints[std::size_t(v)];
    centre += Eigen::Vector3d(x[0], x[1], x[2]) / double(m);
  }
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int v : L)
  {
    const P3& x = result.ModelPoints[std::size_t(v)];
    const Eigen::Vector3d d = Eigen::Vector3d(x[0], x[1], x[2]) - centre;
    scatter += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d e1 = eigen.eigenvectors().col(2), e2 = eigen.eigenvectors().col(1);
  CDT cdt;
  std::vector<CDT::Vertex_handle> handles;
  std::map<const void*, int> idOf;
  double area = 0;
  std::vector<P2> flat;
  for (int v : L)
  {
    const P3& x = result.ModelPoints[std::size_t(v)];
    const Eigen::Vector3d d = Eigen::Vector3d(x[0], x[1], x[2]) - centre;
    flat.push_back({ d.dot(e1), d.dot(e2) });
    handles.push_back(cdt.insert(CDT::Point(flat.back()[0], flat.back()[1])));
    idOf.insert({ &*handles.back(), v });
  }
  for (int k = 0; k < m; ++k)
  {
    const P2& a = flat[std::size_t(k)];
    const P2& b = flat[std::size_t((k + 1) % m)];
    area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
    if (handles[std::size_t(k)] != handles[std::size_t((k + 1) % m)])
    {
      cdt.insert_constraint(handles[std::size_t(k)], handles[std::size_t((k + 1) % m)]);
    }
  }
  if (cdt.dimension() < 2 || int(idOf.size()) != m || cdt.number_of_vertices() != std::size_t(m))
  {
    throw CannotClose("a hole's rim is degenerate");
  }
  MarkNesting(cdt);
  for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face)
  {
    if (face->info().Inside())
    {
      std::array<int, 3> t{ idOf[&*face->vertex(0)], idOf[&*face->vertex(1)],
        idOf[&*face->vertex(2)] };
      if (area < 0)
      {
        std::swap(t[1], t[2]); // the rim runs clockwise in that plane
      }
      triangles.push_back(t);
    }
  }
  return triangles;
}

/// One flat-shaded mesh per hole: hidden, textured from the photo where its vertices show.
void Reconstruction::AddHoleMesh(const std::vector<std::array<int, 3>>& triangles)
{
  SymmetricSurfaceMesh hole;
  hole.Id = -1;
  hole.Closing = true;
  for (const auto& t : triangles)
  {
    const P3& a = result.ModelPoints[std::size_t(t[0])];
    const P3& b = result.ModelPoints[std::size_t(t[1])];
    const P3& c = result.ModelPoints[std::size_t(t[2])];
    const Eigen::Vector3d u(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const Eigen::Vector3d v(c[0] - a[0], c[1] - a[1], c[2] - a[2]);
    Eigen::Vector3d normal = u.cross(v);
    normal = normal.norm() > 0 ? Eigen::Vector3d(normal.normalized()) : Eigen::Vector3d(0, 0, 1);
    const int first = int(hole.Vertices.size());
    for (int id : t)
    {
      hole.Vertices.push_back({ result.ModelPoints[std::size_t(id)],
        imageOf(keyOfModel[std::size_t(id)]), SymmetricPoint::Occluded });
      hole.Normals.push_back({ normal[0], normal[1], normal[2] });
      hole.ModelVertices.push_back(id);
    }
    hole.Triangles.push_back({ first, first + 1, first + 2 });
  }
  if (!hole.Triangles.empty())
  {
    result.Surfaces.push_back(std::move(hole));
  }
}

void Reconstruction::CloseModel()
{
  std::map<std::pair<int, int>, int> directed;
  CountEdges(directed);
  const std::vector<std::vector<int>> loops = HoleLoops(directed);
  std::vector<bool> filled(loops.size(), false);
  std::map<int, std::size_t> loopOf;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    for (int v : loops[l])
    {
      loopOf[v] = l;
    }
  }
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    if (filled[l])
    {
      continue;
    }
    const auto& L = loops[l];
    std::vector<std::array<int, 3>> triangles;
    const int reflection = LoopReflection(L, [&](int v) { return mu(v); });
    if (reflection >= 0)
    {
      triangles = LadderTriangles(L, reflection);
      filled[l] = true;
    }
    else
    {
      triangles = HoleTriangles(L);
      filled[l] = true;
      const int image = mu(L[0]);
      auto it = image >= 0 ? loopOf.find(image) : loopOf.end();
      if (it != loopOf.end() && it->second != l && !filled[it->second] &&
        std::all_of(L.begin(), L.end(), [&](int v) { return mu(v) >= 0; }))
      {
        filled[it->second] = true;
        const std::size_t own = triangles.size();
        for (std::size_t t = 0; t < own; ++t)
        {
          triangles.push_back({ mu(triangles[t][0]), mu(triangles[t][2]), mu(triangles[t][1]) });
        }
      }
    }
    AddHoleMesh(triangles);
  }
  CountEdges(directed);
  for (const auto& e : directed)
  {
    if (e.second != 1 || !directed.count({ e.first.second, e.first.first }))
    {
      throw CannotClose("a hole could not be filled consistently");
    }
  }
  result.Closed = true;
}
} // namespace symmetry
} // namespace monocle
