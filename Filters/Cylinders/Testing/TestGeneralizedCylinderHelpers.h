// SPDX-License-Identifier: BSD-3-Clause
// What the §4.1.2 Core tests (TestGeneralizedCylinder*.cxx) share: curves fitted to
// the ground-truth harness's exact projections, the straight-GC truth and the angle between axes.
#ifndef monocle_TestGeneralizedCylinderHelpers_h
#define monocle_TestGeneralizedCylinderHelpers_h

#include "GeneralizedCylinder.h"
#include "GeneralizedCylinderTruth.h"
#include "NurbsCurve.h"
#include "SharedData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

using namespace monocle;

namespace
{
inline NurbsCurve Fit(const std::vector<double>& xy, bool closed)
{
  NurbsFitParameters p;
  p.Tolerance = 0.01;
  return FitNurbs(xy.data(), int(xy.size() / 2), closed, p).Curve;
}

// A straight GC along n = (cos e, 0, sin e) (e: elevation out of the image plane) from
// (x0, 100, 0), length L, radius r(t) for t in [0, 1]; returns the limbs, the cross-section at
// the far end and the true axis.
struct Truth
{
  NurbsCurve Limb1, Limb2, CrossSection;
  double Elevation, Length;
  double (*Radius)(double);
};

inline Truth Straight(double elevation, double length, double (*radius)(double))
{
  const auto gc =
    monocle::testing::ProjectStraightGeneralizedCylinder(50, 100, elevation, length, radius);
  return { Fit(gc.Upper, false), Fit(gc.Lower, false), Fit(gc.Rim, true), elevation, length,
    radius };
}

inline double AngleBetween(const double a[3], const double b[3])
{
  const double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  return std::acos(std::min(1.0, std::fabs(d) / (na * nb)));
}
} // namespace

#endif
