# Google Benchmark executables: each stage beside the reference it is compared with, measured in
# the same process. Figures and commands: RESULTS.md.
find_package(benchmark REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_executable(MonocleBenchmarkSaliency BenchmarkSaliency.cxx AllocationCounter.cxx)
target_link_libraries(MonocleBenchmarkSaliency PRIVATE
  Monocle::Core Monocle::Filters VTK::CommonCore VTK::CommonDataModel opencv_imgcodecs
  benchmark::benchmark)
target_compile_definitions(MonocleBenchmarkSaliency PRIVATE
  "MONOCLE_DATA_DIR=\"${MONOCLE_DATA_DIR}\"")
vtk_module_autoinit(TARGETS MonocleBenchmarkSaliency MODULES Monocle::Filters)
monocle_set_warnings(MonocleBenchmarkSaliency)

# A smoke run in the test suite: the benchmarks build and run (figures are not asserted here).
add_test(NAME Benchmarks.Saliency.Smoke
  COMMAND MonocleBenchmarkSaliency "--benchmark_filter=BM_(ReferenceDFT/1|CoreSaliency/sigma:5/threads:2/method:0)$"
          --benchmark_min_time=0.01)
set_tests_properties(Benchmarks.Saliency.Smoke PROPERTIES LABELS "benchmark" TIMEOUT 300)

add_executable(MonocleBenchmarkEdgeTracer BenchmarkEdgeTracer.cxx)
target_link_libraries(MonocleBenchmarkEdgeTracer PRIVATE
  Monocle::Core VTK::CommonCore VTK::CommonDataModel VTK::FiltersModeling opencv_imgcodecs
  benchmark::benchmark)
target_compile_definitions(MonocleBenchmarkEdgeTracer PRIVATE
  "MONOCLE_DATA_DIR=\"${MONOCLE_DATA_DIR}\"")
monocle_set_warnings(MonocleBenchmarkEdgeTracer)
add_test(NAME Benchmarks.EdgeTracer.Smoke
  COMMAND MonocleBenchmarkEdgeTracer "--benchmark_filter=BM_Monocle")
set_tests_properties(Benchmarks.EdgeTracer.Smoke PROPERTIES LABELS "benchmark" TIMEOUT 600)

# §3 beside OpenCASCADE's Geom2dAPI_PointsToBSpline: an optional dependency of this benchmark
# only (Debian: libocct-modeling-algorithms-dev, libocct-foundation-dev,
# libocct-modeling-data-dev; LGPL 2.1 with an exception, linked dynamically). Without it the
# benchmark builds, says so, and its Check test skips.
find_package(OpenCASCADE QUIET COMPONENTS FoundationClasses ModelingData ModelingAlgorithms)
add_executable(MonocleBenchmarkNurbsFit BenchmarkNurbsFit.cxx)
target_link_libraries(MonocleBenchmarkNurbsFit PRIVATE Monocle::Core opencv_imgcodecs
  benchmark::benchmark)
target_compile_definitions(MonocleBenchmarkNurbsFit PRIVATE
  "MONOCLE_TEST_PHOTOS_DIR=\"${MONOCLE_TEST_PHOTOS_DIR}\""
  "MONOCLE_SHARED_DATA_DIR=\"${MONOCLE_SHARED_DATA_DIR}\"")
if(OpenCASCADE_FOUND)
  message(STATUS "MonocleBenchmarkNurbsFit: beside OpenCASCADE ${OpenCASCADE_VERSION}")
  target_include_directories(MonocleBenchmarkNurbsFit SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(MonocleBenchmarkNurbsFit PRIVATE TKGeomAlgo TKG2d TKGeomBase TKMath
    TKernel)
  target_compile_definitions(MonocleBenchmarkNurbsFit PRIVATE MONOCLE_HAVE_OPENCASCADE)
else()
  message(STATUS "MonocleBenchmarkNurbsFit: OpenCASCADE not found, built without its reference")
endif()
monocle_set_warnings(MonocleBenchmarkNurbsFit)
add_test(NAME Benchmarks.NurbsFit.Smoke
  COMMAND MonocleBenchmarkNurbsFit --no-compare --benchmark_min_time=0.01)
set_tests_properties(Benchmarks.NurbsFit.Smoke PROPERTIES LABELS "benchmark" TIMEOUT 300)
# The issue's goals, asserted: on the analytic chains and the traced photo edges, at 1 and
# 0.5 px, control points in all ≤ OpenCASCADE's and every curve within the tolerance both ways.
add_test(NAME Benchmarks.NurbsFit.Check COMMAND MonocleBenchmarkNurbsFit --check)
set_tests_properties(Benchmarks.NurbsFit.Check PROPERTIES LABELS "benchmark" TIMEOUT 900
  SKIP_RETURN_CODE 77)
# Issue 20's speed goal, ≤ 100 µs of thread CPU per 1000 points (the fastest of 5 fits per chain,
# cv::approxPolyDP beside it in the same run): `MonocleBenchmarkNurbsFit --check-speed`. Not a
# ctest test yet: the fit does not meet it (1.2–4.5 ms per 1000 points, RESULTS.md); register it
# (label benchmark) when it does. A disabled test would only show as a skip of every run.

add_executable(MonocleBenchmarkGeneralizedCylinder BenchmarkGeneralizedCylinder.cxx)
target_link_libraries(MonocleBenchmarkGeneralizedCylinder PRIVATE Monocle::Core
  Monocle::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  benchmark::benchmark)
vtk_module_autoinit(TARGETS MonocleBenchmarkGeneralizedCylinder MODULES Monocle::Filters)
monocle_set_warnings(MonocleBenchmarkGeneralizedCylinder)
add_test(NAME Benchmarks.GeneralizedCylinder.Smoke
  COMMAND MonocleBenchmarkGeneralizedCylinder --benchmark_min_time=0.01)
set_tests_properties(Benchmarks.GeneralizedCylinder.Smoke PROPERTIES LABELS "benchmark"
  TIMEOUT 300)

add_executable(MonocleBenchmarkModeler BenchmarkModeler.cxx)
target_link_libraries(MonocleBenchmarkModeler PRIVATE opencv_core opencv_imgproc opencv_imgcodecs
  benchmark::benchmark)
target_compile_definitions(MonocleBenchmarkModeler PRIVATE
  "MONOCLE_DATA_DIR=\"${MONOCLE_DATA_DIR}\"")
monocle_set_warnings(MonocleBenchmarkModeler)
add_dependencies(MonocleBenchmarkModeler monocle-modeler)
add_test(NAME Benchmarks.Modeler.Smoke
  COMMAND MonocleBenchmarkModeler "$<TARGET_FILE:monocle-modeler>" --benchmark_filter=BM_HeadlessRun)
set_tests_properties(Benchmarks.Modeler.Smoke PROPERTIES LABELS "benchmark" TIMEOUT 300)

add_executable(MonocleBenchmarkSymmetricSurfaces BenchmarkSymmetricSurfaces.cxx)
target_link_libraries(MonocleBenchmarkSymmetricSurfaces PRIVATE Monocle::Core opencv_core
  benchmark::benchmark)
monocle_set_warnings(MonocleBenchmarkSymmetricSurfaces)
add_test(NAME Benchmarks.SymmetricSurfaces.Smoke
  COMMAND MonocleBenchmarkSymmetricSurfaces --benchmark_min_time=0.01)
set_tests_properties(Benchmarks.SymmetricSurfaces.Smoke PROPERTIES LABELS "benchmark"
  TIMEOUT 300)

# One hover update of the trace widget on a 1 MP photo (goal ≤ 16 ms); needs an X server.
add_executable(MonocleBenchmarkHover BenchmarkHover.cxx)
target_link_libraries(MonocleBenchmarkHover PRIVATE Monocle::Filters Monocle::Widgets
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle benchmark::benchmark)
target_compile_definitions(MonocleBenchmarkHover PRIVATE "MONOCLE_DATA_DIR=\"${MONOCLE_DATA_DIR}\"")
vtk_module_autoinit(TARGETS MonocleBenchmarkHover MODULES Monocle::Filters Monocle::Widgets
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
monocle_set_warnings(MonocleBenchmarkHover)
add_test(NAME Benchmarks.Hover.Smoke COMMAND MonocleBenchmarkHover --benchmark_min_time=0.01)
set_tests_properties(Benchmarks.Hover.Smoke PROPERTIES LABELS "benchmark;rendering" TIMEOUT 300)

# The issue's whole-edge protocol on the BSDS500 photos of the shared data (skipped without them):
# clicks per human edge, traced points on human boundaries, reproducibility, beside
# IntelligentScissorsMB. The Goals test asserts the issue's goals (floors passed from here).
add_executable(MonocleBenchmarkWholeEdges BenchmarkWholeEdges.cxx BenchmarkWholeEdgesData.cxx
  BenchmarkWholeEdgesPerson.cxx)
target_link_libraries(MonocleBenchmarkWholeEdges PRIVATE Monocle::Core opencv_core opencv_imgproc
  opencv_imgcodecs benchmark::benchmark)
target_compile_definitions(MonocleBenchmarkWholeEdges PRIVATE
  "MONOCLE_SHARED_DATA_DIR=\"${MONOCLE_SHARED_DATA_DIR}\"")
monocle_set_warnings(MonocleBenchmarkWholeEdges)
add_test(NAME Benchmarks.WholeEdges.Smoke
  COMMAND MonocleBenchmarkWholeEdges --max-photos=1)
set_tests_properties(Benchmarks.WholeEdges.Smoke PROPERTIES LABELS "benchmark" TIMEOUT 300
  SKIP_RETURN_CODE 77)
# Floors: the figures quoted (docs/FILTERS.md, RESULTS.md), a regression guard, not the issue's
# goals (median <= 1.5 clicks, >= 80 % within two, >= 95 % on a boundary, >= 90 % reproducible),
# which are not met yet; the benchmark prints them beside the figures.
# The paper's §2.1–2.3 (Sobel tokens at 0.25/0.6, voted tangents, every junction and corner stops
# a curve) with the joins and waypoints of later clicks: 5.0 clicks, 9 % = 8 of 85 edges within
# two, 87.5 % on a boundary.
add_test(NAME Benchmarks.WholeEdges.Floors
  COMMAND MonocleBenchmarkWholeEdges --check --paper --max-median-clicks=5 --min-within-two=0.094
    --min-on-boundary=0.875)
# The defaults, the photo settings: Gaussian-derivative tokens (DerivativeScale 2, thresholds
# 0.15/0.4), the tokens' tangents (TokenTangentWeight 100), the tracer's crossing (BridgeLength 8)
# with its canonical start and joins from beyond an end: 3.0 clicks, 49.4 % = 42 of 85 edges
# within two, 83.7 % on a boundary, 8.2 % = 7 edges reproducible.
add_test(NAME Benchmarks.WholeEdges.PhotoFloors
  COMMAND MonocleBenchmarkWholeEdges --check
    --max-median-clicks=3 --min-within-two=0.494 --min-on-boundary=0.837 --min-reproducible=0.082)
# ... and round corners (FollowCorners: a region's whole outline between its real junctions):
# 2.0 clicks, 56.5 % = 48 edges, 82.6 %, 14.1 % = 12 edges.
add_test(NAME Benchmarks.WholeEdges.OutlineFloors
  COMMAND MonocleBenchmarkWholeEdges --check --follow-corners
    --max-median-clicks=2 --min-within-two=0.564 --min-on-boundary=0.826 --min-reproducible=0.141)
set_tests_properties(Benchmarks.WholeEdges.Floors Benchmarks.WholeEdges.PhotoFloors
  Benchmarks.WholeEdges.OutlineFloors PROPERTIES
  LABELS "benchmark" TIMEOUT 300 SKIP_RETURN_CODE 77)

# One hover update of the whole Modeler window, both views (issue 21: goal ≤ 16 ms); needs an X
# server.
add_executable(MonocleBenchmarkWindowHover BenchmarkWindowHover.cxx)
target_link_libraries(MonocleBenchmarkWindowHover PRIVATE MonocleModelerWindow
  VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle benchmark::benchmark)
target_compile_definitions(MonocleBenchmarkWindowHover PRIVATE
  "MONOCLE_DATA_DIR=\"${MONOCLE_DATA_DIR}\"")
vtk_module_autoinit(TARGETS MonocleBenchmarkWindowHover MODULES Monocle::Filters Monocle::Widgets
  VTK::IOImage VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
monocle_set_warnings(MonocleBenchmarkWindowHover)
add_test(NAME Benchmarks.WindowHover.Smoke
  COMMAND MonocleBenchmarkWindowHover --benchmark_min_time=0.01)
set_tests_properties(Benchmarks.WindowHover.Smoke PROPERTIES LABELS "benchmark;rendering"
  TIMEOUT 300)
