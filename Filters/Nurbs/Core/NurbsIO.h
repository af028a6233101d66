// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NurbsIO.h
 * @brief NURBS curves (NurbsCurve.h) to and from Wavefront OBJ free-form curves and JSON.
 *
 * OBJ (the free-form geometry statements of the OBJ specification), per curve:
 *   v x y z [w]                       its control points (z = 0 for 2-D curves; w when ≠ 1)
 *   cstype bspline | cstype rat bspline
 *   deg d−1
 *   curv u_{d−1} u_N i_1 … i_N        1-based (negative: relative) vertex indices
 *   parm u u_0 … u_{N+d−1}            the knots
 *   end
 * Monocle adds comments a plain OBJ reader ignores: `# monocle dimension 2` and
 * `# monocle closed` before a curve's `cstype`. A closed curve is written with its wrapped
 * (periodic) control points, so other readers see the same, seamless curve.
 *
 * JSON: {"format": "monocle-nurbs", "version": 1, "curves": [{"order": d, "dimension": 2|3,
 * "closed": bool, "knots": [...], "controlPoints": [[x, y(, z)], ...], "weights": [...]}]}.
 *
 * Reading validates everything through the NurbsCurve constructor; malformed input raises
 * NurbsError naming the line (OBJ) or the field (JSON). Reading what was written gives the
 * same curves bit for bit (numbers are written with 17 significant digits).
 */
#ifndef monocle_NurbsIO_h
#define monocle_NurbsIO_h

#include "NurbsCurve.h"

#include <string>
#include <vector>

namespace monocle
{
std::string WriteNurbsOBJ(const std::vector<NurbsCurve>& curves);
std::vector<NurbsCurve> ReadNurbsOBJ(const std::string& text);
std::string WriteNurbsJSON(const std::vector<NurbsCurve>& curves);
std::vector<NurbsCurve> ReadNurbsJSON(const std::string& text);
} // namespace monocle

#endif
