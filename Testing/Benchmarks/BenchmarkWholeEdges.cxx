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
//        runs the protocol once, prints the table, and exits 1 naming every goal missed
//        (--no-scissors: without IntelligentScissors, whose paths are most of the time).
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
#include "BenchmarkWholeEdges.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using namespace wholeedges;

std::vector<Figures> PerPhoto;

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

// The command line: the protocol's settings into the globals above, the goals of --check, the
// rest left for Google Benchmark.
struct Options
{
  bool Check = false, Scissors = true;
  std::string Photos, Annotations;
  int MaxPhotos = 0;
  std::map<std::string, double> Goals;
  std::vector<char*> Rest;
};

Options ReadOptions(int argc, char** argv)
{
  Options o;
  bool& check = o.Check;
  bool& scissors = o.Scissors;
  std::string& photos = o.Photos;
  std::string& annotations = o.Annotations;
  int& maxPhotos = o.MaxPhotos;
  std::map<std::string, double>& goals = o.Goals;
  std::vector<char*>& rest = o.Rest;
  std::string value;
  rest.push_back(argv[0]);
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--check")
      check = true;
    else if (arg == "--no-scissors")
      scissors = false;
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
  return o;
}

// --check: the protocol once, the table, and each goal given checked (exit 1 naming the missed).
int CheckGoals(bool scissors, const std::map<std::string, double>& goals)
{
  Run(RunPerson);
  if (scissors)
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

int main(int argc, char** argv)
{
  Options options = ReadOptions(argc, argv);
  std::vector<char*>& rest = options.Rest;
  if (!Load(options.Photos, options.Annotations, options.MaxPhotos))
    return 77;
  if (options.Check)
    return CheckGoals(options.Scissors, options.Goals);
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
