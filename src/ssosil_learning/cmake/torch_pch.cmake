# A precompiled <torch/torch.h> for the sources that include libtorch.
#
# Parsing libtorch's headers is about half of the ~20 s a source that includes them takes to
# compile (Release, gcc 12). Loading a precompiled copy costs ~10 s even where nothing of it
# is used, so only the sources that include torch use it: directly or through a header of this
# package (found here by following #include lines, by file name). gcc refuses a copy made
# with other code-generation flags, so there are two, built once each: position-independent
# for the libraries, and plain for the executables (tests, benchmarks).
#
#   ssosil_torch_pch(TARGET) after TARGET has all its sources; a target without a torch
#   source is left alone. (A target compiled with -fopenmp defines _OPENMP, which libtorch's
#   headers test: gcc refuses the copy there and says so, -Winvalid-pch.)

set(_torch_include_regex "#include [<\"](torch|ATen|c10)/")
file(GLOB_RECURSE _package_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# Grow the set of torch-including headers to a fixed point: a header including one of them
# includes torch too.
set(_torch_headers)
set(_torch_regex "${_torch_include_regex}")
set(_grew TRUE)
while(_grew)
  set(_grew FALSE)
  foreach(header ${_package_headers})
    if(NOT header IN_LIST _torch_headers)
      file(STRINGS ${header} _hit REGEX "${_torch_regex}" LIMIT_COUNT 1)
      if(_hit)
        list(APPEND _torch_headers ${header})
        set(_grew TRUE)
      endif()
    endif()
  endforeach()
  set(_names)
  foreach(header ${_torch_headers})
    get_filename_component(name ${header} NAME_WE)
    list(APPEND _names ${name})
  endforeach()
  if(_names)
    string(REPLACE ";" "|" _names "${_names}")
    set(_torch_regex "${_torch_include_regex}|#include [<\"]([^\">]*/)?(${_names})\\.h[\">]")
  endif()
endwhile()
set(SSOSIL_TORCH_SOURCE_REGEX "${_torch_regex}")

set(_pch_source ${CMAKE_CURRENT_BINARY_DIR}/torch_pch.cpp)
file(WRITE ${_pch_source} "// The precompiled torch header's own translation unit.\n")
foreach(kind pic exe)
  add_library(ssosil_learning_torch_pch_${kind} OBJECT ${_pch_source})
  target_link_libraries(ssosil_learning_torch_pch_${kind} PRIVATE ${TORCH_LIBRARIES})
  target_compile_options(ssosil_learning_torch_pch_${kind} PRIVATE ${TORCH_CXX_FLAGS})
  target_precompile_headers(ssosil_learning_torch_pch_${kind} PRIVATE <torch/torch.h>)
endforeach()
set_target_properties(ssosil_learning_torch_pch_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)

function(ssosil_torch_pch target)
  get_target_property(type ${target} TYPE)
  get_target_property(sources ${target} SOURCES)
  set(uses_torch FALSE)
  foreach(src ${sources})
    get_filename_component(path ${src} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    set(hit)
    if(path MATCHES "\\.cpp$" AND EXISTS ${path})
      file(STRINGS ${path} hit REGEX "${SSOSIL_TORCH_SOURCE_REGEX}" LIMIT_COUNT 1)
    endif()
    if(hit)
      set(uses_torch TRUE)
    else()
      set_source_files_properties(${path} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
  endforeach()
  if(NOT uses_torch)
    return()
  endif()
  if(type STREQUAL "EXECUTABLE")
    target_precompile_headers(${target} REUSE_FROM ssosil_learning_torch_pch_exe)
  else()
    target_precompile_headers(${target} REUSE_FROM ssosil_learning_torch_pch_pic)
  endif()
endfunction()
