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
foreach (target IN ITEMS Scene NurbsFit SymmetricSurfaces)
  add_executable(MonocleFuzz${target} Fuzz${target}.cxx)
  target_link_libraries(MonocleFuzz${target} PRIVATE Monocle::Core)
  target_link_options(MonocleFuzz${target} PRIVATE -fsanitize=fuzzer)
endforeach ()
