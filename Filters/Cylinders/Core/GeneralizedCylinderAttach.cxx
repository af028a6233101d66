// SPDX-License-Identifier: BSD-3-Clause
// §4.1 — the part graph: attached parts shifted in depth to meet their parents (AttachParts,
// GeneralizedCylinder.h). Each part's own reconstruction is in GeneralizedCylinder.cxx.
#include "GeneralizedCylinder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace monocle
{

namespace
{
// The depth of `axis` at the point of its image polyline nearest to (x, y); *distance gets the
// image distance.
double AxisDepthNear(
  const std::vector<std::array<double, 3>>& axis, double x, double y, double* distance)
{
  double best = std::numeric_limits<double>::infinity(), depth = axis.front()[2];
  for (size_t i = 0; i < axis.size(); ++i)
  {
    const auto& a = axis[i];
    const auto& b = axis[std::min(i + 1, axis.size() - 1)];
    const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    const double t = l2 > 0 ? std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / l2, 0.0, 1.0) : 0;
    const double d = std::hypot(a[0] + t * dx - x, a[1] + t * dy - y);
    if (d < best)
    {
      best = d;
      depth = a[2] + t * (b[2] - a[2]);
    }
  }
  *distance = best;
  return depth;
}
} // namespace

void AttachParts(
  std::vector<GeneralizedCylinderPart>& parts, const std::vector<PartAttachment>& attachments)
{
  const int n = int(parts.size());
  std::vector<int> parent(n, -1);
  for (const PartAttachment& a : attachments)
  {
    if (a.Child < 0 || a.Child >= n || a.Parent < 0 || a.Parent >= n)
    {
      throw GeneralizedCylinderError("An attachment names part " +
        std::to_string(a.Child < 0 || a.Child >= n ? a.Child : a.Parent) + " of " +
        std::to_string(n) + " parts.");
    }
    if (a.Child == a.Parent)
    {
      throw GeneralizedCylinderError("Part " + std::to_string(a.Child) + " is attached to itself.");
    }
    if (parent[a.Child] >= 0 && parent[a.Child] != a.Parent)
    {
      throw GeneralizedCylinderError("Part " + std::to_string(a.Child) +
        " is attached to two parents (" + std::to_string(parent[a.Child]) + " and " +
        std::to_string(a.Parent) + ").");
    }
    parent[a.Child] = a.Parent;
  }
  // parents before children: the depth of each part below a root, found by walking up
  std::vector<int> depth(n, -1);
  for (int p = 0; p < n; ++p)
  {
    int steps = 0;
    for (int q = p; parent[q] >= 0; q = parent[q])
    {
      if (++steps > n)
      {
        throw GeneralizedCylinderError(
          "The attachments of part " + std::to_string(p) + " form a cycle.");
      }
    }
    depth[p] = steps;
  }
  std::vector<int> order(n);
  for (int p = 0; p < n; ++p)
  {
    order[p] = p;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[a] < depth[b]; });
  for (const int child : order)
  {
    if (parent[child] < 0 || parts[child].Axis.empty() || parts[parent[child]].Axis.empty())
    {
      continue;
    }
    const auto& axis = parts[parent[child]].Axis;
    double firstDistance, lastDistance;
    const auto& c = parts[child].Axis;
    const double first = AxisDepthNear(axis, c.front()[0], c.front()[1], &firstDistance);
    const double last = AxisDepthNear(axis, c.back()[0], c.back()[1], &lastDistance);
    const double shift = firstDistance <= lastDistance ? first - c.front()[2] : last - c.back()[2];
    for (auto& a : parts[child].Axis)
    {
      a[2] += shift;
    }
    for (auto& v : parts[child].Vertices)
    {
      v[2] += shift;
    }
  }
}

} // namespace monocle
