# Fuzz targets of the ssosil packages (see ssosil_testing/fuzz.h).
#
# ssosil_fuzz_targets(<sources_var> TARGETS <name>... LIBRARIES <library>...)
#   The calling package's targets test/fuzz/<name>_target.cpp: their sources in
#   <sources_var>, for the package's unit test test_fuzz_inputs, which replays every input
#   found so far through them; and when SSOSIL_FUZZ is on (scripts/fuzz.sh builds the
#   workspace with clang and the sanitizers in build_fuzz/), one libFuzzer binary
#   fuzz_<name> each, linking <library>... Developer tools: never installed.
option(SSOSIL_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

function(ssosil_fuzz_targets sources_var)
  cmake_parse_arguments(FUZZ "" "" "TARGETS;LIBRARIES" ${ARGN})
  set(sources)
  foreach(name ${FUZZ_TARGETS})
    set(source test/fuzz/${name}_target.cpp)
    list(APPEND sources ${source})
    if(SSOSIL_FUZZ)
      set(target ${PROJECT_NAME}_fuzz_${name})
      add_executable(${target} ${source})
      set_target_properties(${target} PROPERTIES OUTPUT_NAME fuzz_${name})
      target_compile_definitions(${target} PRIVATE SSOSIL_LIBFUZZER)
      target_include_directories(${target} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
                                 ${ssosil_testing_INCLUDE_DIRS})
      target_link_libraries(${target} ${FUZZ_LIBRARIES} -fsanitize=fuzzer)
    endif()
  endforeach()
  set(${sources_var} ${sources} PARENT_SCOPE)
endfunction()

# ssosil_test_compile_options()
#   Called at the top of a package's testing block: the targets defined after it there (its
#   tests and fuzz harnesses) compile at -Og, about a third faster to build than Release's
#   -O3; the code under test keeps its own flags in the libraries the tests link. -Og's flow
#   analysis warns maybe-uninitialized on libtorch's headers, wrongly: silenced there.
macro(ssosil_test_compile_options)
  add_compile_options(-Og $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endmacro()
