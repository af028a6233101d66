// SPDX-License-Identifier: BSD-3-Clause
// Whole human edges from coarse clicks (MonocleBenchmarkWholeEdges): what the benchmark's files
// share. BenchmarkWholeEdges.cxx states the protocol and holds the report and the options;
// BenchmarkWholeEdgesData.cxx the photos, their human edges and the measures on them;
// BenchmarkWholeEdgesPerson.cxx the simulated person, IntelligentScissors and reproducibility.
#ifndef MonocleBenchmarkWholeEdges_h
#define MonocleBenchmarkWholeEdges_h

#include "EdgeTracer.h"
#include "Saliency.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace wholeedges
{
using Clock = std::chrono::steady_clock;
constexpr int MinimumPieceLength = 40;
constexpr double AgreementRadius = 2.0;
constexpr double AgreementAnnotators = 0.6;
constexpr double AgreementAlong = 0.9;
constexpr double ClickRadius = 2.0;
constexpr double Tolerance = 4.0; // BSDS500's
constexpr double TracedShare = 0.9;
constexpr int MaximumClicks = 6;
constexpr double BoundaryRadius = 2.0;
constexpr int ReproducibilityClicks = 20;
constexpr double ReproducibilityRadius = 5.0;
constexpr int BorderMargin = 2;

// Neighbours P2..P9 clockwise from north (Zhang & Suen's numbering).
constexpr int DX[8] = { 0, 1, 1, 1, 0, -1, -1, -1 };
constexpr int DY[8] = { -1, -1, 0, 1, 1, 1, 0, -1 };

struct HumanEdge
{
  std::vector<cv::Point> Pixels; // in walking order
  bool Closed = false;
};

struct Photo
{
  std::string Name;
  cv::Mat Bgr;
  int W = 0, H = 0;
  std::vector<float> L1, L2, Theta, CS, JS;
  monocle::SaliencyView View;
  cv::Mat AnyBoundary; // CV_8U, 255 on a boundary pixel of any annotator
  int Annotators = 0;
  std::vector<HumanEdge> Edges;
};

extern std::vector<Photo> Photos;
extern std::string OverlayDir; // --overlays=DIR

// The saliency's parameters (BenchmarkWholeEdgesData.cxx): the library's defaults, but for the
// options.
extern double Scale, LowThreshold, HighThreshold, DerivativeScale, TokenTangentWeight;
// The tracer's parameters (BenchmarkWholeEdgesPerson.cxx): the library's defaults, but for the
// options.
extern bool PerEdge;
extern double BridgeLength;
extern int MinimumEdgeLength;
extern bool FollowCorners;
extern double MinimumSaliency, JunctionMinimumLambda2, BridgeAngle, MaximumTurn, JunctionThreshold;

// BenchmarkWholeEdgesData.cxx
bool On(const cv::Mat& m, int x, int y);
bool Load(std::string photos, std::string annotations, int maxPhotos);
void Stamp(cv::Mat& mask, const std::vector<cv::Point2d>& points, double radius);
double Covered(const HumanEdge& e, const cv::Mat& mask);
bool NearBoundary(const cv::Mat& boundary, double x, double y, double radius);
cv::Point2d Near(const cv::Point& p, double radius, std::mt19937& random);
std::mt19937 Random(std::size_t photo, std::size_t edge, int measure);
double Percentile(std::vector<double> v, double q);
double Median(std::vector<double> v);

struct Figures
{
  bool Person = false, Scissors = false, Reproducibility = false;
  std::vector<double> Clicks; // per edge, 7 = "> 6"
  std::size_t Points = 0, OnBoundary = 0;
  std::vector<double> Ms;
  std::size_t ScissorsTraced = 0, ScissorsPoints = 0, ScissorsOnBoundary = 0;
  std::vector<double> ScissorsMs;
  std::size_t Reproducible = 0;
  std::vector<double> FirstCoverage; // share of the edge traced by the first click
  std::vector<double> Distinct;      // distinct results of the 20 reproducibility clicks
  std::size_t ReproducibilityRefused = 0, ReproducibilityClicksGiven = 0;
  // pairs of the 20 clicks of an edge whose results differ although the second click's crest
  // pixel lies on the first one's chain (the growth depends on where it starts), and those whose
  // crest does not (the clicks snapped to different crests, or a trace stopped short of it)
  std::size_t DifferOnChain = 0, DifferOffChain = 0;
  std::size_t Edges = 0;
  std::map<std::string, int> Stops; // first-click diagnostics

  void Add(const Figures& o)
  {
    Person |= o.Person;
    Scissors |= o.Scissors;
    Reproducibility |= o.Reproducibility;
    Clicks.insert(Clicks.end(), o.Clicks.begin(), o.Clicks.end());
    Points += o.Points;
    OnBoundary += o.OnBoundary;
    Ms.insert(Ms.end(), o.Ms.begin(), o.Ms.end());
    ScissorsTraced += o.ScissorsTraced;
    ScissorsPoints += o.ScissorsPoints;
    ScissorsOnBoundary += o.ScissorsOnBoundary;
    ScissorsMs.insert(ScissorsMs.end(), o.ScissorsMs.begin(), o.ScissorsMs.end());
    Reproducible += o.Reproducible;
    FirstCoverage.insert(FirstCoverage.end(), o.FirstCoverage.begin(), o.FirstCoverage.end());
    Distinct.insert(Distinct.end(), o.Distinct.begin(), o.Distinct.end());
    ReproducibilityRefused += o.ReproducibilityRefused;
    DifferOnChain += o.DifferOnChain;
    DifferOffChain += o.DifferOffChain;
    ReproducibilityClicksGiven += o.ReproducibilityClicksGiven;
    Edges = std::max(Edges, o.Edges); // set per photo; overall is recomputed
    for (const auto& s : o.Stops)
      Stops[s.first] += s.second;
  }
  double Share(double limit) const
  {
    return Clicks.empty()
      ? 0
      : double(std::count_if(Clicks.begin(), Clicks.end(), [=](double c) { return c <= limit; })) /
        Clicks.size();
  }
  double MedianClicks() const { return Median(Clicks); }
  double OneClick() const { return Share(1); }
  double WithinTwo() const { return Share(2); }
  double OverSix() const { return Clicks.empty() ? 0 : 1 - Share(MaximumClicks); }
  double OnBoundaryShare() const { return Points ? double(OnBoundary) / Points : 0; }
  double ScissorsShare() const { return Edges ? double(ScissorsTraced) / Edges : 0; }
  double ScissorsOnBoundaryShare() const
  {
    return ScissorsPoints ? double(ScissorsOnBoundary) / ScissorsPoints : 0;
  }
  double ReproducibleShare() const { return Edges ? double(Reproducible) / Edges : 0; }
};

// BenchmarkWholeEdgesPerson.cxx
Figures RunPerson(std::size_t index);
Figures RunScissors(std::size_t index);
Figures RunReproducibility(std::size_t index);
} // namespace wholeedges

#endif
