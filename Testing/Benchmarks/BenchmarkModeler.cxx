// SPDX-License-Identifier: BSD-3-Clause
// The main job's speed: the whole headless run of monocle-modeler (process start, scene, §2.1
// saliency, tracing, NURBS fit, §4.1 cylinders, glTF export) on a 1 MP photo with 10 curves —
// three cups drawn as generalized cylinders (9 curves) and one click traced on the saucer — goal
// ≤ 0.5 s wall. Per-stage times are parsed from --verbose and reported as counters, and the run
// is compared with one 1024² complex cv::dft measured in the same process.
//
//   MonocleBenchmarkModeler MONOCLE_MODELER [benchmark options]
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
std::string Modeler;
std::string Scene;
std::string Directory;

// a 1224 × 816 photo (0.999 MP) and its scene
void MakeScene()
{
  char pattern[] = "/tmp/monocle-bench-XXXXXX";
  Directory = ::mkdtemp(pattern);
  cv::Mat photo = cv::imread(MONOCLE_DATA_DIR "/coffee.png", cv::IMREAD_COLOR);
  cv::resize(photo, photo, cv::Size(1224, 816), 0, 0, cv::INTER_CUBIC);
  cv::imwrite(Directory + "/photo.png", photo);
  std::ostringstream s;
  s.precision(10);
  s << R"({"format": "monocle-scene", "version": 1,
  "photo": {"path": "photo.png", "width": 1224, "height": 816},
  "fitting": {"tolerance": 0.3}, "cylinders": {"ringResolution": 48, "capping": true},
  "curves": [)";
  const double parts[3][3] = { { 2.04, 0, 0 }, { 1.0, 700, 420 }, { 0.8, 100, 450 } };
  int id = 0;
  const auto point = [&](int part, double x, double y)
  {
    s << "[" << parts[part][0] * x + parts[part][1] << ", " << parts[part][0] * y + parts[part][2]
      << "]";
  };
  for (int part = 0; part < 3; ++part)
  {
    const double limbs[2][4] = { { 176, 109, 201, 259 }, { 407, 109, 383, 254 } };
    for (const auto& limb : limbs)
    {
      s << (id ? ",\n" : "\n") << R"({"id": )" << id << R"(, "label": "limb", "part": )" << part
        << R"(, "points": [)";
      ++id;
      for (int i = 0; i <= 20; ++i)
      {
        s << (i ? ", " : "");
        point(part, limb[0] + (limb[2] - limb[0]) * i / 20, limb[1] + (limb[3] - limb[1]) * i / 20);
      }
      s << "]}";
    }
    s << ",\n"
      << R"({"id": )" << id << R"(, "label": "cross-section", "closed": true, "part": )" << part
      << R"(, "points": [)";
    ++id;
    for (int k = 0; k < 90; ++k)
    {
      s << (k ? ", " : "");
      point(
        part, 291.5 + 115.5 * std::cos(2 * M_PI * k / 90), 104 + 90 * std::sin(2 * M_PI * k / 90));
    }
    s << "]}";
  }
  s << ",\n"
    << R"({"id": 9, "label": "unlabelled", "seed": [612, 781]}]})"
    << "\n";
  std::ofstream(Directory + "/scene.monocle.json") << s.str();
  Scene = Directory + "/scene.monocle.json";
}

// runs the modeler; returns its stderr (the --verbose stage lines)
std::string RunModeler()
{
  const std::string out = Directory + "/model.gltf";
  const std::string command =
    "'" + Modeler + "' '" + Scene + "' --export '" + out + "' --verbose --threads 2 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  std::string text;
  char buffer[4096];
  std::size_t n;
  while (pipe && (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
  {
    text.append(buffer, n);
  }
  const int status = pipe ? ::pclose(pipe) : -1;
  if (status != 0)
  {
    std::cerr << "monocle-modeler failed:\n" << text << "\n";
    std::exit(EXIT_FAILURE);
  }
  return text;
}

std::map<std::string, double> Stages(const std::string& verbose)
{
  std::map<std::string, double> ms;
  std::istringstream in(verbose);
  std::string line;
  while (std::getline(in, line))
  {
    const auto unit = line.rfind(" ms");
    if (line.rfind("  ", 0) != 0 || unit == std::string::npos)
    {
      continue;
    }
    const auto number = line.find_last_of(' ', unit - 1);
    std::string name = line.substr(2, number - 2);
    while (!name.empty() && name.back() == ' ')
    {
      name.pop_back();
    }
    for (char& c : name)
    {
      c = (c == ' ' || c == '.') ? '_' : c;
    }
    ms[name + "_ms"] = std::atof(line.substr(number + 1, unit - number - 1).c_str());
  }
  return ms;
}

void BM_ReferenceDFT(benchmark::State& state)
{
  cv::Mat a(1024, 1024, CV_32FC2), b;
  cv::randu(a, -1.0f, 1.0f);
  for (auto _ : state)
  {
    cv::dft(a, b);
    benchmark::DoNotOptimize(b.data);
  }
}
BENCHMARK(BM_ReferenceDFT)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_HeadlessRun(benchmark::State& state)
{
  std::map<std::string, double> sum;
  for (auto _ : state)
  {
    for (const auto& stage : Stages(RunModeler()))
    {
      sum[stage.first] += stage.second;
    }
  }
  for (const auto& stage : sum)
  {
    state.counters[stage.first] = stage.second / double(state.iterations());
  }
}
BENCHMARK(BM_HeadlessRun)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
} // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: MonocleBenchmarkModeler MONOCLE_MODELER [benchmark options]\n";
    return EXIT_FAILURE;
  }
  Modeler = argv[1];
  MakeScene();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
