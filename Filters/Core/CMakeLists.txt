# Monocle::Core — the VTK-free algorithm library (C++17, OpenCV, Eigen). Built as a static,
# position-independent library and linked privately into the VTK module, so that each of the two
# builds (system VTK, ParaView's VTK) carries its own copy and nothing in Core sees VTK.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED)
find_package(CGAL 5 REQUIRED)

# One folder per paper section (Filters/<Section>/Core/, docs/ARCHITECTURE.md); this folder holds
# what every section shares (files, buffers, the work queue, roots, the parameter table, labels).
set(monocle_core_sections Saliency Tracing Nurbs Cylinders Symmetry Camera Scene Export)
set(monocle_core_sources
  FileIO.cxx
  LargeBuffer.cxx
  Parameters.cxx
  WorkQueue.cxx
  ../Saliency/Core/Saliency.cxx
  ../Saliency/Core/SaliencyEigen.cxx
  ../Saliency/Core/SaliencyTangents.cxx
  ../Saliency/Core/SaliencyTokens.cxx
  ../Saliency/Core/SaliencyVoteDirect.cxx
  ../Saliency/Core/SaliencyVoteFourier.cxx
  ../Tracing/Core/EdgeTracer.cxx
  ../Tracing/Core/EdgeTracerGrowth.cxx
  ../Tracing/Core/EdgeTracerJunctions.cxx
  ../Tracing/Core/EdgeTracerLiveWire.cxx
  ../Tracing/Core/EdgeTracerTrace.cxx
  ../Nurbs/Core/NurbsCurve.cxx
  ../Nurbs/Core/NurbsFit.cxx
  ../Nurbs/Core/NurbsIO.cxx
  ../Nurbs/Core/NurbsKnots.cxx
  ../Nurbs/Core/NurbsSolve.cxx
  ../Nurbs/Core/NurbsTwoSided.cxx
  ../Cylinders/Core/GeneralizedCylinder.cxx
  ../Cylinders/Core/GeneralizedCylinderAttach.cxx
  ../Cylinders/Core/GeneralizedCylinderSweep.cxx
  ../Cylinders/Core/SmoothLocalSymmetry.cxx
  ../Symmetry/Core/PerspectiveSymmetry.cxx
  ../Symmetry/Core/PerspectiveVanishingPoint.cxx
  ../Symmetry/Core/SymmetricClosing.cxx
  ../Symmetry/Core/SymmetricCorners.cxx
  ../Symmetry/Core/SymmetricMeshing.cxx
  ../Symmetry/Core/SymmetricPairs.cxx
  ../Symmetry/Core/SymmetricSurfaceFit.cxx
  ../Symmetry/Core/SymmetricSurfaces.cxx
  ../Camera/Core/Camera.cxx
  ../Camera/Core/Perspective.cxx
  ../Camera/Core/PerspectiveCylinder.cxx
  ../Scene/Core/Scene.cxx
  ../Scene/Core/SceneRelations.cxx
  ../Scene/Core/SceneWriter.cxx
  ../Scene/Core/SceneEditor.cxx
  ../Export/Core/Gltf.cxx)
set(monocle_core_headers
  FileIO.h
  Labels.h
  LargeBuffer.h
  Parameters.h
  Roots.h
  WorkQueue.h
  ../Saliency/Core/Saliency.h
  ../Tracing/Core/EdgeTracer.h
  ../Nurbs/Core/NurbsCurve.h
  ../Nurbs/Core/NurbsIO.h
  ../Cylinders/Core/GeneralizedCylinder.h
  ../Cylinders/Core/SmoothLocalSymmetry.h
  ../Symmetry/Core/PerspectiveSymmetry.h
  ../Symmetry/Core/SymmetricSurfaces.h
  ../Camera/Core/Camera.h
  ../Camera/Core/Perspective.h
  ../Scene/Core/Scene.h
  ../Scene/Core/SceneEditor.h
  ../Export/Core/Gltf.h)

add_library(MonocleCore STATIC ${monocle_core_sources})
add_library(Monocle::Core ALIAS MonocleCore)
set_target_properties(MonocleCore PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME Core)
target_compile_features(MonocleCore PUBLIC cxx_std_17)
set(monocle_core_include_dirs "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
foreach (section IN LISTS monocle_core_sections)
  list(APPEND monocle_core_include_dirs "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../${section}/Core>")
endforeach ()
target_include_directories(MonocleCore PUBLIC
  ${monocle_core_include_dirs}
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
