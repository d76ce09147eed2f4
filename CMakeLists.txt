cmake_minimum_required(VERSION 3.21)
project(hairdig VERSION 0.1.0 LANGUAGES C CXX)

option(HAIRDIG_BUILD_GUI "Build the Qt6 + VTK desktop application" ON)
option(HAIRDIG_STRICT "Treat warnings as errors" OFF)
option(HAIRDIG_BUILD_TESTS "Build the test suite" ON)
option(HAIRDIG_BUILD_BENCHMARKS "Build Google Benchmark programs" ON)
option(HAIRDIG_FUZZ "Build libFuzzer harnesses (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

# ---- dependencies -----------------------------------------------------------
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(flann REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs objdetect)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MAXFLOW REQUIRED IMPORTED_TARGET maxflow)
find_package(CGAL REQUIRED)

# Warnings for our own targets only.
add_library(hairdig_warnings INTERFACE)
target_compile_options(hairdig_warnings INTERFACE -Wall -Wextra)
if(HAIRDIG_STRICT)
  target_compile_options(hairdig_warnings INTERFACE -Werror)
endif()

# hairdig_add_library(name DIR dir LIBS ...): one static library from every .cpp under dir.
function(hairdig_add_library name)
  cmake_parse_arguments(A "" "DIR" "LIBS" ${ARGN})
  file(GLOB_RECURSE _srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${A_DIR}/*.cpp)
  file(GLOB_RECURSE _hdrs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${A_DIR}/*.h)
  if(NOT _srcs)
    return()   # a chapter folder without code yet
  endif()
  add_library(${name} STATIC ${_srcs} ${_hdrs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${A_LIBS} PRIVATE hairdig_warnings)
endfunction()

# model/: Qt-free data and the document with its undoable commands.
hairdig_add_library(hairdig_model DIR model LIBS Eigen3::Eigen Threads::Threads)
# io/: readers and writers; OpenMesh for meshes, nlohmann-json for JSON.
hairdig_add_library(hairdig_io DIR io LIBS hairdig_model nlohmann_json::nlohmann_json OpenMeshCore ${OpenCV_LIBS})
target_compile_definitions(hairdig_io PRIVATE _USE_MATH_DEFINES)
# algorithms/common: what the chapters share (KD-trees, metrics, RNG, alpha-expansion, orientation
# fields and 2-D orientation maps, mean-shift, rigid fits, the hair volume, head distances).
hairdig_add_library(hairdig_common DIR algorithms/common LIBS hairdig_model flann::flann_cpp TBB::tbb nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# CGAL and maxflow stay behind .cpp boundaries (pimpl) so their headers never reach widely included headers.
target_link_libraries(hairdig_common PRIVATE CGAL::CGAL PkgConfig::MAXFLOW)
# resources/*.json compiled in (cmake/EmbedResource.cmake generates a .cpp defining
# hairdig::embedded::SYMBOL()), so an installed binary needs no path to its resources.
function(hairdig_embed_resource target symbol file)
  set(_in ${CMAKE_SOURCE_DIR}/${file})
  string(MAKE_C_IDENTIFIER ${file} _id)
  set(_out ${CMAKE_BINARY_DIR}/generated/${_id}.cpp)
  add_custom_command(OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${_in} -DOUTPUT=${_out} -DSYMBOL=${symbol} -DLABEL=${file}
            -P ${CMAKE_SOURCE_DIR}/cmake/EmbedResource.cmake
    DEPENDS ${_in} ${CMAKE_SOURCE_DIR}/cmake/EmbedResource.cmake
    COMMENT "Embedding ${file}" VERBATIM)
  target_sources(${target} PRIVATE ${_out})
endfunction()
# algorithms/scene: what production and the generators both need: the default head, camera
# placements, the CPU rasterizer, hair shading and the photo renderer used for scoring.
hairdig_add_library(hairdig_scene DIR algorithms/scene LIBS hairdig_common hairdig_io TBB::tbb OpenMeshTools ${OpenCV_LIBS})
find_package(Ceres REQUIRED)
# The chapters: each links only common/ and scene/ (tests/check_layers.sh keeps it so).
# algorithms/capture (chapter 3) and algorithms/braid (chapter 4).
hairdig_add_library(hairdig_capture DIR algorithms/capture LIBS hairdig_scene hairdig_common hairdig_io TBB::tbb Ceres::ceres)
hairdig_add_library(hairdig_braid DIR algorithms/braid LIBS hairdig_scene hairdig_common hairdig_io TBB::tbb)
# algorithms/volume (7.2: occupancy and flow volumes, OpenVDB) and algorithms/polystrip (6.3).
hairdig_add_library(hairdig_volume DIR algorithms/volume LIBS hairdig_common hairdig_io TBB::tbb openvdb Imath)
hairdig_add_library(hairdig_polystrip DIR algorithms/polystrip LIBS hairdig_scene hairdig_common hairdig_io TBB::tbb ${OpenCV_LIBS})
# algorithms/synth: the ground-truth generators (synthetic hairstyles, virtual scans, photo scenes,
# braids); the braid generator builds on the braid model.
hairdig_add_library(hairdig_synth DIR algorithms/synth LIBS hairdig_scene hairdig_braid hairdig_common hairdig_io TBB::tbb)
hairdig_embed_resource(hairdig_synth synthPresetsJson resources/synth/presets.json)
# algorithms/singleview (chapter 5).
hairdig_add_library(hairdig_singleview DIR algorithms/singleview LIBS hairdig_scene hairdig_common hairdig_io TBB::tbb ${OpenCV_LIBS} Ceres::ceres)
# algorithms/database: the built-in single-view database, synthesised from synth's presets by its
# recipe (resources/database/default.json): between the chapter and the generators.
hairdig_add_library(hairdig_database DIR algorithms/database LIBS hairdig_singleview hairdig_synth hairdig_common hairdig_io)
hairdig_embed_resource(hairdig_database defaultDatabaseRecipeJson resources/database/default.json)
# algorithms/pipeline: the headless command table (CLI11).
hairdig_add_library(hairdig_pipeline DIR algorithms/pipeline LIBS hairdig_capture hairdig_synth hairdig_scene hairdig_common hairdig_io CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(_chapter hairdig_braid hairdig_singleview hairdig_database hairdig_volume hairdig_polystrip)
  if(TARGET ${_chapter})
    target_link_libraries(hairdig_pipeline PUBLIC ${_chapter})
  endif()
endforeach()
target_compile_definitions(hairdig_pipeline PRIVATE HAIRDIG_VERSION="${PROJECT_VERSION}")

if(HAIRDIG_BUILD_GUI)
  add_subdirectory(gui)
else()
  add_executable(hairdig gui/main.cpp)
  target_link_libraries(hairdig PRIVATE hairdig_pipeline hairdig_warnings)
  set_target_properties(hairdig PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

if(HAIRDIG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
