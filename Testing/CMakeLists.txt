find_package(GTest REQUIRED)
include(GoogleTest)
# §4.2 on research photos (Testing/Python/TestNAME.py on Testing/Data/SCENE.monocle.json):
# NAME:SCENE pairs
set(MONOCLE_REAL_PHOTO_CASES "Eth80Car:eth80-car2-035-045" "BsdsChateau:bsds500-chateau-102061")
add_subdirectory(Core)
add_subdirectory(Filters)
add_subdirectory(Rendering)
add_subdirectory(Python)
add_subdirectory(Modeler)
add_subdirectory(Install)
if (MONOCLE_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
