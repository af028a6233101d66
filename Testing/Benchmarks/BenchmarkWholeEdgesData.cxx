// SPDX-License-Identifier: BSD-3-Clause
// Whole human edges from coarse clicks (MonocleBenchmarkWholeEdges): the protocol's data — the
// photos and their saliency, the annotators' boundaries, the human edges — and the measures on
// them. The protocol: the header of BenchmarkWholeEdges.cxx.
#include "BenchmarkWholeEdges.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include <sys/stat.h>

namespace wholeedges
{
std::vector<Photo> Photos;
std::string OverlayDir;

bool On(const cv::Mat& m, int x, int y)
{
  return x >= 0 && y >= 0 && x < m.cols && y < m.rows && m.at<unsigned char>(y, x) != 0;
}

namespace
{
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
} // namespace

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
} // namespace wholeedges
