// SPDX-License-Identifier: BSD-3-Clause
// GoogleTest of §4.1.1 (Filters/Cylinders/Core/SmoothLocalSymmetry.h).
#include "NurbsCurve.h"
#include "SmoothLocalSymmetry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace monocle;

namespace
{
// A curve through y(x) for x in [x0, x1], fitted within 0.01.
NurbsCurve Graph(double (*y)(double), double x0, double x1, bool reversed = false)
{
  std::vector<double> xy;
  for (int i = 0; i <= 400; ++i)
  {
    const double x = reversed ? x1 + (x0 - x1) * i / 400 : x0 + (x1 - x0) * i / 400;
    xy.push_back(x);
    xy.push_back(y(x));
  }
  NurbsFitParameters p;
  p.Tolerance = 0.01;
  return FitNurbs(xy.data(), 401, false, p).Curve;
}
} // namespace

TEST(SmoothLocalSymmetry, ParallelLinesGiveTheMidline)
{
  for (bool reversed : { false, true })
  {
    const NurbsCurve top = Graph([](double) { return 10.0; }, 0, 100);
    const NurbsCurve bottom = Graph([](double) { return 0.0; }, 0, 100, reversed);
    const SymmetryAxis axis = ComputeSmoothLocalSymmetry(top, bottom);
    EXPECT_EQ(axis.Reversed, reversed);
    ASSERT_GT(axis.Lines.size(), 100u);
    for (const SymmetryLine& l : axis.Lines)
    {
      EXPECT_NEAR(l.Centre[1], 5.0, 1e-6);
      EXPECT_NEAR(l.Length, 10.0, 1e-6);
      EXPECT_NEAR(l.P1[0], l.P2[0], 1e-6); // perpendicular symmetry lines
    }
    EXPECT_LT(axis.Lines.front().Centre[0], 2.0);
    EXPECT_GT(axis.Lines.back().Centre[0], 98.0);
    for (std::size_t i = 1; i < axis.Lines.size(); ++i)
      EXPECT_GE(axis.Lines[i].Centre[0], axis.Lines[i - 1].Centre[0]) << "ordered along c1";
  }
}

// A vase: limbs y = ±(20 + 5 sin(x/10)); the axis is y = 0 and the lines measure the width.
TEST(SmoothLocalSymmetry, VaseAxisAndRadius)
{
  const NurbsCurve upper = Graph([](double x) { return 20 + 5 * std::sin(x / 10); }, 0, 120);
  const NurbsCurve lower = Graph([](double x) { return -(20 + 5 * std::sin(x / 10)); }, 0, 120);
  const SymmetryAxis axis = ComputeSmoothLocalSymmetry(upper, lower);
  ASSERT_GT(axis.Lines.size(), 100u);
  for (const SymmetryLine& l : axis.Lines)
  {
    EXPECT_NEAR(l.Centre[1], 0.0, 1e-3);
    EXPECT_NEAR(l.Length, 2 * (20 + 5 * std::sin(l.Centre[0] / 10)), 0.05);
  }
}

// A cone: y = ±(10 + 0.2 x): symmetric pairs are not vertical, but their centres are on y = 0.
TEST(SmoothLocalSymmetry, ConeAxis)
{
  const NurbsCurve upper = Graph([](double x) { return 10 + 0.2 * x; }, 0, 100);
  const NurbsCurve lower = Graph([](double x) { return -(10 + 0.2 * x); }, 0, 100);
  const SymmetryAxis axis = ComputeSmoothLocalSymmetry(upper, lower);
  ASSERT_GT(axis.Lines.size(), 50u);
  for (const SymmetryLine& l : axis.Lines)
    EXPECT_NEAR(l.Centre[1], 0.0, 1e-4);
}

TEST(SmoothLocalSymmetry, LimbsThatDoNotOverlapAreRefused)
{
  const NurbsCurve left = Graph([](double) { return 0.0; }, 0, 50);
  const NurbsCurve right = Graph([](double) { return 10.0; }, 200, 250);
  EXPECT_THROW(ComputeSmoothLocalSymmetry(left, right), SymmetryError);
  const NurbsCurve space(2, 3, { 0, 0, 1, 1 }, { 0, 0, 0, 1, 1, 1 });
  EXPECT_THROW(ComputeSmoothLocalSymmetry(space, left), SymmetryError);
  SymmetryParameters p;
  p.Samples = 2;
  EXPECT_THROW(ComputeSmoothLocalSymmetry(left, left, p), SymmetryError);
}

// A bent tube: limbs on circles of radius 60 and 40 about one centre; the axis is the circle of
// radius 50 and the symmetry lines are radial, 20 long.
TEST(SmoothLocalSymmetry, BentTube)
{
  const auto arc = [](double r)
  {
    std::vector<double> xy;
    for (int i = 0; i <= 300; ++i)
    {
      const double t = 0.2 + 1.6 * i / 300;
      xy.push_back(r * std::cos(t));
      xy.push_back(r * std::sin(t));
    }
    NurbsFitParameters p;
    p.Tolerance = 0.005;
    return FitNurbs(xy.data(), 301, false, p).Curve;
  };
  const SymmetryAxis axis = ComputeSmoothLocalSymmetry(arc(60), arc(40));
  ASSERT_GT(axis.Lines.size(), 100u);
  for (const SymmetryLine& l : axis.Lines)
  {
    EXPECT_NEAR(std::hypot(l.Centre[0], l.Centre[1]), 50.0, 0.02);
    EXPECT_NEAR(l.Length, 20.0, 0.02);
  }
}

// Found by FuzzGeneralizedCylinder: two limbs shrunk to points make the symmetry function vanish
// everywhere, every sample pairs with every other (~10⁵ local symmetries) and the chain's dynamic
// programme ran for minutes. Now that is refused at once, with the reason.
TEST(SmoothLocalSymmetry, PointLikeLimbsAreRefusedQuickly)
{
  const NurbsCurve a(2, 2, { 0, 0, 1, 2, 2 }, { 160, 128, 160, 128, 160, 128 });
  const NurbsCurve b(2, 2, { 0, 0, 1, 2, 3, 3 }, { 128, 128, 128, 128, 128, 128, 128, 128 });
  SymmetryParameters p;
  p.Samples = 300;
  try
  {
    ComputeSmoothLocalSymmetry(a, b, p);
    FAIL() << "point-like limbs were accepted";
  }
  catch (const SymmetryError& e)
  {
    const std::string what = e.what(); // no pairs (the zeros give none), or too many
    EXPECT_TRUE(what.find("no symmetry line") != std::string::npos ||
      what.find("degenerate") != std::string::npos)
      << what;
  }
}
