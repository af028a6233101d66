// SPDX-License-Identifier: BSD-3-Clause
// Whole human edges from coarse clicks on real photos (the issue "on real photos one coarse click
// does not give the edge a person means"): its measurement protocol, run on the BSDS500 photos of
// the shared data, Monocle (§2.1–2.3, library defaults everywhere) beside OpenCV's
// IntelligentScissorsMB on the same edges.
//
// Data: `<shared>/bsds500/bsds500_<id>.jpg` with `bsds500_<id>_segments<k>.png` (16-bit region
// labels of annotator k = 1, 2, …, row 0 at the top like the JPEG). <shared> is the environment
// variable MONOCLE_SHARED_DATA_DIR if set, else the CMake cache path of the same name. Without
// the folder or a needed file the program says why and exits 77 (ctest's skip code).
//
// Protocol (every photo processed in the frame of the cv::Mat, row 0 at the top; grey = Rec. 601
// luma of the 8-bit RGB as monocle::ConvertToGrey computes it; default SaliencyParameters and
// EdgeTracerParameters):
//  - Boundaries of an annotator: pixel (x, y) is on a boundary when its label differs from that of
//    (x + 1, y) or (x, y + 1) (BSDS's seg2bmap convention, one pixel wide on one side).
//  - Human edges: annotator 1's boundaries, thinned to one pixel (Zhang–Suen), cut at branch
//    points (a pixel whose 8-neighbour cycle has ≥ 3 0→1 crossings: it and its 8 neighbours are
//    removed), pixels within 2 px of the photo's border dropped; each 8-connected piece is ordered
//    by walking it from an end (the end giving the longest walk; a piece without an end is a
//    closed loop walked from its first pixel in (y, x) order; pixels off the walk — leftover
//    spurs — are dropped); pieces ≥ 40 px are kept if along ≥ 90 % of their pixels ≥ 60 % of the
//    annotators have a boundary within 2 px (Euclidean distance between pixel centres).
//  - Coverage of an edge by a set of points: the share of the edge's pixels within 4 px
//    (BSDS500's tolerance) of one of the points; an edge is traced when that share is ≥ 90 %.
//  - Simulated person: clicks within 2 px (uniform in the disc) of the edge's middle pixel (half
//    way along its walk); while the edge is not traced and fewer than six clicks were given, it
//    adds a click within 2 px of the middle of the longest run of untraced pixels (a run wraps
//    round a closed edge). All clicks so far are given as one curve: TraceCurve() below
//    (TraceSeeds(xy, curveIds) with one CurveId); what is traced is the
//    sub-pixel points (SubX, SubY) of every edge of the result. Clicks per edge = the clicks
//    given when the edge became traced; an edge not traced after six counts as 7 ("> 6") in the
//    median.
//  - Traced points on a boundary: the share of the final traced points (all edges) within 2 px
//    (Euclidean, from the sub-pixel point to a pixel centre) of a boundary pixel of ANY annotator,
//    boundaries computed from all the `_segments<k>.png` files as above (not `_boundaries.png`).
//  - ms per click: the time of each TraceCurve call (the answer to one click, which traces the
//    whole curve so far); median and p95 over all calls. The saliency (once per photo) is not in
//    it.
//  - IntelligentScissorsMB (parameters of BenchmarkEdgeTracer.cxx: Canny 32/100, gradient limit
//    200, applyImage once per photo) given the human edge's two end pixels: buildMap(start) +
//    getContour(end); a closed edge gets two paths, start → middle and middle → start. Reported:
//    share of edges traced by its contour (same 90 % / 4 px rule), its contour points within 2 px
//    of a boundary, ms per path.
//  - Reproducibility: per edge, 20 clicks at uniformly random pixels of the middle half of its
//    walk, each moved by a random offset uniform in the 5 px disc, each traced alone; the edge is
//    reproducible when all 20 give the identical set of output points (a refused click gives the
//    empty set).
//  - First-click stop reasons (diagnostics, not goals): the status of the first click, and for
//    each free end of the edge it gave that lies inside the human edge (within 4 px of it, more
//    than 4 px from its ends): "fade" (CurveSaliency one step ahead below MinimumSaliency),
//    "corner/branch" (a crest pixel off the chain among the end's 8 neighbours: growth refused
//    it), "crest break" (salient ahead but no crest pixel); ends at a junction are counted apart;
//    an end off the human edge is "past the human edge's end" when the chain, walked from the
//    click, leaves the human edge within 2 × 4 px of one of its ends, else "left midway".
//  Every random draw comes from std::mt19937 seeded by (photo, edge, measure): results do not
//  depend on timing or order.
//
// Run:   build/bin/MonocleBenchmarkWholeEdges            (Google Benchmark; the table at the end)
// Check: build/bin/MonocleBenchmarkWholeEdges --check --max-median-clicks=1.5 --min-within-two=0.8
//          --min-on-boundary=0.95 --min-reproducible=0.9
//        runs the protocol once, prints the table, and exits 1 naming every goal missed.
// Other options: --paper (the paper's §2.1–2.3 settings: PaperSaliencyParameters() and
//   PaperEdgeTracerParameters(), before the options that follow it; default the library's, the
//   photo settings); --max-photos=N (the first N photos, in name order); --bridge-length=L and
//   --minimum-edge-length=N (the tracer's BridgeLength and MinimumEdgeLength; default the
//   library's, 8 and 2); --follow-corners, --no-follow-corners (FollowCorners on, off; default the
//   library's, off); --bridge-angle=A, --maximum-turn=A,
//   --junction-threshold=J, --junction-minimum-lambda2=L, --minimum-saliency=M (the tracer's);
//   --derivative-scale=S, --token-tangent-weight=W (the saliency's DerivativeScale and
//   TokenTangentWeight);
//   --per-edge prints one line per click of the simulated person (the edge, the click, the share
//   of the edge covered so far, the points traced, the clicks refused);
//   --scale=S (the saliency's σ, default the library's); --low-threshold=T, --high-threshold=T
//   (the saliency's Canny thresholds, default the library's);
//   --photos=DIR [--annotations=DIR2]: every `<stem>.jpg` / `<stem>.png` in DIR (names ending in
//   `_segments<k>` or `_boundaries` excluded) with its annotations `<stem>_segments<k>.png` in
//   DIR2 (default DIR) — any BSDS-like folder (export a BSDS `.mat`'s groundTruth{k}.Segmentation
//   to 16-bit PNGs).
//   --overlays=DIR writes `<photo>_first_click.png` there: the human edges (green), what the first
//   click traced (red), the first click (cyan circle), the clicks each edge needed (7 = "> 6").
// Figures: RESULTS.md.
#include "EdgeTracer.h"
#include "Saliency.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/segmentation.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace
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

std::vector<Photo> Photos;
std::string OverlayDir; // --overlays=DIR

bool Exists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// seg2bmap: a label differing from the right or lower neighbour's.
cv::Mat Boundary(const cv::Mat& labels)
{
  cv::Mat b(labels.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
    {
      const unsigned short v = labels.at<unsigned short>(y, x);
      if ((x + 1 < labels.cols && labels.at<unsigned short>(y, x + 1) != v) ||
        (y + 1 < labels.rows && labels.at<unsigned short>(y + 1, x) != v))
        b.at<unsigned char>(y, x) = 255;
    }
  return b;
}

// Neighbours P2..P9 clockwise from north (Zhang & Suen's numbering).
constexpr int DX[8] = { 0, 1, 1, 1, 0, -1, -1, -1 };
constexpr int DY[8] = { -1, -1, 0, 1, 1, 1, 0, -1 };

bool On(const cv::Mat& m, int x, int y)
{
  return x >= 0 && y >= 0 && x < m.cols && y < m.rows && m.at<unsigned char>(y, x) != 0;
}

int Crossings(const cv::Mat& m, int x, int y)
{
  int c = 0;
  for (int k = 0; k < 8; ++k)
    c += !On(m, x + DX[k], y + DY[k]) && On(m, x + DX[(k + 1) % 8], y + DY[(k + 1) % 8]);
  return c;
}

void ZhangSuen(cv::Mat& m)
{
  for (bool changed = true; changed;)
  {
    changed = false;
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<cv::Point> remove;
      for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x)
        {
          if (!On(m, x, y))
            continue;
          bool p[8];
          int b = 0;
          for (int k = 0; k < 8; ++k)
            b += p[k] = On(m, x + DX[k], y + DY[k]);
          if (b < 2 || b > 6 || Crossings(m, x, y) != 1)
            continue;
          // p[0]=P2 (N), p[2]=P4 (E), p[4]=P6 (S), p[6]=P8 (W)
          const bool keep = pass == 0 ? (p[0] && p[2] && p[4]) || (p[2] && p[4] && p[6])
                                      : (p[0] && p[2] && p[6]) || (p[0] && p[4] && p[6]);
          if (!keep)
            remove.emplace_back(x, y);
        }
      for (const cv::Point& q : remove)
        m.at<unsigned char>(q) = 0;
      changed = changed || !remove.empty();
    }
  }
}

// Walks a piece from `start`: 4-neighbours first, then diagonals, in a fixed order.
std::vector<cv::Point> Walk(const cv::Mat& piece, cv::Point start)
{
  cv::Mat seen(piece.size(), CV_8U, cv::Scalar(0));
  std::vector<cv::Point> path{ start };
  seen.at<unsigned char>(start) = 1;
  for (cv::Point p = start;;)
  {
    bool moved = false;
    for (int pass = 0; pass < 2 && !moved; ++pass)
      for (int k = pass; k < 8 && !moved; k += 2)
      {
        const cv::Point q(p.x + DX[k], p.y + DY[k]);
        if (On(piece, q.x, q.y) && !seen.at<unsigned char>(q))
        {
          seen.at<unsigned char>(q) = 1;
          path.push_back(q);
          p = q;
          moved = true;
        }
      }
    if (!moved)
      return path;
  }
}

cv::Mat DistanceTo(const cv::Mat& boundary)
{
  cv::Mat distance;
  cv::distanceTransform(boundary == 0, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return distance;
}

std::vector<HumanEdge> HumanEdges(const std::vector<cv::Mat>& boundaries)
{
  cv::Mat skeleton = boundaries[0].clone();
  ZhangSuen(skeleton);
  cv::Mat cut = skeleton.clone();
  for (int y = 0; y < skeleton.rows; ++y)
    for (int x = 0; x < skeleton.cols; ++x)
      if (On(skeleton, x, y) && Crossings(skeleton, x, y) >= 3)
        cv::rectangle(cut, { x - 1, y - 1 }, { x + 1, y + 1 }, cv::Scalar(0), cv::FILLED);
  cv::rectangle(cut, { 0, 0 }, { cut.cols - 1, cut.rows - 1 }, cv::Scalar(0), 2 * BorderMargin);
  std::vector<cv::Mat> near;
  for (const cv::Mat& b : boundaries)
    near.push_back(DistanceTo(b) <= AgreementRadius);
  const int needed = int(std::ceil(AgreementAnnotators * boundaries.size() - 1e-9));
  cv::Mat labels;
  const int n = cv::connectedComponents(cut, labels, 8, CV_32S);
  std::vector<std::vector<cv::Point>> pieces(n);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (labels.at<int>(y, x) > 0)
        pieces[labels.at<int>(y, x)].emplace_back(x, y); // (y, x) order
  std::vector<HumanEdge> edges;
  for (int i = 1; i < n; ++i)
  {
    if (int(pieces[i].size()) < MinimumPieceLength)
      continue;
    const cv::Mat piece = labels == i;
    HumanEdge e;
    bool anyEnd = false;
    for (const cv::Point& p : pieces[i])
    {
      int neighbours = 0;
      for (int k = 0; k < 8; ++k)
        neighbours += On(piece, p.x + DX[k], p.y + DY[k]);
      if (neighbours == 1)
      {
        anyEnd = true;
        std::vector<cv::Point> walk = Walk(piece, p);
        if (walk.size() > e.Pixels.size())
          e.Pixels = std::move(walk);
      }
    }
    if (!anyEnd)
    {
      e.Pixels = Walk(piece, pieces[i].front());
      const cv::Point d = e.Pixels.back() - e.Pixels.front();
      e.Closed = std::abs(d.x) <= 1 && std::abs(d.y) <= 1;
    }
    if (int(e.Pixels.size()) < MinimumPieceLength)
      continue;
    std::size_t agreed = 0;
    for (const cv::Point& p : e.Pixels)
    {
      int votes = 0;
      for (const cv::Mat& m : near)
        votes += m.at<unsigned char>(p) != 0;
      agreed += votes >= needed;
    }
    if (agreed >= AgreementAlong * e.Pixels.size())
      edges.push_back(std::move(e));
  }
  return edges;
}

std::string SharedDataDir()
{
  if (const char* env = std::getenv("MONOCLE_SHARED_DATA_DIR"))
    return env;
  return MONOCLE_SHARED_DATA_DIR;
}

// The saliency's parameters: the library's defaults, but for --scale=S (σ).
double Scale = monocle::SaliencyParameters().Scale;
double LowThreshold = monocle::SaliencyParameters().LowThreshold;
double HighThreshold = monocle::SaliencyParameters().HighThreshold;
double DerivativeScale = monocle::SaliencyParameters().DerivativeScale;
double TokenTangentWeight = monocle::SaliencyParameters().TokenTangentWeight;
monocle::SaliencyParameters PhotoSaliencyParameters()
{
  monocle::SaliencyParameters p;
  p.Scale = Scale;
  p.LowThreshold = LowThreshold;
  p.HighThreshold = HighThreshold;
  p.DerivativeScale = DerivativeScale;
  p.TokenTangentWeight = TokenTangentWeight;
  return p;
}

// Reads the photos and annotations and computes the saliency; false (with a message) when the
// data are absent.
bool Load(std::string photos, std::string annotations, int maxPhotos)
{
  if (photos.empty())
    photos = SharedDataDir() + "/bsds500";
  if (annotations.empty())
    annotations = photos;
  if (!Exists(photos) || !Exists(annotations))
  {
    std::cerr << "the research photo set BSDS500 is absent (no photo folder " << photos
              << " or annotation folder " << annotations
              << "; set MONOCLE_SHARED_DATA_DIR or --photos): skipped\n";
    return false;
  }
  std::vector<cv::String> files, more;
  cv::glob(photos + "/*.jpg", files, false);
  cv::glob(photos + "/*.png", more, false);
  files.insert(files.end(), more.begin(), more.end());
  std::vector<std::string> stems;
  for (const std::string& f : files)
  {
    std::string stem = f.substr(0, f.rfind('.'));
    if (EndsWith(stem, "_boundaries") || stem.find("_segments") != std::string::npos)
      continue;
    stems.push_back(stem.substr(stem.rfind('/') + 1));
  }
  std::sort(stems.begin(), stems.end());
  if (maxPhotos > 0 && int(stems.size()) > maxPhotos)
    stems.resize(maxPhotos);
  if (stems.empty())
  {
    std::cerr << "the research photo set BSDS500 is absent (no photo in " << photos
              << "): skipped\n";
    return false;
  }
  for (const std::string& stem : stems)
  {
    Photo ph;
    ph.Name = stem.rfind("bsds500_", 0) == 0 ? stem.substr(8) : stem;
    const std::string jpg = photos + "/" + stem + ".jpg";
    ph.Bgr = cv::imread(Exists(jpg) ? jpg : photos + "/" + stem + ".png", cv::IMREAD_COLOR);
    std::vector<cv::Mat> boundaries;
    for (int k = 1;; ++k)
    {
      const std::string path = annotations + "/" + stem + "_segments" + std::to_string(k) + ".png";
      if (!Exists(path))
        break;
      const cv::Mat labels = cv::imread(path, cv::IMREAD_UNCHANGED);
      if (labels.type() != CV_16U || labels.size() != ph.Bgr.size())
      {
        std::cerr << path << " is not a 16-bit label image of the photo's size: skipped\n";
        return false;
      }
      boundaries.push_back(Boundary(labels));
    }
    if (ph.Bgr.empty() || boundaries.empty())
    {
      std::cerr << "cannot read " << stem << " or its " << stem << "_segments1.png in "
                << annotations << ": skipped\n";
      return false;
    }
    ph.W = ph.Bgr.cols;
    ph.H = ph.Bgr.rows;
    ph.Annotators = int(boundaries.size());
    ph.AnyBoundary = cv::Mat(ph.Bgr.size(), CV_8U, cv::Scalar(0));
    for (const cv::Mat& b : boundaries)
      ph.AnyBoundary |= b;
    ph.Edges = HumanEdges(boundaries);
    cv::Mat rgb;
    cv::cvtColor(ph.Bgr, rgb, cv::COLOR_BGR2RGB);
    const std::size_t n = std::size_t(ph.W) * ph.H;
    std::vector<float> grey(n);
    monocle::ConvertToGrey(rgb.ptr<unsigned char>(), 3, n, grey.data());
    for (auto* m : { &ph.L1, &ph.L2, &ph.Theta, &ph.CS, &ph.JS })
      m->assign(n, 0.f);
    monocle::ComputeSaliency(grey.data(), ph.W, ph.H, { 0, 0, ph.W, ph.H },
      PhotoSaliencyParameters(),
      { ph.L1.data(), ph.L2.data(), ph.Theta.data(), ph.CS.data(), ph.JS.data() });
    Photos.push_back(std::move(ph));
  }
  for (Photo& ph : Photos)
    ph.View = { ph.W, ph.H, ph.CS.data(), ph.L1.data(), ph.Theta.data(), ph.JS.data() };
  return true;
}

// The tracer's parameters: the library's defaults, but for the options (--bridge-length=L:
// BridgeLength; 0 is the paper's §2.3, 8, the default, lets curves go on through junctions where
// they continue).
bool PerEdge = false; // --per-edge: one line per click of the simulated person
double BridgeLength = monocle::EdgeTracerParameters().BridgeLength;
int MinimumEdgeLength = monocle::EdgeTracerParameters().MinimumEdgeLength;
bool FollowCorners = monocle::EdgeTracerParameters().FollowCorners;
double MinimumSaliency = monocle::EdgeTracerParameters().MinimumSaliency;
double JunctionMinimumLambda2 = monocle::EdgeTracerParameters().JunctionMinimumLambda2;
double BridgeAngle = monocle::EdgeTracerParameters().BridgeAngle;
double MaximumTurn = monocle::EdgeTracerParameters().MaximumTurn;
double JunctionThreshold = monocle::EdgeTracerParameters().JunctionThreshold;
monocle::EdgeTracerParameters TracerParameters()
{
  monocle::EdgeTracerParameters p;
  p.BridgeAngle = BridgeAngle;
  p.MaximumTurn = MaximumTurn;
  p.JunctionThreshold = JunctionThreshold;
  p.MinimumSaliency = MinimumSaliency;
  p.JunctionMinimumLambda2 = JunctionMinimumLambda2;
  p.BridgeLength = BridgeLength;
  p.MinimumEdgeLength = MinimumEdgeLength;
  p.FollowCorners = FollowCorners;
  return p;
}

// The clicks of one curve, traced: all of them one curve (CurveId 0), in click order.
monocle::TraceResult TraceCurve(const monocle::EdgeTracer& tracer, const std::vector<double>& xy)
{
  return tracer.TraceSeeds(xy, std::vector<int>(xy.size() / 2, 0));
}

std::vector<cv::Point2d> Points(const monocle::TraceResult& r)
{
  std::vector<cv::Point2d> points;
  for (const monocle::TracedEdge& e : r.Edges)
    for (const monocle::EdgePoint& p : e.Points)
      points.emplace_back(p.SubX, p.SubY);
  return points;
}

// Pixels within `radius` of one of the points (pixel centres, Euclidean).
void Stamp(cv::Mat& mask, const std::vector<cv::Point2d>& points, double radius)
{
  mask.setTo(0);
  const int r = int(std::ceil(radius));
  for (const cv::Point2d& p : points)
  {
    const int cx = int(std::lround(p.x)), cy = int(std::lround(p.y));
    for (int y = std::max(0, cy - r - 1); y <= std::min(mask.rows - 1, cy + r + 1); ++y)
      for (int x = std::max(0, cx - r - 1); x <= std::min(mask.cols - 1, cx + r + 1); ++x)
        if ((x - p.x) * (x - p.x) + (y - p.y) * (y - p.y) <= radius * radius)
          mask.at<unsigned char>(y, x) = 1;
  }
}

double Covered(const HumanEdge& e, const cv::Mat& mask)
{
  std::size_t in = 0;
  for (const cv::Point& p : e.Pixels)
    in += mask.at<unsigned char>(p) != 0;
  return double(in) / e.Pixels.size();
}

bool NearBoundary(const cv::Mat& boundary, double x, double y, double radius)
{
  const int r = int(std::ceil(radius)) + 1;
  const int cx = int(std::lround(x)), cy = int(std::lround(y));
  for (int j = cy - r; j <= cy + r; ++j)
    for (int i = cx - r; i <= cx + r; ++i)
      if (On(boundary, i, j) && (i - x) * (i - x) + (j - y) * (j - y) <= radius * radius)
        return true;
  return false;
}

// The middle pixel of the longest run of uncovered pixels (wrapping round a closed edge).
cv::Point LongestUntracedMiddle(const HumanEdge& e, const cv::Mat& mask)
{
  const int n = int(e.Pixels.size());
  const auto uncovered = [&](int i) { return mask.at<unsigned char>(e.Pixels[i % n]) == 0; };
  int start = 0;
  if (e.Closed) // start the scan on a covered pixel so that no run is split
    while (start < n && uncovered(start))
      ++start;
  int bestStart = 0, bestLength = 0;
  for (int i = 0; i < n;)
  {
    if (!uncovered(start + i))
    {
      ++i;
      continue;
    }
    int j = i;
    while (j < n && uncovered(start + j))
      ++j;
    if (j - i > bestLength)
    {
      bestLength = j - i;
      bestStart = start + i;
    }
    i = j;
  }
  return e.Pixels[(bestStart + bestLength / 2) % n];
}

cv::Point2d Near(const cv::Point& p, double radius, std::mt19937& random)
{
  std::uniform_real_distribution<double> unit(0, 1);
  const double a = 2 * M_PI * unit(random), r = radius * std::sqrt(unit(random));
  return { p.x + r * std::cos(a), p.y + r * std::sin(a) };
}

std::mt19937 Random(std::size_t photo, std::size_t edge, int measure)
{
  return std::mt19937(std::uint32_t(1000003u * photo + 1009u * edge + 17u * measure + 1u));
}

double Percentile(std::vector<double> v, double q)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * (v.size() - 1) + 0.5))];
}

double Median(std::vector<double> v)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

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

std::vector<Figures> PerPhoto;

// Why a free end of a first-click trace stopped (see the header comment).
std::string FreeEndReason(
  const monocle::EdgeTracer& tracer, const Photo& ph, const monocle::TracedEdge& edge, bool back)
{
  const monocle::EdgePoint& end = back ? edge.Points.back() : edge.Points.front();
  const double sign = back ? 1 : -1;
  std::vector<std::pair<int, int>> chain;
  for (const monocle::EdgePoint& p : edge.Points)
    chain.emplace_back(p.X, p.Y);
  std::sort(chain.begin(), chain.end());
  for (int k = 0; k < 8; ++k)
  {
    const int x = end.X + DX[k], y = end.Y + DY[k];
    if (x < 0 || y < 0 || x >= ph.W || y >= ph.H ||
      std::binary_search(chain.begin(), chain.end(), std::make_pair(x, y)))
      continue;
    if (tracer.IsCrest(x, y))
      return "free end: corner/branch refused";
  }
  const int ax = int(std::lround(end.X + sign * end.TangentX));
  const int ay = int(std::lround(end.Y + sign * end.TangentY));
  if (ax < 0 || ay < 0 || ax >= ph.W || ay >= ph.H)
    return "free end: photo border";
  if (ph.CS[std::size_t(ay) * ph.W + ax] < tracer.GetParameters().MinimumSaliency)
    return "free end: saliency fades";
  return "free end: crest break";
}

void FirstClickStops(const monocle::EdgeTracer& tracer, const Photo& ph, const HumanEdge& human,
  const monocle::TraceResult& r, std::map<std::string, int>& stops)
{
  const monocle::SeedResult& seed = r.Seeds.front();
  if (seed.Status != monocle::SeedStatus::Traced)
  {
    stops[seed.Status == monocle::SeedStatus::NoEdgeNearby ? "click refused: no edge nearby"
        : seed.Status == monocle::SeedStatus::TooShort     ? "click refused: too short"
                                                           : "click refused: outside"]++;
    return;
  }
  const monocle::TracedEdge& edge = r.Edges[seed.Edge];
  if (edge.Closed)
  {
    stops["closed edge"]++;
    return;
  }
  for (bool back : { false, true })
  {
    const monocle::EdgePoint& end = back ? edge.Points.back() : edge.Points.front();
    // inside the human edge: within the tolerance of it, away from its ends
    double best = 1e9;
    std::size_t at = 0;
    for (std::size_t i = 0; i < human.Pixels.size(); ++i)
    {
      const double d = std::hypot(human.Pixels[i].x - end.SubX, human.Pixels[i].y - end.SubY);
      if (d < best)
      {
        best = d;
        at = i;
      }
    }
    const bool inside = best <= Tolerance &&
      (human.Closed || (at > std::size_t(Tolerance) && at + Tolerance < human.Pixels.size() - 1));
    if (!inside)
    {
      // where the chain, walked from the click towards this end, leaves the human edge: past
      // its end (the whole side traced) or midway (it turned onto another crest)
      std::size_t seedAt = 0;
      double seedBest = 1e9;
      for (std::size_t k = 0; k < edge.Points.size(); ++k)
      {
        const double d = std::hypot(edge.Points[k].X - seed.CrestX, edge.Points[k].Y - seed.CrestY);
        if (d < seedBest)
        {
          seedBest = d;
          seedAt = k;
        }
      }
      long last = -1; // the human edge's pixel nearest the last chain point still on it
      for (long k = long(seedAt); k >= 0 && k < long(edge.Points.size()); k += back ? 1 : -1)
      {
        double d = 1e9;
        long near = -1;
        for (std::size_t i = 0; i < human.Pixels.size(); ++i)
        {
          const double di = std::hypot(
            human.Pixels[i].x - edge.Points[k].SubX, human.Pixels[i].y - edge.Points[k].SubY);
          if (di < d)
          {
            d = di;
            near = long(i);
          }
        }
        if (d > Tolerance)
          break;
        last = near;
      }
      const long n = long(human.Pixels.size());
      const bool pastEnd = !human.Closed && last >= 0 &&
        (last <= long(2 * Tolerance) || last >= n - 1 - long(2 * Tolerance));
      stops[pastEnd ? "end past the human edge's end" : "end off: left the human edge midway"]++;
      continue;
    }
    const int junction = back ? edge.EndJunction : edge.StartJunction;
    stops[junction >= 0 ? "inside: junction"
                        : "inside, " + FreeEndReason(tracer, ph, edge, back)]++;
  }
}

Figures RunPerson(std::size_t index)
{
  const Photo& ph = Photos[index];
  const monocle::EdgeTracer tracer(ph.View, TracerParameters());
  Figures f;
  f.Person = true;
  f.Edges = ph.Edges.size();
  cv::Mat mask(ph.H, ph.W, CV_8U);
  cv::Mat overlay;
  if (!OverlayDir.empty())
    overlay = ph.Bgr * 0.4;
  for (std::size_t i = 0; i < ph.Edges.size(); ++i)
  {
    const HumanEdge& e = ph.Edges[i];
    if (!overlay.empty())
      for (const cv::Point& p : e.Pixels)
        overlay.at<cv::Vec3b>(p) = { 0, 200, 0 };
    std::mt19937 random = Random(index, i, 0);
    std::vector<double> xy;
    cv::Point target = e.Pixels[e.Pixels.size() / 2];
    std::vector<cv::Point2d> traced;
    int clicks = 0;
    bool done = false;
    while (!done && clicks < MaximumClicks)
    {
      const cv::Point2d c = Near(target, ClickRadius, random);
      xy.push_back(c.x);
      xy.push_back(c.y);
      ++clicks;
      const auto t0 = Clock::now();
      const monocle::TraceResult r = TraceCurve(tracer, xy);
      f.Ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      if (clicks == 1)
      {
        FirstClickStops(tracer, ph, e, r, f.Stops);
        if (!overlay.empty())
        {
          for (const cv::Point2d& p : Points(r))
            overlay.at<cv::Vec3b>(std::clamp(int(std::lround(p.y)), 0, ph.H - 1),
              std::clamp(int(std::lround(p.x)), 0, ph.W - 1)) = { 0, 0, 255 };
          cv::circle(
            overlay, { int(std::lround(c.x)), int(std::lround(c.y)) }, 3, cv::Scalar(255, 255, 0));
        }
      }
      traced = Points(r);
      Stamp(mask, traced, Tolerance);
      const double covered = Covered(e, mask);
      if (clicks == 1)
        f.FirstCoverage.push_back(covered);
      if (PerEdge)
      {
        std::printf("%s edge %zu (%zu px%s) click %d at (%.1f, %.1f): covered %.0f %%, %zu points",
          ph.Name.c_str(), i, e.Pixels.size(), e.Closed ? ", closed" : "", clicks, c.x, c.y,
          100 * covered, traced.size());
        for (const monocle::SeedResult& s : r.Seeds)
          if (s.Status != monocle::SeedStatus::Traced)
            std::printf("; a click refused: %s", s.Reason.c_str());
        // where the last click went: its crest pixel, and how far the output passes from it
        const monocle::SeedResult& last = r.Seeds.back();
        double nearest = 1e9;
        for (const cv::Point2d& p : traced)
          nearest = std::min(nearest, std::hypot(p.x - c.x, p.y - c.y));
        std::printf("; crest (%d, %d), %.1f px off, output %.1f px off", last.CrestX, last.CrestY,
          std::hypot(last.CrestX - c.x, last.CrestY - c.y), nearest);
        std::printf("\n");
      }
      done = covered >= TracedShare;
      if (!done)
        target = LongestUntracedMiddle(e, mask);
    }
    f.Clicks.push_back(done ? clicks : MaximumClicks + 1);
    if (!overlay.empty())
      cv::putText(overlay, std::to_string(int(f.Clicks.back())), e.Pixels[e.Pixels.size() / 2],
        cv::FONT_HERSHEY_PLAIN, 0.8, cv::Scalar(255, 255, 255));
    f.Points += traced.size();
    for (const cv::Point2d& p : traced)
      f.OnBoundary += NearBoundary(ph.AnyBoundary, p.x, p.y, BoundaryRadius);
  }
  if (!overlay.empty())
    cv::imwrite(OverlayDir + "/" + ph.Name + "_first_click.png", overlay);
  return f;
}

Figures RunScissors(std::size_t index)
{
  const Photo& ph = Photos[index];
  Figures f;
  f.Scissors = true;
  f.Edges = ph.Edges.size();
  cv::segmentation::IntelligentScissorsMB tool;
  tool.setEdgeFeatureCannyParameters(32, 100);
  tool.setGradientMagnitudeMaxLimit(200);
  tool.applyImage(ph.Bgr); // once, like the saliency
  cv::Mat mask(ph.H, ph.W, CV_8U);
  for (const HumanEdge& e : ph.Edges)
  {
    std::vector<std::pair<cv::Point, cv::Point>> paths;
    if (e.Closed)
      paths = { { e.Pixels.front(), e.Pixels[e.Pixels.size() / 2] },
        { e.Pixels[e.Pixels.size() / 2], e.Pixels.front() } };
    else
      paths = { { e.Pixels.front(), e.Pixels.back() } };
    std::vector<cv::Point2d> traced;
    for (const auto& ends : paths)
    {
      std::vector<cv::Point> contour;
      const auto t0 = Clock::now();
      tool.buildMap(ends.first);
      tool.getContour(ends.second, contour);
      f.ScissorsMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      for (const cv::Point& p : contour)
        traced.emplace_back(p.x, p.y);
    }
    Stamp(mask, traced, Tolerance);
    f.ScissorsTraced += Covered(e, mask) >= TracedShare;
    f.ScissorsPoints += traced.size();
    for (const cv::Point2d& p : traced)
      f.ScissorsOnBoundary += NearBoundary(ph.AnyBoundary, p.x, p.y, BoundaryRadius);
  }
  return f;
}

Figures RunReproducibility(std::size_t index)
{
  const Photo& ph = Photos[index];
  const monocle::EdgeTracer tracer(ph.View, TracerParameters());
  Figures f;
  f.Reproducibility = true;
  f.Edges = ph.Edges.size();
  for (std::size_t i = 0; i < ph.Edges.size(); ++i)
  {
    const HumanEdge& e = ph.Edges[i];
    std::mt19937 random = Random(index, i, 1);
    std::uniform_int_distribution<std::size_t> along(e.Pixels.size() / 4, 3 * e.Pixels.size() / 4);
    std::vector<std::vector<std::pair<double, double>>> results;
    std::vector<std::set<std::pair<int, int>>> pixels; // each click's chain pixels
    std::vector<std::pair<int, int>> crests;           // each click's crest pixel
    for (int k = 0; k < ReproducibilityClicks; ++k)
    {
      const cv::Point2d c = Near(e.Pixels[along(random)], ReproducibilityRadius, random);
      const monocle::TraceResult r = TraceCurve(tracer, { c.x, c.y });
      std::vector<std::pair<double, double>> set;
      for (const cv::Point2d& p : Points(r))
        set.emplace_back(p.x, p.y);
      std::sort(set.begin(), set.end());
      f.ReproducibilityRefused += set.empty();
      ++f.ReproducibilityClicksGiven;
      std::set<std::pair<int, int>> on;
      for (const monocle::TracedEdge& t : r.Edges)
        for (const monocle::EdgePoint& p : t.Points)
          on.emplace(p.X, p.Y);
      pixels.push_back(std::move(on));
      crests.emplace_back(r.Seeds[0].CrestX, r.Seeds[0].CrestY);
      results.push_back(std::move(set));
    }
    for (std::size_t a = 0; a < results.size(); ++a)
      for (std::size_t b = 0; b < results.size(); ++b)
        if (a != b && results[a] != results[b] && !results[a].empty() && !results[b].empty())
          (pixels[a].count(crests[b]) ? f.DifferOnChain : f.DifferOffChain) += 1;
    std::sort(results.begin(), results.end());
    const std::size_t distinct = std::unique(results.begin(), results.end()) - results.begin();
    f.Distinct.push_back(double(distinct));
    const bool same = distinct == 1;
    f.Reproducible += same;
  }
  return f;
}

void Run(Figures (*measure)(std::size_t))
{
  PerPhoto.resize(Photos.size());
  for (std::size_t i = 0; i < Photos.size(); ++i)
    PerPhoto[i].Add(measure(i));
}

Figures Overall()
{
  Figures all;
  for (const Figures& f : PerPhoto)
    all.Add(f);
  all.Edges = 0;
  for (const Photo& ph : Photos)
    all.Edges += ph.Edges.size();
  return all;
}

std::string Percent(double share)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(0) << 100 * share << " %";
  return s.str();
}

void PrintTable()
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "\nWhole human edges (BSDS500 protocol; '-' = not run)\n";
  out << std::left << std::setw(18) << "photo" << std::right << std::setw(6) << "edges"
      << std::setw(8) << "median" << std::setw(8) << "1 click" << std::setw(7) << "<= 2"
      << std::setw(7) << "> 6" << std::setw(10) << "on bound" << std::setw(9) << "ms/click"
      << std::setw(8) << "p95" << std::setw(9) << "IS 2clk" << std::setw(10) << "IS bound"
      << std::setw(9) << "IS ms" << std::setw(8) << "repro"
      << "\n";
  const auto row = [&out](const std::string& name, const Figures& f)
  {
    out << std::left << std::setw(18) << name << std::right << std::setw(6) << f.Edges;
    if (f.Person)
      out << std::setw(8) << f.MedianClicks() << std::setw(8) << Percent(f.OneClick())
          << std::setw(7) << Percent(f.WithinTwo()) << std::setw(7) << Percent(f.OverSix())
          << std::setw(10) << Percent(f.OnBoundaryShare()) << std::setprecision(2) << std::setw(9)
          << Median(f.Ms) << std::setw(8) << Percentile(f.Ms, 0.95) << std::setprecision(1);
    else
      out << std::setw(8) << "-" << std::setw(8) << "-" << std::setw(7) << "-" << std::setw(7)
          << "-" << std::setw(10) << "-" << std::setw(9) << "-" << std::setw(8) << "-";
    if (f.Scissors)
      out << std::setw(9) << Percent(f.ScissorsShare()) << std::setw(10)
          << Percent(f.ScissorsOnBoundaryShare()) << std::setw(9) << Median(f.ScissorsMs);
    else
      out << std::setw(9) << "-" << std::setw(10) << "-" << std::setw(9) << "-";
    if (f.Reproducibility)
      out << std::setw(8) << Percent(f.ReproducibleShare());
    else
      out << std::setw(8) << "-";
    out << "\n";
  };
  for (std::size_t i = 0; i < PerPhoto.size(); ++i)
  {
    Figures f = PerPhoto[i];
    f.Edges = Photos[i].Edges.size();
    row(Photos[i].Name, f);
  }
  const Figures all = Overall();
  row("all", all);
  std::vector<double> lengths;
  int closed = 0;
  for (const Photo& ph : Photos)
    for (const HumanEdge& e : ph.Edges)
    {
      lengths.push_back(double(e.Pixels.size()));
      closed += e.Closed;
    }
  out << "human edges: " << lengths.size() << " (" << closed << " closed), length median "
      << Median(lengths) << " px, range " << Percentile(lengths, 0) << "-" << Percentile(lengths, 1)
      << " px\n";
  out << "columns: clicks per edge (median, '> 6' counted as 7; share traced with 1 click, with "
         "<= 2, not traced after 6), traced points within 2 px of any annotator's boundary "
         "(segment files), ms per click (median, p95), IntelligentScissorsMB from the edge's two "
         "ends (share traced, its points on a boundary, ms per path), share of edges whose 20 "
         "single clicks gave one identical result\n";
  if (all.Person)
    out << "share of an edge traced by the first click: median "
        << Percent(Median(all.FirstCoverage)) << ", p25 "
        << Percent(Percentile(all.FirstCoverage, 0.25)) << ", p75 "
        << Percent(Percentile(all.FirstCoverage, 0.75)) << "\n";
  if (all.Reproducibility)
    out << "reproducibility: distinct results of 20 clicks per edge: median "
        << Median(all.Distinct) << ", max " << Percentile(all.Distinct, 1.0) << "; refused clicks "
        << Percent(all.ReproducibilityClicksGiven
               ? double(all.ReproducibilityRefused) / all.ReproducibilityClicksGiven
               : 0)
        << "; of the ordered pairs of differing results, the second click's crest on the first's "
           "chain: "
        << all.DifferOnChain << ", off it: " << all.DifferOffChain << "\n";
  if (!all.Stops.empty())
  {
    out << "first-click stops (per edge end, or per refused click):\n";
    for (const auto& s : all.Stops)
      out << "  " << std::left << std::setw(48) << s.first << std::right << s.second << "\n";
  }
  std::cout << out.str() << std::flush;
}

void BM_WholeEdges(benchmark::State& state)
{
  for (auto _ : state)
    Run(RunPerson);
  const Figures all = Overall();
  state.counters["edges"] = double(all.Edges);
  state.counters["median_clicks"] = all.MedianClicks();
  state.counters["one_click"] = all.OneClick();
  state.counters["within_two"] = all.WithinTwo();
  state.counters["over_six"] = all.OverSix();
  state.counters["on_boundary"] = all.OnBoundaryShare();
  state.counters["median_ms"] = Median(all.Ms);
  state.counters["p95_ms"] = Percentile(all.Ms, 0.95);
  state.counters["first_click_coverage"] = Median(all.FirstCoverage);
}

void BM_IntelligentScissors(benchmark::State& state)
{
  for (auto _ : state)
    Run(RunScissors);
  const Figures all = Overall();
  state.counters["traced"] = all.ScissorsShare();
  state.counters["on_boundary"] = all.ScissorsOnBoundaryShare();
  state.counters["median_ms"] = Median(all.ScissorsMs);
  state.counters["p95_ms"] = Percentile(all.ScissorsMs, 0.95);
}

void BM_Reproducibility(benchmark::State& state)
{
  for (auto _ : state)
    Run(RunReproducibility);
  const Figures all = Overall();
  state.counters["reproducible"] = all.ReproducibleShare();
  state.counters["median_distinct"] = Median(all.Distinct);
}

bool Option(const std::string& arg, const std::string& name, std::string* value)
{
  if (arg.rfind(name + "=", 0) != 0)
    return false;
  *value = arg.substr(name.size() + 1);
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  bool check = false;
  std::string photos, annotations, value;
  int maxPhotos = 0;
  std::map<std::string, double> goals;
  std::vector<char*> rest{ argv[0] };
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--check")
      check = true;
    else if (arg == "--paper")
    {
      const monocle::SaliencyParameters s = monocle::PaperSaliencyParameters();
      LowThreshold = s.LowThreshold;
      HighThreshold = s.HighThreshold;
      DerivativeScale = s.DerivativeScale;
      TokenTangentWeight = s.TokenTangentWeight;
      BridgeLength = monocle::PaperEdgeTracerParameters().BridgeLength;
      FollowCorners = monocle::PaperEdgeTracerParameters().FollowCorners;
    }
    else if (Option(arg, "--photos", &photos) || Option(arg, "--annotations", &annotations))
      continue;
    else if (Option(arg, "--overlays", &OverlayDir))
      continue;
    else if (Option(arg, "--max-photos", &value))
      maxPhotos = std::atoi(value.c_str());
    else if (Option(arg, "--bridge-length", &value))
      BridgeLength = std::atof(value.c_str());
    else if (Option(arg, "--minimum-edge-length", &value))
      MinimumEdgeLength = std::atoi(value.c_str());
    else if (arg == "--per-edge")
      PerEdge = true;
    else if (arg == "--follow-corners")
      FollowCorners = true;
    else if (arg == "--no-follow-corners")
      FollowCorners = false;
    else if (Option(arg, "--token-tangent-weight", &value))
      TokenTangentWeight = std::atof(value.c_str());
    else if (Option(arg, "--scale", &value))
      Scale = std::atof(value.c_str());
    else if (Option(arg, "--low-threshold", &value))
      LowThreshold = std::atof(value.c_str());
    else if (Option(arg, "--high-threshold", &value))
      HighThreshold = std::atof(value.c_str());
    else if (Option(arg, "--minimum-saliency", &value))
      MinimumSaliency = std::atof(value.c_str());
    else if (Option(arg, "--junction-minimum-lambda2", &value))
      JunctionMinimumLambda2 = std::atof(value.c_str());
    else if (Option(arg, "--bridge-angle", &value))
      BridgeAngle = std::atof(value.c_str());
    else if (Option(arg, "--maximum-turn", &value))
      MaximumTurn = std::atof(value.c_str());
    else if (Option(arg, "--junction-threshold", &value))
      JunctionThreshold = std::atof(value.c_str());
    else if (Option(arg, "--derivative-scale", &value))
      DerivativeScale = std::atof(value.c_str());
    else if (Option(arg, "--max-median-clicks", &value) ||
      Option(arg, "--min-within-two", &value) || Option(arg, "--min-on-boundary", &value) ||
      Option(arg, "--min-reproducible", &value))
      goals[arg.substr(0, arg.find('='))] = std::atof(value.c_str());
    else
      rest.push_back(argv[i]);
  }
  if (!Load(photos, annotations, maxPhotos))
    return 77;
  if (check)
  {
    Run(RunPerson);
    Run(RunScissors);
    Run(RunReproducibility);
    PrintTable();
    const Figures all = Overall();
    std::vector<std::string> missed;
    const auto goal = [&](const char* name, double measured, bool atMost)
    {
      const auto g = goals.find(name);
      if (g == goals.end() || (atMost ? measured <= g->second : measured >= g->second))
        return;
      std::ostringstream s;
      s << name << "=" << g->second << " missed: measured " << measured;
      missed.push_back(s.str());
    };
    goal("--max-median-clicks", all.MedianClicks(), true);
    goal("--min-within-two", all.WithinTwo(), false);
    goal("--min-on-boundary", all.OnBoundaryShare(), false);
    goal("--min-reproducible", all.ReproducibleShare(), false);
    for (const std::string& m : missed)
      std::cerr << "goal " << m << "\n";
    if (all.Edges == 0)
    {
      std::cerr << "no human edge in the photos\n";
      return 1;
    }
    return missed.empty() ? 0 : 1;
  }
  benchmark::RegisterBenchmark("BM_WholeEdges", BM_WholeEdges)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_IntelligentScissors", BM_IntelligentScissors)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_Reproducibility", BM_Reproducibility)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data()))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  PrintTable();
  return 0;
}
