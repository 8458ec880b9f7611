# The installed package (`cmake --install build --prefix P`): tools, libraries, headers, the
# shipped kernel libraries, cmake/SafemotionKernels.cmake and an exported package config, so that
# another project needs only find_package(safemotion) (docs/AOT.md).
#
# Every exported target is known as safemotion::NAME, inside this project too (an alias), so
# SafemotionKernels.cmake reads the same in both places.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SAFEMOTION_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/safemotion)
set(SAFEMOTION_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/safemotion)

# Every library of the tool and runtime directories is exported, found rather than listed, so a
# library added there later (and linked by an exported one) cannot break install(EXPORT).
function(safemotion_library_targets DIR OUT)
  get_property(targets DIRECTORY ${DIR} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${DIR} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    safemotion_library_targets(${sub} more)
    list(APPEND targets ${more})
  endforeach()
  list(FILTER targets EXCLUDE REGEX "_kernels$")
  set(libraries "")
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(STATIC|SHARED|INTERFACE)_LIBRARY$")
      list(APPEND libraries ${target})
    endif()
  endforeach()
  set(${OUT} ${libraries} PARENT_SCOPE)
endfunction()

set(libraries "")
foreach(dir frontend codegen runtime)
  safemotion_library_targets(${PROJECT_SOURCE_DIR}/${dir} found)
  list(APPEND libraries ${found})
endforeach()
foreach(target IN LISTS libraries)
  string(REGEX REPLACE "^safemotion_" "" name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(safemotion::${name} ALIAS ${target})
  # The headers keep the layout the code includes them by ("runtime/...", "codegen/..."); the
  # source tree is where they are found before installation only.
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    set(exported $<INSTALL_INTERFACE:${SAFEMOTION_INSTALL_INCLUDEDIR}>)
    foreach(dir IN LISTS dirs)
      string(FIND "${dir}" "${PROJECT_SOURCE_DIR}" at)
      if(at EQUAL 0)
        list(APPEND exported $<BUILD_INTERFACE:${dir}>)
      else()
        list(APPEND exported ${dir})
      endif()
    endforeach()
    set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${exported}")
  endif()
endforeach()
foreach(name IN LISTS SAFEMOTION_SHIPPED_KERNELS)
  list(APPEND libraries ${name}_kernels)
  add_library(safemotion::${name}_kernels ALIAS ${name}_kernels)
  target_include_directories(${name}_kernels
    PUBLIC $<INSTALL_INTERFACE:${SAFEMOTION_INSTALL_INCLUDEDIR}/generated/${name}>)
  install(FILES ${PROJECT_SOURCE_DIR}/generated/${name}/${name}.h
          DESTINATION ${SAFEMOTION_INSTALL_INCLUDEDIR}/generated/${name})
endforeach()
foreach(tool safegen safeplan)
  add_executable(safemotion::${tool} ALIAS ${tool})
endforeach()
# What the headers need and, for a sanitized build, what its static libraries need in
# whatever links them.
target_compile_features(safemotion_interval INTERFACE cxx_std_17)
if(SAFEMOTION_SANITIZE)
  target_link_options(safemotion_interval INTERFACE -fsanitize=address,undefined)
endif()

install(TARGETS ${libraries} safegen safeplan EXPORT safemotionTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/frontend ${PROJECT_SOURCE_DIR}/codegen
                  ${PROJECT_SOURCE_DIR}/runtime
        DESTINATION ${SAFEMOTION_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(EXPORT safemotionTargets NAMESPACE safemotion:: DESTINATION ${SAFEMOTION_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/safemotionConfig.cmake.in
  ${PROJECT_BINARY_DIR}/safemotionConfig.cmake INSTALL_DESTINATION ${SAFEMOTION_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/safemotionConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/safemotionConfig.cmake
              ${PROJECT_BINARY_DIR}/safemotionConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/SafemotionKernels.cmake
              ${CMAKE_CURRENT_LIST_DIR}/kernel_registry.cpp.in
        DESTINATION ${SAFEMOTION_INSTALL_CMAKEDIR})
