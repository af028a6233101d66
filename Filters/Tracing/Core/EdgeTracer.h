// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EdgeTracer.h
 * @brief §2.2 edge finding and §2.3 edge extraction on a saliency field (Saliency.h).
 *
 * Numeric contract
 * ----------------
 * Frame: pixel (i, j) of the maps is at x = i, y = j (row-major, row j at offset j·width), the
 * frame of Saliency.h. Angles are those of the Orientation map: the tangent θ ∈ [0, π); the
 * normal is n = (−sin θ, cos θ).
 *
 * Crest (§2.3): pixel p is a crest pixel when CurveSaliency(p) ≥ MinimumSaliency and CurveSaliency
 * has a maximum across the curve there: CS(p) > CS(p + n) and CS(p) ≥ CS(p − n), CS sampled
 * bilinearly one pixel away along the normal — the pixel-level zero-crossing of ∇(λ1 − λ2)·n the
 * paper extracts (the asymmetric test keeps a crest one pixel wide on a plateau).
 *
 * Edge finding (§2.2): the crest pixel nearest to the click within SearchRadius pixels (the most
 * salient one on ties) — the paper's "closest edge point"; a junction pixel (IsBlocked) counts as
 * one pixel farther than it is (a pixel off the junction is a better start). The paper reaches it
 * by gradient ascent on λ1; that was implemented first and measured on photos to climb past a
 * near edge to a stronger structure (a click 5 px from an edge snapped 7.4 px away, onto another
 * one), so the nearest crest pixel is searched for directly, which is exact and as cheap (a disc
 * of SearchRadius). The click is refused — with a reason, never a guess — when no crest pixel
 * lies within SearchRadius (the paper's "undefined" case) or the click is outside the image.
 *
 * Edge extraction (§2.3): from the seed crest pixel, grow the chain on both sides: the candidates
 * for the next pixel are the crest pixels among the 8 neighbours that lie ahead (their step makes
 * an angle below 70° with the oriented tangent) and are not in the chain yet; the smoothest is
 * taken (smallest turn of the step from the tangent plus smallest change of tangent, ties broken
 * by a fixed neighbour order). The paper stops at every junction; on photos the junction map is
 * high along textured edges (measured on BSDS500: 116 of 121 one-click stops inside a human edge
 * were junction stops, and edges came out 6–17 px long), so a junction only stops the curve where
 * curves really meet:
 *  - the chain's course is the direction from its pixel six steps back to its last pixel (the
 *    seed's Orientation while it is shorter than 2.5 px);
 *  - a stop candidate is the next pixel being a junction pixel (IsBlocked, below) or a corner (the
 *    tangent turns by more than MaximumTurn over two steps); it is crossed when the step keeps
 *    the course (within 50°) and the next pixel's Orientation is within BridgeAngle of it (the bar
 *    of a T, an X, a kink of the Orientation map on a textured edge);
 *  - otherwise, and where no crest pixel lies ahead, growth crosses to the nearest crest pixel
 *    within BridgeLength pixels ahead that continues the curve (within BridgeAngle of the course
 *    in position and in Orientation, at most 1 + r·tan(BridgeAngle)/2 px aside), filling the
 *    straight pixels up to it; with none (an L, a Y, the stem of a T, the end of an edge), it
 *    stops, at a junction when the stop candidate was one, or when a junction pixel lies within
 *    two steps ahead of a crest that fades.
 * BridgeLength = 8, the default (the photo settings, with the saliency's;
 * Testing/Benchmarks/RESULTS.md), is what one click on a photo's edge needs: on BSDS500's human
 * edges 3 clicks per edge against 5 with the paper's stops, 2 with FollowCorners; a click on the
 * top of the bundled cup's rim outline traces it closed, where the paper's stops break it in
 * three (Rendering.TestEdgeTracerRender's picture).
 * BridgeLength = 0 is the paper's behaviour, every junction stops the curve
 * (PaperEdgeTracerParameters(); scenes clicked for it say so in their "tracing" section). Corners
 * stop curves unless FollowCorners (below).
 * Junction pixels: JunctionSaliency ≥ JunctionThreshold and λ2 = Lambda1 − CurveSaliency ≥
 * JunctionMinimumLambda2 (the junction map is a ratio, as high a pixel beside a curve, where both
 * eigenvalues are small, as at a junction: λ2 tells them apart on the crest — measured at σ = 2:
 * ≈ 0 on a crest, 0.26 at a T, 0.55 at an X), or one of its neighbours has that JunctionSaliency
 * and λ2 ≥ 1.6 · JunctionMinimumLambda2 (a T's centre lies beside the crest of its through-edge;
 * beside a straight crest λ2 ≈ 0.11, beside a circle ≤ 0.22, at a T ≥ 0.26). A rounded corner
 * turns 90° over two or three pixels; a circle of radius 20 turns 6°.
 * A chain that comes back next to its first pixel is closed. With BridgeLength = 0, edge finding
 * never snaps to a junction pixel and Trace refuses to start on one.
 *
 * Reproducibility: after growing, the chain is put in a canonical form. With BridgeLength = 0
 * (the paper's stops) it is traced again from its canonical end — the end pixel that is smallest
 * in (y, x), towards its sixth pixel — until that is a fixed point; a closed chain starts at its
 * smallest pixel and runs towards the smaller of that pixel's two chain neighbours. A re-trace
 * shorter than the chain it started from leaves the chain as it was. With crossings
 * (BridgeLength > 0) an open chain is grown again from each end towards the other while that
 * lengthens it, and joined to the growth from just beyond an end that comes back onto it: the
 * crest pixels within 3 px ahead of the end (within 60° of its course), grown towards the end for
 * at most 24 steps — the first whose growth enters the chain within three pixels of its end and
 * runs on along it is joined, and grown on away from the chain (crossings and bends are judged on
 * the course so far, so growth can pass from B onto A where growth from A stops before B: a
 * connection accepted one way is accepted both ways). Then the chain is traced again from its
 * most salient crest pixel (the smallest in (y, x) on ties) until that is where it was grown from
 * (at most 3 rounds); a re-trace that no longer passes within a pixel of the click's crest pixel is
 * not taken. Same field + same click → bit-identical chains; with the defaults, the crest pixels of
 * a traced edge mostly trace it again bit for bit (79 % of them on the bundled photos, 36 % without
 * the canonical start and the joins: Core.EdgeTracer.CrestPixelsOfAnEdgeTraceThatEdge), but 20
 * clicks within 5 px of a BSDS500 human edge all agree for only 8 % of the edges (the clicks snap
 * to other crests, or the edge is cut at its corners: MonocleBenchmarkWholeEdges, RESULTS.md).
 *
 * Points: each chain point keeps its pixel, a sub-pixel position (vertex of the parabola through
 * CS at p − n, p, p + n, clamped to half a pixel along n) and a unit tangent oriented along the
 * chain.
 *
 * Junctions: where an edge stops at a junction, the junction's position is the local maximum of
 * JunctionSaliency (on pixels with Lambda1 ≥ MinimumSaliency) within JunctionRadius pixels of the
 * stop. Junctions closer than JunctionRadius are one junction object, shared by all the edges that
 * end there, so curves and junctions form a graph.
 *
 * Curves of several clicks (beyond the paper: the person's second click joins): the first click
 * that snaps is traced as above; each further click whose crest pixel lies more than two pixels
 * from the chain is joined to the nearer end of the chain by the minimal path between them, and
 * the chain then grows on past that click (away from the path) to the next stop. A click within
 * three pixels of the chain adds nothing; a click farther from it whose crest pixel is on the
 * chain (the curve misses the edge there: a parallel crest, a cut corner, no crest of its own) is
 * a waypoint at its own pixel, joined and grown on from as above, its SeedResult's CrestX/CrestY
 * that pixel. A later click with no crest pixel within SearchRadius (a faint
 * stretch of the edge: the person points at it, the field does not) is a waypoint: the chain is
 * joined to the click's own pixel (the nearest pixel centre) and grows on from there; its
 * SeedResult is Traced with CrestX/CrestY that pixel. A click outside the image, and any click
 * before the curve's first traced one, is refused and skipped. The curve is closed when
 * its two ends meet (within one pixel, at least 8 pixels long). The minimal path (a live wire on
 * the tensor field, which neither the paper nor the live-wire tools have) minimises the sum over
 * its steps s into pixels q of |s| · (0.02 + (1 − min(1, CS(q)))² + 0.5·[q not a crest pixel] +
 * 0.5·min(1, CS(q))·(1 − |cos(θ(q) − angle(s))|)) plus, between consecutive steps, 0.4 for a
 * 90° turn, 1.2 for 135° and 2 for 180° (45° is free: a boundary at any angle alternates two
 * directions; texture zigzags), over the bounding box of its ends grown by max(10, half their
 * distance) pixels (Dijkstra on (pixel, incoming step) states; deterministic). A join's path may
 * not run over the curve itself (MinimalPathAvoiding); a click it cannot reach is skipped.
 *
 * Errors: EdgeTracerError for maps of inconsistent size or missing arrays and invalid
 * parameters; refused clicks are results (SeedResult), not exceptions.
 */
#ifndef monocle_EdgeTracer_h
#define monocle_EdgeTracer_h

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <vector>

namespace monocle
{

class EdgeTracerError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Read-only view of the maps of Saliency.h the tracer needs (width × height floats each).
struct SaliencyView
{
  int Width = 0;
  int Height = 0;
  const float* CurveSaliency = nullptr;
  const float* Lambda1 = nullptr;
  const float* Orientation = nullptr;
  const float* JunctionSaliency = nullptr;
};

struct EdgeTracerParameters
{
  double SearchRadius = 8.0;    ///< pixels between a click and its crest, at most
  double MinimumSaliency = 0.3; ///< CurveSaliency of an edge pixel, at least (≈1 on strong edges)
  double JunctionThreshold = 0.2;       ///< JunctionSaliency that stops an edge, in (0, 0.25]
  double JunctionMinimumLambda2 = 0.15; ///< λ2 a junction needs, at least (0.18–0.8 at junctions)
  double MaximumTurn = 45.0;            ///< degrees the tangent may turn over two steps
  double JunctionRadius = 3.0;          ///< pixels: junction refinement and merging
  /// pixels a stop may be crossed to a smooth continuation; 8 (the default, the photo settings)
  /// crosses junctions where the curve goes on (see above); 0 (the paper's §2.3): every junction
  /// stops the curve.
  double BridgeLength = 8.0;
  double BridgeAngle = 20.0; ///< degrees a continuation may deviate from the chain's course
  /// Points a one-click edge should have: when the nearest crest pixel traces fewer, the next
  /// nearest crest pixels (up to 24, not on a fragment already tried) are traced and the first
  /// with that many points, else the longest, is the click's edge. 2 (the default): the nearest.
  int MinimumEdgeLength = 2;
  /// With BridgeLength > 0: where no smooth continuation exists, a curve also goes on round a
  /// corner or bend when exactly one crest branch leaves the stop (on a ring of 4 px, away from
  /// the way back); two or more branches stop it. false (the default): corners stop curves (the
  /// paper's L junctions: a box's edges, a limb meeting its rim, each one curve for the labels of
  /// §4); true: a region's whole outline between its real junctions (BSDS500's human edges) is one
  /// curve — one click per outline instead of one per side (RESULTS.md).
  bool FollowCorners = false;
  /// A curve of several clicks ends at its first and last clicks: it is the minimal paths between
  /// consecutive clicks (the live wire), nothing grown past them, closed when the last click
  /// snaps within two pixels of the first; a click with no crest within SearchRadius is a
  /// waypoint at its own pixel once one click of the curve has snapped (a curve of waypoints
  /// only is refused). false (the default): the first click is traced to its
  /// stops and the curve grows on past the later ones (see "Curves of several clicks").
  bool EndsAtClicks = false;
  int MaximumLength = 200000; ///< points in one edge, at most
};

/// The paper's §2.3 stops: every junction stops a curve (the defaults cross where it goes on).
inline EdgeTracerParameters PaperEdgeTracerParameters()
{
  EdgeTracerParameters p;
  p.BridgeLength = 0.0;
  p.FollowCorners = false;
  return p;
}

struct EdgePoint
{
  int X = 0, Y = 0;                  ///< the pixel
  double SubX = 0, SubY = 0;         ///< sub-pixel crest position
  double TangentX = 1, TangentY = 0; ///< unit tangent, along the chain
  float Saliency = 0.f;              ///< CurveSaliency at the pixel
};

struct TracedEdge
{
  std::vector<EdgePoint> Points;
  bool Closed = false;
  int StartJunction = -1; ///< junction at Points.front(), or -1 (a free end)
  int EndJunction = -1;   ///< junction at Points.back(), or -1
  double MeanSaliency = 0;
};

struct Junction
{
  double X = 0, Y = 0;    ///< refined position
  float Saliency = 0.f;   ///< JunctionSaliency there
  std::vector<int> Edges; ///< edges ending here (an edge appears twice if both its ends do)
};

enum class SeedStatus
{
  Traced = 0,
  OutsideImage = 1,
  NoEdgeNearby = 2,
  TooShort = 3 ///< the crest there is a single pixel (between junctions): no edge to trace
};

struct SeedResult
{
  SeedStatus Status = SeedStatus::NoEdgeNearby;
  int Edge = -1;                ///< index into TraceResult::Edges when traced
  int CrestX = -1, CrestY = -1; ///< the crest pixel the click snapped to
  std::string Reason;           ///< why it was refused (empty when traced)
};

struct TraceResult
{
  std::vector<TracedEdge> Edges; ///< distinct edges (seeds on the same crest share one)
  std::vector<Junction> Junctions;
  std::vector<SeedResult> Seeds; ///< one per seed, in order
};

class EdgeTracer
{
public:
  /// Throws EdgeTracerError on a bad view or parameters. The view must outlive the tracer.
  EdgeTracer(const SaliencyView& view, const EdgeTracerParameters& parameters = {});

  /// §2.2: the crest pixel a click at (x, y) snaps to; false (and *reason) when refused.
  bool FindEdge(double x, double y, int* crestX, int* crestY, std::string* reason = nullptr) const;

  /// §2.3: the canonical edge through crest pixel (x, y), ends unresolved (junction ids −1).
  /// Junction stops are reported through *stops (pixel where each end stopped on a junction,
  /// or −1) when given.
  TracedEdge Trace(int x, int y, int stops[4] = nullptr) const;

  /// Snaps and traces every click, shares equal edges and junctions (§2.2–2.3 as a graph).
  TraceResult TraceSeeds(const std::vector<double>& xy) const;

  /// Curves of several clicks: seed k (x = xy[2k], y = xy[2k+1]) belongs to curve curveIds[k].
  /// Seeds of one curve id (≥ 0) form one edge, from their clicks in order (see "Curves of
  /// several clicks" above); a seed with a negative id, or alone with its id, is a one-click
  /// curve, traced as by TraceSeeds(xy) (and shared with equal one-click edges, so that two
  /// curves clicked on one edge show as one edge). An empty curveIds is TraceSeeds(xy).
  /// Throws EdgeTracerError when curveIds is neither empty nor one per seed.
  TraceResult TraceSeeds(const std::vector<double>& xy, const std::vector<int>& curveIds) const;

  /// The live wire between two pixels on the tensor field: the minimal path from (x0, y0) to
  /// (x1, y1) (8-connected, both included) whose cost favours salient crest pixels whose
  /// Orientation agrees with the step (see "Curves of several clicks"). Throws EdgeTracerError
  /// for pixels outside the field.
  std::vector<std::pair<int, int>> MinimalPath(int x0, int y0, int x1, int y1) const;

  /// The crest pixels within SearchRadius of a click, ranked as FindEdge ranks them (at most
  /// `maximum`; empty for a click outside the image).
  std::vector<std::pair<int, int>> CrestCandidates(double x, double y, std::size_t maximum) const;

  /// True if pixel (x, y) is a crest pixel (see the contract above).
  bool IsCrest(int x, int y) const;

  /// True if pixel (x, y) is a junction pixel: JunctionSaliency ≥ JunctionThreshold and
  /// λ2 ≥ JunctionMinimumLambda2.
  bool IsJunction(int x, int y) const;

  /// True if an edge stops before (x, y): it is a junction pixel, or a neighbour has
  /// JunctionSaliency ≥ JunctionThreshold and λ2 ≥ 1.6 · JunctionMinimumLambda2.
  bool IsBlocked(int x, int y) const;

  const EdgeTracerParameters& GetParameters() const { return this->Parameters; }

private:
  float Sample(const float* map, double x, double y) const;
  float At(const float* map, int x, int y) const { return map[std::size_t(y) * View.Width + x]; }
  void Normal(int x, int y, double* nx, double* ny) const;
  TracedEdge FromChain(const std::vector<std::pair<int, int>>& chain, bool closed) const;
  template <typename Snap, typename TooShort, typename AddEdge>
  int TraceCurve(const std::vector<std::size_t>& members, const std::vector<double>& xy,
    TraceResult& result, Snap& snap, TooShort& tooShort, AddEdge& addEdge) const;
  template <typename Snap, typename TooShort, typename AddEdge>
  int TraceLiveWire(const std::vector<std::size_t>& members, const std::vector<double>& xy,
    TraceResult& result, Snap& snap, TooShort& tooShort, AddEdge& addEdge) const;
  void JoinClickToChain(
    std::vector<std::pair<int, int>>& chain, int stops[4], int cx, int cy) const;
  TracedEdge TraceClick(double x, double y, int* crestX, int* crestY, int stops[4]) const;
  std::vector<std::pair<int, int>> MinimalPathAvoiding(
    int x0, int y0, int x1, int y1, const std::unordered_set<std::int64_t>* avoided) const;
  void Refine(EdgePoint& p) const;

  SaliencyView View;
  EdgeTracerParameters Parameters;
};

} // namespace monocle

#endif
