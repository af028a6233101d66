find_package(GTest REQUIRED)
include(GoogleTest)
# The tests of each paper section live beside it (Filters/<Section>/Testing/); the programs that
# gather them are built here, by kind. Every test finds the shared helpers (Testing/Core,
# Testing/Filters) and any section's harnesses (the truths) by name.
set(MONOCLE_SECTIONS Saliency Tracing Nurbs Cylinders Symmetry Camera Scene Export)
set(MONOCLE_SECTIONS_DIR "${PROJECT_SOURCE_DIR}/Filters")
include_directories("${CMAKE_CURRENT_SOURCE_DIR}/Core" "${CMAKE_CURRENT_SOURCE_DIR}/Filters")
foreach (section IN LISTS MONOCLE_SECTIONS)
  include_directories("${MONOCLE_SECTIONS_DIR}/${section}/Testing")
endforeach ()
# §4.2 on research photos: Testing/Python/TestNAME.py with its MakeNAMEScene.py
set(MONOCLE_REAL_PHOTO_CASES Eth80Car BsdsChateau)
add_subdirectory(Core)
add_subdirectory(Filters)
add_subdirectory(Rendering)
add_subdirectory(Python)
add_subdirectory(Modeler)
add_subdirectory(Install)
if (MONOCLE_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
