# Building kernel libraries and planners from safegen's output. Used inside this project and,
# installed beside safemotionConfig.cmake, by any project that calls find_package(safemotion).
#
# safemotion_kernel_library(NAME DIR): a static library NAME_kernels from the files safegen
#   wrote into DIR (NAME.h and the NAME_*.cpp kernels).
# safemotion_generate_kernels(NAME URDF u ROOT r TIP t [PLANE sagittal] [LOCKS j=v ...]
#   [FRAMES name=parent:x,y,z[:r,p,y] ...] OUTPUT_DIR d): runs safegen at build time (again only when the URDF or safegen changed)
#   and builds NAME_kernels from the result.
# safemotion_kernel_registry(FILE KERNELS a b ...): writes FILE, the source that defines
#   shipped_kernels() (runtime/kernels/kernel_set.hpp) as the kernel sets a, b, ...; the program that
#   compiles it links their libraries.
# safemotion_add_planner(NAME URDF u ROOT r TIP t [PLANE sagittal] [LOCKS j=v ...]
#   [FRAMES name=parent:x,y,z[:r,p,y] ...]): the
#   executable NAME, safeplan's command line with this robot's kernels as well as the shipped
#   ones (docs/AOT.md).
#
# Targets are named as the installed package exports them (safemotion::safegen, ...); inside
# this project they are aliases (cmake/SafemotionPackage.cmake).

set(SAFEMOTION_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})

function(safemotion_kernel_sources NAME DIR OUT)
  set(${OUT} ${DIR}/${NAME}_values.cpp ${DIR}/${NAME}_jacobian.cpp ${DIR}/${NAME}_interval.cpp
    ${DIR}/${NAME}_taylor.cpp PARENT_SCOPE)
endfunction()

function(safemotion_kernel_library NAME DIR)
  safemotion_kernel_sources(${NAME} ${DIR} sources)
  add_library(${NAME}_kernels STATIC ${sources})
  target_include_directories(${NAME}_kernels PUBLIC $<BUILD_INTERFACE:${DIR}>)
  target_link_libraries(${NAME}_kernels PUBLIC safemotion::interval)
  # Emitted code must stay warning-free under the strictest flags. Kernels give the same bits
  # wherever they are built: no fast-math, no contraction, whatever the caller's flags.
  target_compile_options(${NAME}_kernels PRIVATE -Wall -Wextra -Werror -pedantic -fno-fast-math
                         -ffp-contract=off)
endfunction()

function(safemotion_generate_args OUT)
  cmake_parse_arguments(ARG "" "NAME;URDF;ROOT;TIP;PLANE" "LOCKS;FRAMES" ${ARGN})
  set(args generate ${ARG_URDF} --root ${ARG_ROOT} --tip ${ARG_TIP} --name ${ARG_NAME})
  if(ARG_PLANE)
    list(APPEND args --plane ${ARG_PLANE})
  endif()
  foreach(lock IN LISTS ARG_LOCKS)
    list(APPEND args --lock ${lock})
  endforeach()
  foreach(frame IN LISTS ARG_FRAMES)
    list(APPEND args --frame ${frame})
  endforeach()
  set(${OUT} ${args} PARENT_SCOPE)
endfunction()

function(safemotion_generate_kernels NAME)
  cmake_parse_arguments(ARG "" "URDF;ROOT;TIP;PLANE;OUTPUT_DIR" "LOCKS;FRAMES" ${ARGN})
  cmake_path(ABSOLUTE_PATH ARG_URDF BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  safemotion_generate_args(args NAME ${NAME} URDF ${ARG_URDF} ROOT ${ARG_ROOT} TIP ${ARG_TIP}
                           PLANE "${ARG_PLANE}" LOCKS ${ARG_LOCKS} FRAMES ${ARG_FRAMES})
  safemotion_kernel_sources(${NAME} ${ARG_OUTPUT_DIR} sources)
  # Depending on the safegen target reruns it when safegen is rebuilt (or reinstalled).
  add_custom_command(
    OUTPUT ${ARG_OUTPUT_DIR}/${NAME}.h ${sources} ${ARG_OUTPUT_DIR}/manifest.json
    COMMAND safemotion::safegen ${args} -o ${ARG_OUTPUT_DIR}
    DEPENDS safemotion::safegen ${ARG_URDF}
    COMMENT "safegen: kernels ${NAME}"
    VERBATIM)
  safemotion_kernel_library(${NAME} ${ARG_OUTPUT_DIR})
endfunction()

function(safemotion_kernel_registry FILE)
  cmake_parse_arguments(ARG "" "" "KERNELS" ${ARGN})
  set(KERNEL_INCLUDES "")
  set(KERNEL_ENTRIES "")
  foreach(name IN LISTS ARG_KERNELS)
    string(APPEND KERNEL_INCLUDES "#include \"${name}.h\"\n")
    string(APPEND KERNEL_ENTRIES "SAFEMOTION_KERNEL_SET(${name}), ")
  endforeach()
  configure_file(${SAFEMOTION_CMAKE_DIR}/kernel_registry.cpp.in ${FILE} @ONLY)
endfunction()

function(safemotion_add_planner NAME)
  cmake_parse_arguments(ARG "" "URDF;ROOT;TIP;PLANE" "LOCKS;FRAMES" ${ARGN})
  foreach(required URDF ROOT TIP)
    if(NOT ARG_${required})
      message(FATAL_ERROR "safemotion_add_planner(${NAME}): ${required} is required "
                          "(safemotion_add_planner(NAME URDF file ROOT link TIP link ...))")
    endif()
  endforeach()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "safemotion_add_planner(${NAME}): unexpected arguments "
                        "'${ARG_UNPARSED_ARGUMENTS}'; expected URDF, ROOT, TIP, PLANE, LOCKS, FRAMES")
  endif()
  cmake_path(ABSOLUTE_PATH ARG_URDF BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT EXISTS ${ARG_URDF})
    message(FATAL_ERROR "safemotion_add_planner(${NAME}): URDF ${ARG_URDF} does not exist")
  endif()
  # The kernel set's name prefixes C symbols, so it must be an identifier and differ from the
  # shipped sets linked beside it.
  string(MAKE_C_IDENTIFIER ${NAME} kernels)
  if(kernels IN_LIST SAFEMOTION_SHIPPED_KERNELS)
    message(FATAL_ERROR "safemotion_add_planner(${NAME}): the name is taken by a shipped "
                        "kernel set (${SAFEMOTION_SHIPPED_KERNELS}); choose another NAME")
  endif()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/safemotion/${NAME})
  safemotion_generate_kernels(${kernels} URDF ${ARG_URDF} ROOT ${ARG_ROOT} TIP ${ARG_TIP}
    PLANE "${ARG_PLANE}" LOCKS ${ARG_LOCKS} FRAMES ${ARG_FRAMES} OUTPUT_DIR ${dir}/kernels)
  safemotion_kernel_registry(${dir}/kernel_registry.cpp
    KERNELS ${kernels} ${SAFEMOTION_SHIPPED_KERNELS})
  add_executable(${NAME} ${dir}/kernel_registry.cpp)
  target_link_libraries(${NAME} PRIVATE safemotion::safeplan_main ${kernels}_kernels)
  foreach(name IN LISTS SAFEMOTION_SHIPPED_KERNELS)
    target_link_libraries(${NAME} PRIVATE safemotion::${name}_kernels)
  endforeach()
endfunction()
