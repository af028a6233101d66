# Monocle::Core — the VTK-free algorithm library (C++17, OpenCV, Eigen). Built as a static,
# position-independent library and linked privately into the VTK module, so that each of the two
# builds (system VTK, ParaView's VTK) carries its own copy and nothing in Core sees VTK.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED)
find_package(CGAL 5 REQUIRED)

set(monocle_core_sources
  EdgeTracer.cxx
  EdgeTracerGrowth.cxx
  EdgeTracerJunctions.cxx
  EdgeTracerLiveWire.cxx
  EdgeTracerTrace.cxx
  FileIO.cxx
  GeneralizedCylinder.cxx
  Camera.cxx
  Perspective.cxx
  PerspectiveSymmetry.cxx
  Gltf.cxx
  LargeBuffer.cxx
  NurbsCurve.cxx
  NurbsFit.cxx
  NurbsIO.cxx
  NurbsKnots.cxx
  NurbsSolve.cxx
  NurbsTwoSided.cxx
  Parameters.cxx
  Saliency.cxx
  SaliencyEigen.cxx
  SaliencyTangents.cxx
  SaliencyTokens.cxx
  SaliencyVoteDirect.cxx
  SaliencyVoteFourier.cxx
  Scene.cxx
  SceneEditor.cxx
  SmoothLocalSymmetry.cxx
  SymmetricClosing.cxx
  SymmetricCorners.cxx
  SymmetricMeshing.cxx
  SymmetricPairs.cxx
  SymmetricSurfaceFit.cxx
  SymmetricSurfaces.cxx
  WorkQueue.cxx)
set(monocle_core_headers
  EdgeTracer.h
  FileIO.h
  GeneralizedCylinder.h
  Camera.h
  Perspective.h
  PerspectiveSymmetry.h
  Gltf.h
  Labels.h
  LargeBuffer.h
  NurbsCurve.h
  NurbsIO.h
  Parameters.h
  Roots.h
  Saliency.h
  Scene.h
  SceneEditor.h
  SmoothLocalSymmetry.h
  SymmetricSurfaces.h
  WorkQueue.h)

add_library(MonocleCore STATIC ${monocle_core_sources})
add_library(Monocle::Core ALIAS MonocleCore)
set_target_properties(MonocleCore PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME Core)
target_compile_features(MonocleCore PUBLIC cxx_std_17)
target_include_directories(MonocleCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/monocle/core>")
# Only the OpenCV components used: opencv_viz would drag the system VTK into the plug-in.
target_link_libraries(MonocleCore PUBLIC opencv_core opencv_imgproc Threads::Threads)
# Eigen and nlohmann-json are header-only and used inside Core's .cxx files only.
target_link_libraries(MonocleCore PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:CGAL::CGAL>)
monocle_set_warnings(MonocleCore)
# pocketfft (BSD-3-Clause), header-only: the saliency's FFTs, 2.5 × faster than cv::dft here.
# Debian ships it inside python3-pythran (Utilities/setup-debian.sh installs that); upstream's
# pocketfft_hdronly.hpp (github.com/mreineck/pocketfft, branch cpp) works too: point
# MONOCLE_POCKETFFT_HEADER at either file.
find_file(MONOCLE_POCKETFFT_HEADER
  NAMES pocketfft_hdronly.hpp pythran/pythonic/numpy/fft/pocketfft.hpp
  PATHS /usr/lib/python3/dist-packages
  DOC "pocketfft's header: pocketfft_hdronly.hpp, or pythran/pythonic/numpy/fft/pocketfft.hpp (Debian: python3-pythran)")
if (NOT MONOCLE_POCKETFFT_HEADER)
  message(FATAL_ERROR "Monocle needs pocketfft's header: on Debian, apt-get install python3-pythran "
    "(or run Utilities/setup-debian.sh); elsewhere set MONOCLE_POCKETFFT_HEADER to pocketfft_hdronly.hpp.")
endif ()
# Only that header, under its upstream name and as a system header (its warnings are not ours).
# The copy rounds the size its aligned_alloc asks for up to a multiple of the alignment, as C11
# requires (glibc tolerates the odd sizes; AddressSanitizer rightly refuses them).
file(READ "${MONOCLE_POCKETFFT_HEADER}" monocle_pocketfft)
string(REGEX REPLACE "aligned_alloc\\(64, *num *\\* *sizeof\\(T\\)\\)"
  "aligned_alloc(64, (num * sizeof(T) + 63) \& ~size_t(63))" monocle_pocketfft "${monocle_pocketfft}")
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/pocketfft/pocketfft_hdronly.hpp"
  CONTENT "${monocle_pocketfft}" @ONLY)
target_include_directories(MonocleCore SYSTEM PRIVATE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/pocketfft>")

install(TARGETS MonocleCore EXPORT MonocleCoreTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development)
install(FILES ${monocle_core_headers}
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/monocle/core" COMPONENT development)
