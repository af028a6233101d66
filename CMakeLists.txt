# Monocle — textured 3-D models from a single photograph (François & Medioni), for VTK and
# ParaView. One source tree, two builds (see README.md):
#   * default: against the system VTK 9.1 — C++ library, Python package `monocle`, examples,
#     tests and benchmarks;
#   * -DMONOCLE_USE_PARAVIEW=ON -DParaView_DIR=...: the same module against ParaView 5.11's
#     bundled VTK 9.2, as the ParaView plug-in `Monocle`.
# Never both in one configure: the two VTKs define the same VTK:: targets.
cmake_minimum_required(VERSION 3.16)
project(Monocle VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# vtk_module_build builds static libraries unless this is ON, and Python wrapping needs shared.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(BUILD_TESTING "Build the tests" ON)
option(MONOCLE_USE_PARAVIEW "Build the ParaView plug-in against ParaView's VTK" OFF)
option(MONOCLE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)
option(MONOCLE_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
# The test command builds Core, Filters, Widgets and their tests once more with these on
# (build-asan, docs/RELIABILITY.md): any report fails the run.
option(MONOCLE_SANITIZE "Build with AddressSanitizer (and LeakSanitizer) + UndefinedBehaviorSanitizer" OFF)
if (MONOCLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()

# the same for a VTK module (vtk_module_compile_options): Filters, Widgets
function (monocle_module_warnings module)
  set(flags -Wall -Wextra)
  if (MONOCLE_WARNINGS_AS_ERRORS)
    list(APPEND flags -Werror)
  endif ()
  vtk_module_compile_options(${module} PRIVATE ${flags})
endfunction ()

function (monocle_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if (MONOCLE_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif ()
endfunction ()

set(MONOCLE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Examples/Data")
set(MONOCLE_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data/Baseline")
# A few open-licence photos for the tests (Testing/Data/README.md lists their licences).
set(MONOCLE_TEST_PHOTOS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data/Photos")
# More photos and the research-use photo sets are read from here by tests that skip when it is
# absent; the environment variable MONOCLE_SHARED_DATA_DIR overrides it when the tests run.
set(MONOCLE_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder with the shared test photographs (optional)")

if (BUILD_TESTING)
  enable_testing()
endif ()

if (MONOCLE_USE_PARAVIEW)
  # Only the server-side components: a bare find_package(ParaView) also wants Qt5.
  find_package(ParaView 5.11 REQUIRED
    COMPONENTS RemotingCore RemotingServerManager RemotingClientServerStream
               VTKExtensionsCore ProcessXML WrapClientServer)
  message(STATUS "Monocle: ParaView ${ParaView_VERSION}, VTK ${VTK_VERSION} (${ParaView_DIR})")
  add_subdirectory(Filters/Core)
  add_subdirectory(Plugin)
  return()
endif ()

# ------------------------------------------------------------------ system VTK build
set(monocle_vtk_components
  CommonCore CommonDataModel CommonExecutionModel
  # examples and tests
  IOImage IOGeometry IOPLY IOXML FiltersCore ImagingCore ImagingColor ImagingSources ImagingGeneral RenderingCore
  RenderingOpenGL2 RenderingFreeType InteractionStyle InteractionWidgets TestingRendering FiltersModeling Python WrappingPythonCore)
find_package(VTK 9.1 REQUIRED COMPONENTS ${monocle_vtk_components})
message(STATUS "Monocle: VTK ${VTK_VERSION} (${VTK_DIR})")

add_subdirectory(Filters/Core)

vtk_module_scan(
  MODULE_FILES        "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
                      "${CMAKE_CURRENT_SOURCE_DIR}/Widgets/vtk.module"
  REQUEST_MODULES     Monocle::Filters Monocle::Widgets
  PROVIDES_MODULES    monocle_modules
  ENABLE_TESTS        OFF
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES             ${monocle_modules}
  INSTALL_EXPORT      MonocleTargets
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/monocle"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/Monocle"
  TEST_DIRECTORY_NAME NONE
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0")

# Python: package `monocle` (import monocle; monocle.vtkMonocleSaliency()).
vtk_module_python_default_destination(MONOCLE_PYTHON_DESTINATION)
vtk_module_wrap_python(
  MODULES             ${monocle_modules}
  TARGET              Monocle::Python
  PYTHON_PACKAGE      "monocle"
  MODULE_DESTINATION  "${MONOCLE_PYTHON_DESTINATION}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/Monocle"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)
configure_file(python/monocle/__init__.py.in
  "${CMAKE_BINARY_DIR}/${MONOCLE_PYTHON_DESTINATION}/monocle/__init__.py" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${MONOCLE_PYTHON_DESTINATION}/monocle/__init__.py"
  DESTINATION "${MONOCLE_PYTHON_DESTINATION}/monocle" COMPONENT python)
set(MONOCLE_PYTHONPATH "${CMAKE_BINARY_DIR}/${MONOCLE_PYTHON_DESTINATION}")

# find_package(Monocle) for downstream projects.
include(CMakePackageConfigHelpers)
install(EXPORT MonocleCoreTargets NAMESPACE Monocle::
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Monocle" COMPONENT development)
configure_package_config_file(CMake/MonocleConfig.cmake.in
  "${CMAKE_BINARY_DIR}/MonocleConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Monocle")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/MonocleConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/MonocleConfig.cmake" "${CMAKE_BINARY_DIR}/MonocleConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Monocle" COMPONENT development)

add_subdirectory(Examples)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
