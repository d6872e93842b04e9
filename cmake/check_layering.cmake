# The module layering (ctest module_layering, label unit). Checks, from the #include lines:
#  1. a module includes only itself and the modules below it (docs/architecture.md):
#     core <- sim, nn <- env <- model, rl <- experiment;
#  2. the apps (apps/*.cpp, apps/*.hpp) include only core/ and experiment/ headers: flags,
#     config, one library call, printing; the pipeline itself lives in experiment/;
#  3. the env interface (vec_env.hpp, task.hpp, state_layout.hpp) and every public header of
#     model/ and rl/ do not reach sim/world.hpp through public includes: PPO and the imagined env
#     compile against the env layer only.
# Usage: cmake -DSOURCE_DIR=<repo> -P check_layering.cmake
cmake_minimum_required(VERSION 3.22)
set(allowed_core core)
set(allowed_sim core sim)
set(allowed_nn core nn)
set(allowed_env core sim env)
set(allowed_model core sim nn env model)
set(allowed_rl core sim nn env rl)
set(allowed_experiment core sim nn env model rl experiment)
set(allowed_apps core experiment)
set(problems "")
foreach(module core sim nn env model rl experiment apps)
  if(module STREQUAL "apps")
    file(GLOB files ${SOURCE_DIR}/apps/*.hpp ${SOURCE_DIR}/apps/*.cpp)
  else()
    file(GLOB files ${SOURCE_DIR}/include/selfmodel/${module}/*.hpp ${SOURCE_DIR}/src/${module}/*.hpp
                    ${SOURCE_DIR}/src/${module}/*.cpp)
  endif()
  foreach(f IN LISTS files)
    file(STRINGS ${f} includes REGEX "^#include \"selfmodel/[a-z_]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"selfmodel/([a-z_]+)/.*" "\\1" target "${line}")
      if(NOT target IN_LIST allowed_${module})
        file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
        string(APPEND problems "  ${rel}: module ${module} includes ${target}/ (${line})\n")
      endif()
    endforeach()
  endforeach()
endforeach()

# Public headers reached from `header` (include/selfmodel-relative paths), transitively.
function(public_closure header out)
  set(todo ${header})
  set(seen "")
  while(todo)
    list(POP_FRONT todo h)
    if(h IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${h})
    if(EXISTS ${SOURCE_DIR}/include/${h})
      file(STRINGS ${SOURCE_DIR}/include/${h} includes REGEX "^#include \"selfmodel/")
      foreach(line IN LISTS includes)
        string(REGEX REPLACE "^#include \"(selfmodel/[^\"]+)\".*" "\\1" next "${line}")
        list(APPEND todo ${next})
      endforeach()
    endif()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()
file(GLOB model_rl RELATIVE ${SOURCE_DIR}/include ${SOURCE_DIR}/include/selfmodel/model/*.hpp
                                                  ${SOURCE_DIR}/include/selfmodel/rl/*.hpp)
foreach(h selfmodel/env/vec_env.hpp selfmodel/env/task.hpp selfmodel/env/state_layout.hpp ${model_rl})
  public_closure(${h} reached)
  if("selfmodel/sim/world.hpp" IN_LIST reached)
    string(APPEND problems "  include/${h} reaches sim/world.hpp (through ${reached})\n")
  endif()
endforeach()

if(NOT problems STREQUAL "")
  message(FATAL_ERROR "module layering broken:\n${problems}")
endif()
message(STATUS "module layering: ok")
