# A downstream project: find_package(Monocle) from an installed tree and use the filter.
cmake_minimum_required(VERSION 3.16)
project(MonocleConsumer LANGUAGES CXX)
find_package(Monocle 0.1 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOImage)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE Monocle::Filters VTK::CommonCore VTK::IOImage)
vtk_module_autoinit(TARGETS consumer MODULES Monocle::Filters VTK::IOImage)
# The Core library is usable on its own too.
add_executable(core-consumer core-consumer.cxx)
target_link_libraries(core-consumer PRIVATE Monocle::Core)
