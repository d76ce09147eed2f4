# libFuzzer harnesses for the binary readers (.hair, .data, .ply point clouds and strands, .abc), built with clang++ directly
# (the main build may use g++) with -fsanitize=fuzzer,address,undefined. Each CTest test runs one
# harness for a bounded time on the committed seed corpus and fails on any crash, sanitizer
# report, leak, uncaught non-InputError exception or an allocation above the RSS limit.
find_program(HAIRDIG_CLANGXX NAMES clang++ clang++-14)
if(NOT HAIRDIG_CLANGXX)
  message(STATUS "clang++ not found: fuzz harnesses are not built")
  return()
endif()

get_target_property(_fuzz_eigen Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(_fuzz_flags -std=c++20 -O1 -g -fno-omit-frame-pointer -fno-sanitize-recover=undefined -I${CMAKE_SOURCE_DIR})
foreach(_d IN LISTS _fuzz_eigen)
  list(APPEND _fuzz_flags -isystem ${_d})
endforeach()
set(_fuzz_obj_dir ${CMAKE_CURRENT_BINARY_DIR}/obj)
file(MAKE_DIRECTORY ${_fuzz_obj_dir})

# fuzz_object(<out-var> <source relative to the source root> <sanitizer flag>)
function(fuzz_object out src sanitize)
  get_filename_component(_name ${src} NAME_WE)
  get_filename_component(_dir ${src} DIRECTORY)
  string(REPLACE "/" "_" _dir "${_dir}")
  set(_obj ${_fuzz_obj_dir}/${_dir}_${_name}.o)
  add_custom_command(
    OUTPUT ${_obj}
    COMMAND ${CMAKE_CXX_COMPILER_LAUNCHER} ${HAIRDIG_CLANGXX} ${_fuzz_flags} ${sanitize}
            -MD -MF ${_obj}.d -c ${CMAKE_SOURCE_DIR}/${src} -o ${_obj}
    DEPENDS ${CMAKE_SOURCE_DIR}/${src}
    DEPFILE ${_obj}.d
    COMMENT "clang++ (fuzz) ${src}"
    VERBATIM)
  set(${out} ${_obj} PARENT_SCOPE)
endfunction()

set(_fuzz_lib_objs)
foreach(_src io/HairFile.cpp io/DataFile.cpp io/PointCloudPly.cpp io/PlyParser.cpp io/StrandPly.cpp io/StrandFile.cpp io/AtomicFile.cpp
             io/Ogawa.cpp io/AlembicFormat.cpp io/AlembicCurvesReader.cpp io/AlembicCurvesWriter.cpp
             model/Hairstyle.cpp model/PointCloud.cpp model/Error.cpp model/Log.cpp)
  fuzz_object(_o ${_src} -fsanitize=fuzzer-no-link,address,undefined)
  list(APPEND _fuzz_lib_objs ${_o})
endforeach()

set(_fuzz_targets)
foreach(_h hair:FuzzHairFile data:FuzzDataFile ply:FuzzPointCloudPly strandply:FuzzStrandPly abc:FuzzAlembic)
  string(REPLACE ":" ";" _h ${_h})
  list(GET _h 0 _kind)
  list(GET _h 1 _src)
  fuzz_object(_main tests/fuzz/${_src}.cpp -fsanitize=fuzzer,address,undefined)
  set(_exe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${_kind})
  add_custom_command(
    OUTPUT ${_exe}
    COMMAND ${HAIRDIG_CLANGXX} -fsanitize=fuzzer,address,undefined ${_main} ${_fuzz_lib_objs} -o ${_exe}
    DEPENDS ${_main} ${_fuzz_lib_objs}
    COMMENT "linking fuzz_${_kind}"
    VERBATIM)
  list(APPEND _fuzz_targets ${_exe})
  # New inputs go to the build tree's corpus; the committed seeds stay untouched.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus_${_kind})
  add_test(NAME fuzz_${_kind}
           COMMAND ${_exe} -max_total_time=8 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus_${_kind} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_kind})
  set_tests_properties(fuzz_${_kind} PROPERTIES TIMEOUT 120 LABELS fuzz)
endforeach()
add_custom_target(hairdig_fuzz ALL DEPENDS ${_fuzz_targets})
