# libFuzzer targets over Monocle::Core, a project of its own (clang, ASan + UBSan):
#   CC=clang CXX=clang++ cmake -S Testing/Fuzz -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz -j2
#   build-fuzz/MonocleFuzzScene -max_total_time=600 build-fuzz/corpus-scene Testing/Fuzz/corpus/scene
cmake_minimum_required(VERSION 3.16)
project(MonocleFuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
include(GNUInstallDirs)
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
function (monocle_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction ()
add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Core" Core)
foreach (target IN ITEMS Scene NurbsFit SymmetricSurfaces EdgeTracer GeneralizedCylinder)
  add_executable(MonocleFuzz${target} Fuzz${target}.cxx)
  target_link_libraries(MonocleFuzz${target} PRIVATE Monocle::Core)
  target_link_options(MonocleFuzz${target} PRIVATE -fsanitize=fuzzer)
endforeach ()

# Smoke runs for the test command: each target for MONOCLE_FUZZ_SECONDS (default 60) from the
# committed seed corpus (Testing/Fuzz/corpus/<name>), new inputs kept in the build tree, with a
# fixed seed: a CI run mutates the same way every time (exploring is for the long local runs,
# whose finds join the corpus), so it fails for a regression, not for the luck of the draw. A crash,
# a sanitizer report or a leak fails the test and leaves the input as crash-* in the build tree.
enable_testing() # not include(CTest): a dependency caches BUILD_TESTING=OFF
set(MONOCLE_FUZZ_SECONDS 60 CACHE STRING "Seconds of each fuzz smoke run")
set(corpus_NurbsFit nurbs)
set(corpus_SymmetricSurfaces symmetric)
set(corpus_Scene scene)
set(corpus_EdgeTracer tracer)
set(corpus_GeneralizedCylinder cylinder)
foreach (target IN ITEMS Scene NurbsFit SymmetricSurfaces EdgeTracer GeneralizedCylinder)
  set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus-${target}")
  file(MAKE_DIRECTORY "${work}")
  add_test(NAME Fuzz.${target}
    COMMAND MonocleFuzz${target} -seed=1 -max_total_time=${MONOCLE_FUZZ_SECONDS} -rss_limit_mb=4096
            -timeout=10 -print_final_stats=1 "${work}"
            "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus_${target}}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Fuzz.${target} PROPERTIES LABELS "fuzz" TIMEOUT 600)
endforeach ()
