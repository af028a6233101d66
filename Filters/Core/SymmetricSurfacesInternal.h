// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SymmetricSurfacesInternal.h
 * @brief Private to Monocle::Core: the declarations §4.2's steps share across their files
 *        (SymmetricPairs.cxx, SymmetricSurfaceFit.cxx, SymmetricCorners.cxx,
 *        SymmetricMeshing.cxx, SymmetricClosing.cxx). The contract is SymmetricSurfaces.h.
 */
#ifndef MonocleSymmetricSurfacesInternal_h
#define MonocleSymmetricSurfacesInternal_h

#include "SymmetricSurfaces.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace monocle
{
namespace symmetry
{
using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;
constexpr double Degree = M_PI / 180.0;

inline double Dot(const P2& a, const P2& b)
{
  return a[0] * b[0] + a[1] * b[1];
}

inline P2 Sub(const P2& a, const P2& b)
{
  return { a[0] - b[0], a[1] - b[1] };
}

/// The symmetry plane of §4.2.1: normal n = (sin α s, cos α) through (0, 0, D).
struct Plane
{
  P2 S{};
  double SinA = 0, CosA = 0, TanA = 0, D = 0;

  Plane() = default;
  Plane(const P2& s, double alphaDegrees, double depthOffset)
    : S(s)
    , SinA(std::sin(alphaDegrees * Degree))
    , CosA(std::cos(alphaDegrees * Degree))
    , TanA(std::tan(alphaDegrees * Degree))
    , D(depthOffset)
  {
  }

  /// z of p and of its mirror partner q (§4.2.1)
  void Lift(const P2& p, const P2& q, double& zp, double& zq) const
  {
    const double t = Dot(Sub(q, p), this->S);
    const P2 m{ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]) };
    const double base = this->D - this->TanA * Dot(this->S, m);
    zp = base - 0.5 * t * this->CosA / this->SinA;
    zq = base + 0.5 * t * this->CosA / this->SinA;
  }

  P3 Normal() const { return { this->SinA * this->S[0], this->SinA * this->S[1], this->CosA }; }

  P3 Mirror(const P3& x) const
  {
    const P3 n = this->Normal();
    const double h = n[0] * x[0] + n[1] * x[1] + n[2] * x[2] - this->CosA * this->D;
    return { x[0] - 2 * h * n[0], x[1] - 2 * h * n[1], x[2] - 2 * h * n[2] };
  }
};

struct Sampled
{
  std::vector<P2> Points;
  std::vector<P2> Tangents; // unit
  std::vector<double> U;
};

/// A curve sampled at K parameters (§4.2.2: the correspondences are searched sample by sample).
Sampled Sample(const NurbsCurve& c, int K);

/// The unit join of an open curve's ends (zero for coincident ends).
P2 EndDirection(const NurbsCurve& c);

/// §4.2: the symmetry direction from the symmetric pairs' end joins, and their RMS angle to it.
P2 EstimateDirection(const std::vector<SymmetricCurve>& curves, double& residual);

/// §4.2.2: for each sample of `a`, the parameter on `b` of its partner along s, or NaN.
std::vector<double> Correspond(
  const Sampled& a, const NurbsCurve& b, const Sampled& bs, const P2& s);

/// z over the image plane: a plane (C[0..2] = 0) or a quadric
/// z = C0 x² + C1 xy + C2 y² + C3 x + C4 y + C5.
struct SurfaceFit
{
  std::array<double, 6> C{};
  double Depth(double x, double y) const
  {
    return C[0] * x * x + C[1] * x * y + C[2] * y * y + C[3] * x + C[4] * y + C[5];
  }
  P3 Normal(double x, double y) const
  {
    const double zx = 2 * C[0] * x + C[1] * y + C[3], zy = C[1] * x + 2 * C[2] * y + C[4];
    const double n = std::sqrt(zx * zx + zy * zy + 1);
    return { -zx / n, -zy / n, 1 / n }; // towards the viewer
  }
};

/// A point of known depth and its weight in the surface fit.
struct Known
{
  double X = 0, Y = 0, Z = 0, W = 1;
};

enum class SurfaceModel
{
  Plane,       ///< z = a x + b y + c
  Quadric,     ///< beyond the paper: a curved panel
  Parallel,    ///< beyond the paper: parallel to the symmetry plane (one unknown)
  AcrossPlane, ///< a plane that is its own mirror image: it contains n (two unknowns)
};

/// §4.2.3: the surface `model` through the points of known depth (SymmetricSurfaceFit.cxx);
/// throws SymmetryError when they do not fix it.
SurfaceFit FitSurface(
  const std::vector<Known>& known, SurfaceModel model, const Plane& plane, int id, bool robust);

// CGAL: constrained Delaunay triangulation with an "inside" flag per face
struct FaceInfo
{
  int Nesting = -1;
  bool Inside() const { return this->Nesting % 2 == 1; }
};
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceBase0 = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceBase0>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

/// Marks the faces by how many constraints separate them from the infinite face: odd = inside.
void MarkNesting(CDT& cdt);

/// A vertex of the model: a corner (A: corner index), a kept curve sample (A: curve, B: sample)
/// or an inner grid vertex of a quadric (A: surface, B: index); Mirrored: its mirror image.
struct VertexKey
{
  int Kind = 0, A = 0, B = 0, Mirrored = 0;
  bool operator<(const VertexKey& o) const
  {
    return std::tie(Kind, A, B, Mirrored) < std::tie(o.Kind, o.A, o.B, o.Mirrored);
  }
  bool operator==(const VertexKey& o) const
  {
    return Kind == o.Kind && A == o.A && B == o.B && Mirrored == o.Mirrored;
  }
};
constexpr int CornerKey = 0, SampleKey = 1, GridKey = 2;
using PolygonVertex = std::pair<VertexKey, P2>;

/// The curves' vertex chains joined end to end into one polygon.
std::vector<PolygonVertex> ChainPolygon(std::vector<std::vector<PolygonVertex>> pieces);

/// The samples of a curve kept as polygon vertices (cv::approxPolyDP at 0.05 px).
std::vector<int> KeptSamples(const Sampled& s, bool closed);

/// One run of ReconstructSymmetricSurfaces: the state its steps share, in the order they fill it.
/// The members keep the names the steps use for them (a move of one function into named steps).
struct Reconstruction
{
  Reconstruction(const std::vector<SymmetricCurve>& curves_,
    const std::vector<SymmetrySurface>& surfaces_, const SymmetricParameters& parameters_);

  // §4.2 and §4.2.2 (SymmetricPairs.cxx)
  void ChooseDirection();
  void MatchPairs();
  void GroupSurfaces();
  void OrientDirection();
  void LiftPairs();
  // corners and seams (SymmetricCorners.cxx)
  void FindCorners();
  void MatchMirrorCorners();
  void IndexCorners();
  void PlaceCorners();
  // §4.2.3 (SymmetricSurfaceFit.cxx)
  void FitSurfaces();
  void DepthsOnSurfaces();
  void BuildEdges();
  // meshing (SymmetricMeshing.cxx) and closing (SymmetricClosing.cxx)
  void MeshSurfaces();
  void CloseModel();

  int partnerOf(int i) const { return curves[std::size_t(i)].Partner; }
  bool paired(int i) const { return partnerOf(i) >= 0 && partnerOf(i) != i; }
  bool onPlane(int i) const { return partnerOf(i) == i; }
  const P2& point(int c, std::size_t k) const { return samples[std::size_t(c)].Points[k]; }

  // §4.2.3's propagation (SymmetricSurfaceFit.cxx)
  SurfaceModel modelOf(std::size_t f) const;
  double neighbourDepth(int c, std::size_t f, const P2& p, const std::vector<SurfaceFit>& from,
    const std::vector<bool>& done) const;
  double cornerDepth(int corner, std::size_t f, const std::vector<SurfaceFit>& from,
    const std::vector<bool>& done) const;
  std::vector<Known> collect(std::size_t f, const std::vector<SurfaceFit>& from,
    const std::vector<bool>& done, bool withOccluded) const;
  // seams (SymmetricCorners.cxx)
  P3 SolveCorner(int c) const;
  void PairCornersIn3D();
  // the model's vertices (SymmetricMeshing.cxx)
  VertexKey mirrorKey(const VertexKey& key) const;
  P3 positionOf(const VertexKey& key);
  P2 imageOf(const VertexKey& key);
  int modelVertex(const VertexKey& key);
  std::vector<PolygonVertex> SurfacePolygon(std::size_t f) const;
  void TriangulateSurface(std::size_t f, const std::vector<PolygonVertex>& polygon, CDT& cdt,
    std::map<const void*, VertexKey>& keyOfVertex);
  void MeshSurface(std::size_t f);
  // closing (SymmetricClosing.cxx)
  int mu(int id) const;
  void CountEdges(std::map<std::pair<int, int>, int>& directed) const;
  std::vector<std::vector<int>> HoleLoops(const std::map<std::pair<int, int>, int>& directed) const;
  std::vector<std::array<int, 3>> HoleTriangles(const std::vector<int>& L) const;
  void AddHoleMesh(const std::vector<std::array<int, 3>>& triangles);

  const std::vector<SymmetricCurve>& curves;
  const std::vector<SymmetrySurface>& surfaces;
  const SymmetricParameters& parameters;
  const int n;
  SymmetricReconstruction result;
  std::vector<Sampled> samples;
  std::vector<std::vector<double>> match;   ///< §4.2.2: per sample, the partner's parameter
  std::vector<std::set<int>> members;       ///< per surface, its curves
  std::vector<bool> across;                 ///< per surface: holds both curves of a pair
  P2 s{};                                   ///< the signed symmetry direction
  Plane plane;                              ///< §4.2.1
  P3 N{};                                   ///< its normal
  std::vector<std::vector<double>> depth;   ///< per curve sample
  std::vector<std::vector<double>> weight;  ///< per curve sample, in the surface fits
  std::vector<std::vector<int>> source;     ///< per curve sample: SymmetricPoint's kinds, or −1
  std::vector<std::array<int, 2>> cornerOf; ///< per curve: the corners of its ends
  std::vector<P2> cornerImage;
  int corners = 0;
  std::vector<int> mirrorCorner;
  std::vector<std::vector<int>> cornerCurves; ///< per corner: the curves ending there
  std::vector<std::set<int>> surfaceCorners;  ///< per surface: its corners
  std::vector<SurfaceFit> fits;
  std::vector<bool> fitted;
  std::vector<P3> cornerPosition;
  std::vector<bool> cornerKnown;
  std::map<VertexKey, int> modelIndex;
  std::map<VertexKey, P3> gridPosition;
  std::vector<std::vector<int>> kept;
  std::vector<VertexKey> keyOfModel;
};
} // namespace symmetry
} // namespace monocle

#endif
