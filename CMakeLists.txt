cmake_minimum_required(VERSION 3.16)
project(Surface_partitioning VERSION 0.1 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE) # CGAL warns when unset
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SP_BUILD_TESTS "Build the Catch2 tests" ON)
option(SP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SP_BUILD_PYTHON "Build the Python module (needs pybind11)" ON)
option(SP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

# ---- dependencies -----------------------------------------------------------
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "CGAL::Eigen3_support is required (libeigen3-dev)")
endif()
find_package(ZLIB REQUIRED) # compressed .vtu
# the interactive tool (`surface_partitioning serve`) and its API test
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB QUIET)
if(TBB_FOUND)
  include(CGAL_TBB_support)
endif()

# ---- the header-only package ------------------------------------------------
include(GNUInstallDirs)
add_library(Surface_partitioning INTERFACE)
add_library(CGAL::Surface_partitioning ALIAS Surface_partitioning)
target_include_directories(Surface_partitioning INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Surface_partitioning INTERFACE CGAL::CGAL CGAL::Eigen3_support ZLIB::ZLIB)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Surface_partitioning INTERFACE CGAL::TBB_support)
  message(STATUS "Surface_partitioning: TBB found, parallel stages enabled")
else()
  message(STATUS "Surface_partitioning: TBB not found, sequential only")
endif()

# ---- install: cmake --install build --prefix P, then find_package(Surface_partitioning) ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SP_WITH_TBB 0)
if(TARGET CGAL::TBB_support)
  set(SP_WITH_TBB 1)
endif()
set_target_properties(Surface_partitioning PROPERTIES EXPORT_NAME Surface_partitioning)
install(TARGETS Surface_partitioning EXPORT Surface_partitioningTargets)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(SP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_partitioning)
install(EXPORT Surface_partitioningTargets NAMESPACE CGAL:: DESTINATION ${SP_CMAKE_DIR})
configure_package_config_file(cmake/Surface_partitioningConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_partitioningConfig.cmake INSTALL_DESTINATION ${SP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Surface_partitioningConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Surface_partitioningConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Surface_partitioningConfigVersion.cmake DESTINATION ${SP_CMAKE_DIR})

function(sp_add_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL::Surface_partitioning)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endfunction()

# ---- the manual: cmake --build build --target doc (Doxygen; any warning fails the build) ----
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(SP_DOC_OUTPUT ${CMAKE_BINARY_DIR}/doc)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/doc/Doxyfile.in ${CMAKE_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SP_DOC_OUTPUT}
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_BINARY_DIR}/Doxyfile
    COMMAND ${CMAKE_COMMAND} -E echo "manual: ${SP_DOC_OUTPUT}/html/index.html"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Doxygen: the user and reference manual"
    VERBATIM)
endif()

add_subdirectory(tools)
if(SP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(examples)
if(SP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(SP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(SP_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()

