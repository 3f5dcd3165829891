# spiraldnc_target(NAME): the warning and sanitizer flags that apply to the project's own code only.
set(SPIRALDNC_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

function(spiraldnc_target name)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror)
  if(SPIRALDNC_SANITIZE)
    # GCC 12's -Wmaybe-uninitialized misfires inside OpenMesh's property vectors under ASan instrumentation.
    target_compile_options(${name} PRIVATE ${SPIRALDNC_SANITIZER_FLAGS} -Wno-maybe-uninitialized)
    target_link_options(${name} PUBLIC ${SPIRALDNC_SANITIZER_FLAGS})
  endif()
endfunction()

# spiraldnc_library(NAME DIR): a static library of every .cpp below DIR (one subject per file, so the
# list is the folder). Headers are included as "folder/sub/file.h" from the repository root.
function(spiraldnc_library name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${dir}/*.cpp")
  spiraldnc_static_library(${name} ${sources})
  target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}")
  spiraldnc_target(${name})
endfunction()

# A static library of the given sources; a folder whose sources are still to come gets an empty unit so the
# target (and everything that links it) exists from the start.
function(spiraldnc_static_library name)
  set(sources ${ARGN})
  if(NOT sources)
    set(empty "${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp")
    file(WRITE "${empty}" "// ${name} has no sources yet.\n")
    set(sources "${empty}")
  endif()
  add_library(${name} STATIC ${sources})
endfunction()
