// SPDX-License-Identifier: BSD-3-Clause
#include "Parameters.h"

#include "EdgeTracer.h"
#include "GeneralizedCylinder.h"
#include "NurbsCurve.h"
#include "Saliency.h"
#include "Scene.h"
#include "SymmetricSurfaces.h"

#include <climits>
#include <stdexcept>

namespace monocle
{
namespace
{
using K = ParameterKind;

// The scene field of an entry: a capture-less lambda, so that the table stays plain data.
#define MONOCLE_REAL_FIELD(group, member) [](Scene& s) { return &s.group.member; }, nullptr, nullptr
#define MONOCLE_INTEGER_FIELD(group, member)                                                       \
  nullptr, [](Scene& s) { return &s.group.member; }, nullptr
#define MONOCLE_BOOLEAN_FIELD(group, member)                                                       \
  nullptr, nullptr, [](Scene& s) { return &s.group.member; }
#define MONOCLE_NO_FIELD nullptr, nullptr, nullptr

// §2.1 tensor voting: the rows of one group; the defaults are the Core struct's (the single place
// they are written).
std::vector<ParameterSpec> SaliencyRows()
{
  const SaliencyParameters sal;
  const char* const S = "vtkMonocleSaliency";
  return {
    { "saliency", "scale", S, "Scale", K::Real, sal.Scale, 0.5, 200, "px", "σ of the voting field",
      MONOCLE_REAL_FIELD(Saliency, Scale) },
    { "saliency", "lowThreshold", S, "LowThreshold", K::Real, sal.LowThreshold, 0, 1e6, "Sobel L2",
      "Canny's low hysteresis threshold (intensities in [0, 1])",
      MONOCLE_REAL_FIELD(Saliency, LowThreshold) },
    { "saliency", "highThreshold", S, "HighThreshold", K::Real, sal.HighThreshold, 0, 1e6,
      "Sobel L2", "Canny's high threshold; equal to the low one: no hysteresis (local tokens)",
      MONOCLE_REAL_FIELD(Saliency, HighThreshold) },
    { "saliency", "contrastReference", S, "ContrastReference", K::Real, sal.ContrastReference, 0,
      1e6, "Sobel L2",
      "strong-edge gradient below which the thresholds scale with the photo's contrast; 0: "
      "absolute",
      MONOCLE_REAL_FIELD(Saliency, ContrastReference) },
    { "saliency", "derivativeScale", S, "DerivativeScale", K::Real, sal.DerivativeScale, 0, 20,
      "px", "σ_d of the Gaussian blur before the gradient (drops fine texture); 0: none",
      MONOCLE_REAL_FIELD(Saliency, DerivativeScale) },
    { "saliency", "tokenTangentWeight", S, "TokenTangentWeight", K::Real, sal.TokenTangentWeight, 0,
      1000, "", "weight of the tokens' own tangents in the Orientation map near them; 0: votes",
      MONOCLE_REAL_FIELD(Saliency, TokenTangentWeight) },
    { "saliency", "angularExponent", S, "AngularExponent", K::Integer, double(sal.AngularExponent),
      1, 8, "", "n of the stick field's cos^2n: its angular selectivity",
      MONOCLE_INTEGER_FIELD(Saliency, AngularExponent) },
    { "saliency", "", S, "VotingMethod", K::Integer, double(int(sal.Method)), 0, 2, "",
      "0 automatic (the faster), 1 direct, 2 Fourier; the field is the same", MONOCLE_NO_FIELD },
    { "saliency", "", S, "NumberOfThreads", K::Integer, double(sal.NumberOfThreads), 0, 1024, "",
      "threads of the voting; 0: all cores; the field does not depend on it", MONOCLE_NO_FIELD },
  };
}

// §2.2–2.3 following the edge from a click: the rows of one group; the defaults are the Core
// struct's (the single place they are written).
std::vector<ParameterSpec> TracingRows()
{
  const EdgeTracerParameters tr;
  const char* const T = "vtkMonocleEdgeTracer";
  return {
    { "tracing", "searchRadius", T, "SearchRadius", K::Real, tr.SearchRadius, 0.5, 1000, "px",
      "distance from a click to its edge, at most; farther clicks are refused",
      MONOCLE_REAL_FIELD(Tracing, SearchRadius) },
    { "tracing", "minimumSaliency", T, "MinimumSaliency", K::Real, tr.MinimumSaliency, 1e-6, 1e6,
      "", "CurveSaliency an edge pixel needs, at least (about 1 on strong edges)",
      MONOCLE_REAL_FIELD(Tracing, MinimumSaliency) },
    { "tracing", "junctionThreshold", T, "JunctionThreshold", K::Real, tr.JunctionThreshold, 1e-6,
      0.25, "", "JunctionSaliency that stops an edge",
      MONOCLE_REAL_FIELD(Tracing, JunctionThreshold) },
    { "tracing", "junctionMinimumLambda2", T, "JunctionMinimumLambda2", K::Real,
      tr.JunctionMinimumLambda2, 0, 1e6, "", "λ2 a junction needs, at least",
      MONOCLE_REAL_FIELD(Tracing, JunctionMinimumLambda2) },
    { "tracing", "junctionRadius", T, "JunctionRadius", K::Real, tr.JunctionRadius, 0.5, 100, "px",
      "junction refinement and merging radius", MONOCLE_REAL_FIELD(Tracing, JunctionRadius) },
    { "tracing", "maximumLength", T, "MaximumLength", K::Integer, double(tr.MaximumLength), 2,
      double(INT_MAX), "points", "points of one edge, at most",
      MONOCLE_INTEGER_FIELD(Tracing, MaximumLength) },
    { "tracing", "bridgeLength", T, "BridgeLength", K::Real, tr.BridgeLength, 0, 100, "px",
      "a stop is crossed this far to a smooth continuation; 0: every junction stops (the paper)",
      MONOCLE_REAL_FIELD(Tracing, BridgeLength) },
    { "tracing", "bridgeAngle", T, "BridgeAngle", K::Real, tr.BridgeAngle, 1, 60, "degrees",
      "a continuation's deviation from the chain's course, at most",
      MONOCLE_REAL_FIELD(Tracing, BridgeAngle) },
    { "tracing", "minimumEdgeLength", T, "MinimumEdgeLength", K::Integer,
      double(tr.MinimumEdgeLength), 2, 1000, "points",
      "a shorter one-click edge makes the next nearest crests be tried",
      MONOCLE_INTEGER_FIELD(Tracing, MinimumEdgeLength) },
    { "tracing", "followCorners", T, "FollowCorners", K::Boolean, double(tr.FollowCorners), 0, 1,
      "", "with BridgeLength > 0, go on round a corner with one branch leaving it",
      MONOCLE_BOOLEAN_FIELD(Tracing, FollowCorners) },
    { "tracing", "endsAtClicks", T, "EndsAtClicks", K::Boolean, double(tr.EndsAtClicks), 0, 1, "",
      "a curve of several clicks is the live wire between its first and last clicks",
      MONOCLE_BOOLEAN_FIELD(Tracing, EndsAtClicks) },
  };
}

// §3 NURBS curves: the rows of one group; the defaults are the Core struct's (the single place they
// are written).
std::vector<ParameterSpec> FittingRows()
{
  const NurbsFitParameters fit;
  const char* const F = "vtkMonocleNurbsFit";
  return {
    { "fitting", "order", F, "Order", K::Integer, double(fit.Order), 2, 10, "",
      "NURBS order d (the paper: 3)", MONOCLE_INTEGER_FIELD(Fitting, Order) },
    { "fitting", "tolerance", F, "Tolerance", K::Real, fit.Tolerance, 1e-6, 1e6, "px",
      "two-sided distance between curve and edge, at most (tolerance mode)",
      MONOCLE_REAL_FIELD(Fitting, Tolerance) },
    { "fitting", "mode", F, "FitMode", K::Integer, double(int(fit.Mode)), 0, 1, "",
      "0 tolerance (fewest control points within Tolerance), 1 the paper's fixed count",
      MONOCLE_INTEGER_FIELD(Fitting, Mode) },
    { "fitting", "parameterization", F, "Parameterization", K::Integer,
      double(int(fit.Parameterization)), 0, 1, "", "0 chord length, 1 centripetal",
      MONOCLE_INTEGER_FIELD(Fitting, Parameterization) },
    { "fitting", "", F, "SamplesPerSpan", K::Integer, 10, 1, 1000, "",
      "polyline samples per knot span of the output curve", MONOCLE_NO_FIELD },
  };
}

// §4.1 generalized cylinders: the rows of one group; the defaults are the Core struct's (the single
// place they are written).
std::vector<ParameterSpec> CylinderRows()
{
  const GeneralizedCylinderParameters gc;
  const char* const G = "vtkMonocleGeneralizedCylinder";
  return {
    { "cylinders", "ringResolution", G, "RingResolution", K::Integer, double(gc.RingResolution), 3,
      4096, "", "vertices per cross-section ring",
      MONOCLE_INTEGER_FIELD(Cylinders, RingResolution) },
    { "cylinders", "samples", G, "Samples", K::Integer, double(gc.Samples), 10, 100000, "",
      "samples of the limbs' symmetry and of the cross-section",
      MONOCLE_INTEGER_FIELD(Cylinders, Samples) },
    { "cylinders", "flipDepth", G, "FlipDepth", K::Boolean, double(gc.FlipDepth), 0, 1, "",
      "the other depth interpretation of every part", MONOCLE_BOOLEAN_FIELD(Cylinders, FlipDepth) },
    { "cylinders", "depthOffset", G, "DepthOffset", K::Real, gc.DepthOffset, -1e9, 1e9, "px",
      "added to every depth", MONOCLE_REAL_FIELD(Cylinders, DepthOffset) },
    { "cylinders", "capping", G, "Capping", K::Boolean, 1, 0, 1, "",
      "close the ends with flat caps", MONOCLE_BOOLEAN_FIELD(Cylinders, Capping) },
    { "cylinders", "mirrorBackTexture", G, "MirrorBackTexture", K::Boolean, 0, 0, 1, "",
      "texture the hidden half with the visible half's mirror image",
      MONOCLE_BOOLEAN_FIELD(Cylinders, MirrorBackTexture) },
  };
}

// §4.2 bilaterally symmetric surfaces: the rows of one group; the defaults are the Core struct's
// (the single place they are written).
std::vector<ParameterSpec> SymmetryRows()
{
  const SymmetricParameters sym;
  const char* const Y = "vtkMonocleSymmetricSurfaces";
  return {
    { "symmetry", "planeAngle", Y, "PlaneAngle", K::Real, sym.PlaneAngle, 1, 89, "degrees",
      "α: the symmetry plane's angle to the image plane",
      MONOCLE_REAL_FIELD(Symmetry, PlaneAngle) },
    { "symmetry", "depthOffset", Y, "DepthOffset", K::Real, sym.DepthOffset, -1e9, 1e9, "px",
      "added to every depth", MONOCLE_REAL_FIELD(Symmetry, DepthOffset) },
    { "symmetry", "flipDepth", Y, "FlipDepth", K::Boolean, double(sym.FlipDepth), 0, 1, "",
      "use −s: the other (Necker-reversed) depth interpretation",
      MONOCLE_BOOLEAN_FIELD(Symmetry, FlipDepth) },
    { "symmetry", "closed", Y, "Closed", K::Boolean, double(sym.Closed), 0, 1, "",
      "also build the hidden faces that are their own mirror image (a closed model)",
      MONOCLE_BOOLEAN_FIELD(Symmetry, Closed) },
    { "symmetry", "", Y, "Samples", K::Integer, double(sym.Samples), 8, 100000, "",
      "samples per curve", MONOCLE_NO_FIELD },
  };
}

std::vector<ParameterSpec> MakeTable()
{
  std::vector<ParameterSpec> table;
  for (auto rows : { SaliencyRows, TracingRows, FittingRows, CylinderRows, SymmetryRows })
  {
    const auto group = rows();
    table.insert(table.end(), group.begin(), group.end());
  }
  return table;
}
#undef MONOCLE_REAL_FIELD
#undef MONOCLE_INTEGER_FIELD
#undef MONOCLE_BOOLEAN_FIELD
#undef MONOCLE_NO_FIELD
}

const std::vector<ParameterSpec>& ParameterTable()
{
  static const std::vector<ParameterSpec> table = MakeTable();
  return table;
}

const std::vector<std::string>& ParameterGroups()
{
  static const std::vector<std::string> groups = { "saliency", "tracing", "fitting", "cylinders",
    "symmetry" };
  return groups;
}

const ParameterSpec& FindParameterByKey(const std::string& group, const std::string& key)
{
  for (const ParameterSpec& p : ParameterTable())
  {
    if (group == p.Group && key == p.Key && !key.empty())
    {
      return p;
    }
  }
  throw std::out_of_range("no scene parameter " + group + "." + key);
}

const ParameterSpec& FindParameterByProperty(
  const std::string& vtkClass, const std::string& property)
{
  for (const ParameterSpec& p : ParameterTable())
  {
    if (vtkClass == p.VtkClass && property == p.Property)
    {
      return p;
    }
  }
  throw std::out_of_range("no parameter " + vtkClass + "::" + property);
}
}
