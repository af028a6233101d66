// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EdgeTracerInternal.h
 * @brief Private to Monocle::Core: what §2.2–2.3's files share (EdgeTracer.cxx: snapping to the
 *        crest; EdgeTracerGrowth.cxx: following it; EdgeTracerTrace.cxx: an edge from one crest
 *        pixel; EdgeTracerJunctions.cxx: seeds, curves and junctions; EdgeTracerLiveWire.cxx:
 *        the minimal path between clicks). The contract is EdgeTracer.h.
 */
#ifndef MonocleEdgeTracerInternal_h
#define MonocleEdgeTracerInternal_h

#include "EdgeTracer.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace monocle
{
namespace tracing
{
// The 8 neighbours in a fixed order (ties between equally smooth candidates go to the first).
constexpr int NeighbourX[8] = { 1, 1, 0, -1, -1, -1, 0, 1 };
constexpr int NeighbourY[8] = { 0, 1, 1, 1, 0, -1, -1, -1 };
// A candidate must lie ahead: its step within 70° of the oriented tangent.
const double AheadCosine = std::cos(70.0 * M_PI / 180.0);
// A step keeps the chain's course when it is within 50° of it.
const double SmoothStepCosine = std::cos(50.0 * M_PI / 180.0);
// A closed curve: the chain returns next to its first pixel after at least this many pixels.
constexpr std::size_t MinimumLoop = 8;

using Pixel = std::pair<int, int>;

// A pixel's key in the tracer's sets and maps: y in the high 32 bits, x in the low ones. Shifted
// as unsigned, so that a pixel off the photo (a negative row, e.g. a neighbour being looked at)
// has a defined key too; for every pixel the bits are those of y · 2^32 + x as before.
inline std::int64_t Key(int x, int y)
{
  return std::int64_t((std::uint64_t(std::uint32_t(y)) << 32) | std::uint32_t(x));
}

inline bool Smaller(const Pixel& a, const Pixel& b) // (y, x) order
{
  return a.second != b.second ? a.second < b.second : a.first < b.first;
}

// How a growth ended.
struct Stop
{
  bool AtJunction = false;
  int X = -1, Y = -1; // the junction pixel the growth did not enter
};

// One-directional growth of a chain (§2.3). Kept outside the class to share the visited set.
struct Growth
{
  std::vector<Pixel> Pixels; // not including the start pixel
  bool Closed = false;
  Stop End;
};

// The ring on which FollowCorners looks for the one branch that continues a boundary.
constexpr int CornerRing = 4;

/// Grows from (x, y) in the direction (tx, ty); pixels in `visited` are never entered (the start
/// pixel is there: returning next to it closes the curve). EdgeTracerGrowth.cxx.
Growth GrowChain(const EdgeTracer& tracer, const SaliencyView& view, const EdgeTracerParameters& p,
  int x, int y, double tx, double ty, std::unordered_set<std::int64_t>& visited, int startX,
  int startY, std::size_t already);

/// Loop erasure: where a pixel comes again, the loop between its two visits is cut out, so the
/// chain stays 8-connected and its pixels distinct. EdgeTracerLiveWire.cxx.
void LoopErase(std::vector<Pixel>& chain);
} // namespace tracing
} // namespace monocle

#endif
