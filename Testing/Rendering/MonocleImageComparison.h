// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MonocleImageComparison.h
 * @brief Baseline comparison for Monocle's rendering tests.
 *
 * VTK's stock comparison (vtkTesting::RegressionTest) is lenient: per-pixel threshold 105,
 * 2-pixel shift, 3×3 averaging — a changed background colour passes. Every rendering test
 * therefore also runs a strict vtkImageDifference (threshold 0, no shift, no averaging) whose
 * error must stay below `--max-error` (default 10, for llvmpipe/Mesa rounding).
 *
 * Command line of a test using it:
 *   -V BASELINE.png -T TMPDIR      compare (both checks must pass)
 *   --expect-mismatch              succeed only if the comparison ran and FAILED (the test's
 *                                  deliberately changed scene); a missing baseline still fails
 *   --generate-baseline OUT.png    write the rendering and succeed (look at it before committing)
 *   --max-error E                  strict-check tolerance
 */
#ifndef MonocleImageComparison_h
#define MonocleImageComparison_h

#include "vtkSmartPointer.h"

class vtkActor;
class vtkAlgorithm;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;

namespace monocle
{
namespace testing
{
/// True if argv has `flag`.
bool HasFlag(int argc, char* argv[], const char* flag);

/// An offscreen window of width × height showing `renderer` with an orthographic camera that
/// fits a photo of that many pixels exactly (one pixel per photo pixel, VTK's frame, y up).
void FramePhoto(vtkRenderWindow* window, vtkRenderer* renderer, int width, int height);

/// Eight coarse clicks on the bundled coffee photo (VTK frame, y up): saucer rim, cup rim, coffee
/// surface, saucer left and right, spoon, handle, cup side. Shared by the tests that trace it.
constexpr double CoffeeClicks[8][2] = { { 300, 16 }, { 290, 381 }, { 290, 297 }, { 80, 169 },
  { 478, 169 }, { 400, 120 }, { 200, 124 }, { 405, 249 } };

/// An actor drawing `lines` with one hue per cell (8 hues), `width` pixels wide, at height z.
vtkSmartPointer<vtkActor> ColourPerCell(vtkPolyData* lines, double width, double z);

/// Compares `window` with the baseline named on the command line; returns the process exit code.
int CompareWithBaseline(vtkRenderWindow* window, int argc, char* argv[]);

/// The same for an image made elsewhere (e.g. a screenshot file read by `image`).
int CompareImageWithBaseline(vtkAlgorithm* image, int argc, char* argv[]);
} // namespace testing
} // namespace monocle

#endif
