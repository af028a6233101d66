// SPDX-License-Identifier: BSD-3-Clause
// The meshes of §4.2.3's surfaces and of their mirror images (§4.2: the hidden half is the mirror
// image of the visible one): each surface's polygon from its curves' kept samples and corners,
// triangulated (CGAL's constrained Delaunay triangulation), its vertices shared through the
// model's vertex keys so that surfaces meeting along a curve or a corner share them.
#include "SymmetricSurfacesInternal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <list>
#include <string>

namespace monocle
{
namespace symmetry
{
namespace
{
SymmetryError EnclosesNothing(int id)
{
  return SymmetryError("surface " + std::to_string(id) + "'s curves do not enclose a region");
}
} // namespace

/// Marks the faces by how many constraints separate them from the infinite face: odd = inside.
void MarkNesting(CDT& cdt)
{
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
  {
    f->info().Nesting = -1;
  }
  std::list<CDT::Edge> border;
  const auto flood = [&](CDT::Face_handle start, int level)
  {
    if (start->info().Nesting != -1)
    {
      return;
    }
    std::list<CDT::Face_handle> queue{ start };
    while (!queue.empty())
    {
      CDT::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().Nesting != -1)
      {
        continue;
      }
      f->info().Nesting = level;
      for (int i = 0; i < 3; ++i)
      {
        CDT::Face_handle n = f->neighbor(i);
        if (n->info().Nesting == -1)
        {
          if (cdt.is_constrained(CDT::Edge(f, i)))
          {
            border.push_back(CDT::Edge(f, i));
          }
          else
          {
            queue.push_back(n);
          }
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty())
  {
    const CDT::Edge e = border.front();
    border.pop_front();
    CDT::Face_handle n = e.first->neighbor(e.second);
    if (n->info().Nesting == -1)
    {
      flood(n, e.first->info().Nesting + 1);
    }
  }
}

/// The curves' vertex chains joined end to end into one polygon: a piece whose end is the
/// polygon's last vertex first, else the piece with the nearest end.
std::vector<std::pair<VertexKey, P2>> ChainPolygon(
  std::vector<std::vector<std::pair<VertexKey, P2>>> pieces)
{
  std::vector<std::pair<VertexKey, P2>> polygon;
  if (pieces.empty())
  {
    return polygon;
  }
  polygon = pieces[0];
  pieces.erase(pieces.begin());
  while (!pieces.empty() && !polygon.empty())
  {
    const auto& end = polygon.back();
    std::size_t best = 0;
    bool reverse = false;
    double bestDistance = 1e300;
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
      if (pieces[k].empty())
      {
        continue;
      }
      const auto distance = [&](const std::pair<VertexKey, P2>& v)
      {
        return v.first == end.first
          ? -1.0
          : std::hypot(v.second[0] - end.second[0], v.second[1] - end.second[1]);
      };
      const double d0 = distance(pieces[k].front()), d1 = distance(pieces[k].back());
      if (std::min(d0, d1) < bestDistance)
      {
        bestDistance = std::min(d0, d1);
        best = k;
        reverse = d1 < d0;
      }
    }
    auto piece = pieces[best];
    if (reverse)
    {
      std::reverse(piece.begin(), piece.end());
    }
    polygon.insert(polygon.end(), piece.begin(), piece.end());
    pieces.erase(pieces.begin() + long(best));
  }
  // drop repeated vertices (shared corners) and the closing repeat
  std::vector<std::pair<VertexKey, P2>> clean;
  const auto same = [](const std::pair<VertexKey, P2>& a, const std::pair<VertexKey, P2>& b)
  {
    return a.first == b.first ||
      std::hypot(a.second[0] - b.second[0], a.second[1] - b.second[1]) <= 1e-6;
  };
  for (const auto& p : polygon)
  {
    if (clean.empty() || !same(p, clean.back()))
    {
      clean.push_back(p);
    }
  }
  while (clean.size() > 1 && same(clean.front(), clean.back()))
  {
    clean.pop_back();
  }
  return clean;
}

/// The samples of a curve kept as polygon vertices: those cv::approxPolyDP keeps at 0.05 px (a
/// planar surface needs only its corners, and the texture mapping is affine on each triangle
/// whatever their number), the ends of an open curve always. Chosen once per curve, so the
/// surfaces a curve bounds share its vertices (no T-junction, no seam).
std::vector<int> KeptSamples(const Sampled& s, bool closed)
{
  std::vector<int> kept;
  const int m = int(s.Points.size());
  if (m < 4)
  {
    for (int k = 0; k < m; ++k)
    {
      kept.push_back(k);
    }
    return kept;
  }
  // approxPolyDP takes floats: it picks the samples, the doubles are kept
  std::vector<cv::Point2f> in, out;
  for (const P2& p : s.Points)
  {
    in.emplace_back(float(p[0]), float(p[1]));
  }
  cv::approxPolyDP(in, out, 0.05, closed);
  int next = 0;
  for (const auto& p : out)
  {
    for (int k = next; k < m; ++k)
    {
      if (in[std::size_t(k)] == p)
      {
        kept.push_back(k);
        next = k + 1;
        break;
      }
    }
  }
  if (!closed)
  {
    if (kept.empty() || kept.front() != 0)
    {
      kept.insert(kept.begin(), 0);
    }
    if (kept.back() != m - 1)
    {
      kept.push_back(m - 1);
    }
  }
  if (kept.size() < (closed ? 3u : 2u))
  {
    kept.clear();
    for (int k = 0; k < m; ++k)
    {
      kept.push_back(k);
    }
  }
  return kept;
}

/// The key of a vertex's mirror image: a corner's mirror corner where it is seen, a sample on
/// the symmetry plane itself, anything else its mirrored twin.
VertexKey Reconstruction::mirrorKey(const VertexKey& key) const
{
  VertexKey m = key;
  if (key.Kind == CornerKey && !key.Mirrored && mirrorCorner[std::size_t(key.A)] >= 0)
  {
    m.A = mirrorCorner[std::size_t(key.A)];
  }
  else if (!(key.Kind == SampleKey && onPlane(key.A)))
  {
    m.Mirrored = 1 - key.Mirrored;
  }
  return m;
}

P3 Reconstruction::positionOf(const VertexKey& key)
{
  P3 x{};
  switch (key.Kind)
  {
    case CornerKey:
      x = cornerPosition[std::size_t(key.A)];
      break;
    case SampleKey:
    {
      const P2& p = point(key.A, std::size_t(key.B));
      x = { p[0], p[1], depth[std::size_t(key.A)][std::size_t(key.B)] };
      break;
    }
    default:
      x = gridPosition[VertexKey{ key.Kind, key.A, key.B, 0 }];
  }
  return key.Mirrored ? plane.Mirror(x) : x;
}

P2 Reconstruction::imageOf(const VertexKey& key)
{
  if (key.Kind == CornerKey)
  {
    return cornerImage[std::size_t(key.A)];
  }
  if (key.Kind == SampleKey)
  {
    return point(key.A, std::size_t(key.B));
  }
  const P3& x = gridPosition[VertexKey{ key.Kind, key.A, key.B, 0 }];
  return P2{ x[0], x[1] };
}

/// The index in ModelPoints of a vertex, added at its first use.
int Reconstruction::modelVertex(const VertexKey& key)
{
  auto it = modelIndex.find(key);
  if (it != modelIndex.end())
  {
    return it->second;
  }
  const int index = int(result.ModelPoints.size());
  result.ModelPoints.push_back(positionOf(key));
  modelIndex[key] = index;
  return index;
}

void Reconstruction::MeshSurfaces()
{
  // the model's vertices: one per corner, kept curve sample and grid vertex, and their mirrors
  kept.assign(static_cast<std::size_t>(n), {});
  for (int i = 0; i < n; ++i)
  {
    kept[std::size_t(i)] =
      KeptSamples(samples[std::size_t(i)], curves[std::size_t(i)].Curve.IsClosed());
  }
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    MeshSurface(f);
  }
  keyOfModel.resize(modelIndex.size());
  for (const auto& entry : modelIndex)
  {
    keyOfModel[std::size_t(entry.second)] = entry.first;
  }
}

/// Surface f's polygon: its curves' kept samples, a known corner in place of a curve's end.
std::vector<PolygonVertex> Reconstruction::SurfacePolygon(std::size_t f) const
{
  std::vector<std::vector<std::pair<VertexKey, P2>>> pieces;
  for (int c : surfaces[f].Curves)
  {
    std::vector<std::pair<VertexKey, P2>> piece;
    const auto& keep = kept[std::size_t(c)];
    for (std::size_t t = 0; t < keep.size(); ++t)
    {
      const int k = keep[t];
      const bool first = k == 0, last = k + 1 == int(samples[std::size_t(c)].Points.size());
      const int corner = first ? cornerOf[std::size_t(c)][0]
        : last                 ? cornerOf[std::size_t(c)][1]
                               : -1;
      if (corner >= 0 && cornerKnown[std::size_t(corner)])
      {
        piece.push_back({ VertexKey{ CornerKey, corner, 0, 0 }, cornerImage[std::size_t(corner)] });
      }
      else if (source[std::size_t(c)][std::size_t(k)] >= 0)
      {
        piece.push_back({ VertexKey{ SampleKey, c, k, 0 }, point(c, std::size_t(k)) });
      }
    }
    pieces.push_back(piece);
  }
  const auto polygon = ChainPolygon(pieces);
  double area = 0; // shoelace: a polygon of (nearly) collinear corners encloses nothing
  for (std::size_t k = 0; k < polygon.size(); ++k)
  {
    const P2& a = polygon[k].second;
    const P2& b = polygon[(k + 1) % polygon.size()].second;
    area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
  }
  if (polygon.size() < 3 || !(std::fabs(area) >= 0.25))
  {
    throw EnclosesNothing(surfaces[f].Id);
  }
  return polygon;
}

/// Surface f's polygon triangulated, and for a quadric with a grid of inner vertices; the faces
/// marked inside or out.
void Reconstruction::TriangulateSurface(std::size_t f, const std::vector<PolygonVertex>& polygon,
  CDT& cdt, std::map<const void*, VertexKey>& keyOfVertex)
{
  std::vector<CDT::Vertex_handle> handles;
  for (const auto& v : polygon)
  {
    handles.push_back(cdt.insert(CDT::Point(v.second[0], v.second[1])));
    keyOfVertex.insert({ &*handles.back(), v.first });
  }
  for (std::size_t k = 0; k < handles.size(); ++k)
  {
    const auto& h0 = handles[k];
    const auto& h1 = handles[(k + 1) % handles.size()];
    if (h0 != h1)
    {
      cdt.insert_constraint(h0, h1);
    }
  }
  if (cdt.dimension() < 2)
  {
    // all corners on one line (possible for a side parallel to the plane, which needs no
    // spread of known depths): no face to flood
    throw EnclosesNothing(surfaces[f].Id);
  }
  MarkNesting(cdt);
  if (surfaces[f].Quadric)
  {
    // a curved surface needs inner vertices: a grid of about 16 × 16 over the polygon
    std::vector<cv::Point2f> outline;
    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    for (const auto& v : polygon)
    {
      outline.emplace_back(float(v.second[0]), float(v.second[1]));
      for (int k = 0; k < 2; ++k)
      {
        lo[k] = std::min(lo[k], v.second[std::size_t(k)]);
        hi[k] = std::max(hi[k], v.second[std::size_t(k)]);
      }
    }
    const double step = std::max(hi[0] - lo[0], hi[1] - lo[1]) / 16;
    int grid = 0;
    for (double y = lo[1] + step / 2; step > 0 && y < hi[1]; y += step)
    {
      for (double x = lo[0] + step / 2; x < hi[0]; x += step)
      {
        if (cv::pointPolygonTest(outline, cv::Point2f(float(x), float(y)), true) > 0.25 * step)
        {
          const auto h = cdt.insert(CDT::Point(x, y));
          if (keyOfVertex.insert({ &*h, VertexKey{ GridKey, int(f), grid, 0 } }).second)
          {
            gridPosition[VertexKey{ GridKey, int(f), grid, 0 }] = { x, y, fits[f].Depth(x, y) };
            ++grid;
          }
        }
      }
    }
    MarkNesting(cdt);
  }
}

/// Surface f's mesh and, where the hidden half holds its mirror image, that image's.
void Reconstruction::MeshSurface(std::size_t f)
{
  const auto polygon = SurfacePolygon(f);
  CDT cdt;
  std::map<const void*, VertexKey> keyOfVertex;
  TriangulateSurface(f, polygon, cdt, keyOfVertex);
  SymmetricSurfaceMesh mesh;
  mesh.Id = surfaces[f].Id;
  mesh.Model = fits[f].C;
  mesh.Quadric = surfaces[f].Quadric;
  mesh.Plane = { fits[f].C[3], fits[f].C[4], fits[f].C[5] };
  std::vector<VertexKey> keys;
  int index = 0;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
  {
    v->info() = index++;
    const double x = v->point().x(), y = v->point().y();
    auto it = keyOfVertex.find(&*v);
    VertexKey key{ GridKey, int(f), -1 - index, 0 }; // a vertex CGAL added: on the surface
    if (it != keyOfVertex.end())
    {
      key = it->second;
    }
    else
    {
      gridPosition[key] = { x, y, fits[f].Depth(x, y) };
    }
    keys.push_back(key);
    mesh.Vertices.push_back({ positionOf(key), imageOf(key), SymmetricPoint::Surface });
    mesh.Normals.push_back(fits[f].Normal(x, y));
    mesh.ModelVertices.push_back(modelVertex(key));
  }
  for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face)
  {
    if (face->info().Inside())
    {
      mesh.Triangles.push_back(
        { face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info() });
    }
  }
  if (mesh.Triangles.empty())
  {
    throw EnclosesNothing(surfaces[f].Id);
  }
  // a (planar) surface across the symmetry plane (its normal ⟂ n) is its own mirror image
  const P3 sn = fits[f].Normal(polygon[0].second[0], polygon[0].second[1]);
  const bool selfSymmetric = across[f] ||
    (!surfaces[f].Quadric &&
      std::fabs(sn[0] * N[0] + sn[1] * N[1] + sn[2] * N[2]) < std::sin(1.0 * Degree));
  const bool mirror = surfaces[f].Mirror && !selfSymmetric;
  result.Surfaces.push_back(mesh);
  if (mirror)
  {
    SymmetricSurfaceMesh image = mesh;
    image.Mirrored = true;
    for (std::size_t k = 0; k < image.Vertices.size(); ++k)
    {
      const VertexKey key = mirrorKey(keys[k]);
      image.Vertices[k].Position = positionOf(key);
      image.Vertices[k].Source = SymmetricPoint::Occluded;
      image.ModelVertices[k] = modelVertex(key);
    }
    for (auto& m : image.Normals)
    {
      // a direction reflects through the plane's normal N
      const double d = m[0] * N[0] + m[1] * N[1] + m[2] * N[2];
      m = { m[0] - 2 * d * N[0], m[1] - 2 * d * N[1], m[2] - 2 * d * N[2] };
    }
    for (auto& t : image.Triangles)
    {
      std::swap(t[1], t[2]); // a reflection turns the winding over
    }
    result.Surfaces.push_back(std::move(image));
  }
}
} // namespace symmetry
} // namespace monocle
