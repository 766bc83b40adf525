cmake_minimum_required(VERSION 3.25)
project(stationkeep VERSION 0.1.0 DESCRIPTION "Satellite station keeping and collision avoidance" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(SK_WERROR "Treat compiler warnings as errors" OFF)
option(SK_BUILD_TESTS "Build the test suite" ON)
option(SK_BUILD_BENCH "Build the benchmarks" ON)
# Static libraries in position-independent code, so that a user can link them into a shared library
# or a Python extension module (see docs/install.md for why static rather than shared).
if(NOT DEFINED CMAKE_POSITION_INDEPENDENT_CODE)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# The Python module `stationkeep` (python/, issue #18): on by default when pybind11 and NumPy are
# installed (scripts/setup.sh installs them); SK_BUILD_PYTHON=OFF skips it.
option(SK_BUILD_PYTHON "Build the Python bindings in python/ (needs pybind11-dev, python3-dev, python3-numpy)" ON)
option(SK_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see docs/notes/fuzzing.md)" OFF)

# Where tests and benchmarks find the shared reference data (../shared/data beside the checkout).
set(SK_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Reference data sets for tests")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
# NLopt (Debian libnlopt-cxx-dev): the target optimisation of the DA station keeping (issue #13, da-control).
find_package(NLopt REQUIRED CONFIG)

include(cmake/StationkeepHelpers.cmake)

# Modules, in dependency order (see DESIGN.md §2). A folder without a CMakeLists.txt is skipped.
# [campaign, issue #19] campaign: the io/app-level campaign runner (sk/campaign, on io and sim).
# cam: low-thrust collision avoidance, Dani 2022 (issue #15).
# [leodrift, issue #16] tuning: offline CMA-ES tuning of the AOC margins (runs the closed loop: above sim).
set(SK_MODULE_ORDER core da optim orbit env dynamics propagate maneuver geo collocation leo conjunction cam sim tuning io campaign)
foreach(m IN LISTS SK_MODULE_ORDER)
  if(EXISTS "${PROJECT_SOURCE_DIR}/sk/${m}/CMakeLists.txt")
    add_subdirectory(sk/${m})
  endif()
endforeach()

# The whole library as one target, stationkeep::stationkeep (the build-tree alias and the installed
# name), with the umbrella header sk/stationkeep.hpp.
add_library(sk_stationkeep INTERFACE)
sk_all_modules(sk_all_module_targets)
target_link_libraries(sk_stationkeep INTERFACE ${sk_all_module_targets})
target_sources(sk_stationkeep INTERFACE FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}
               FILES ${PROJECT_SOURCE_DIR}/sk/stationkeep.hpp)
set_target_properties(sk_stationkeep PROPERTIES EXPORT_NAME stationkeep VERIFY_INTERFACE_HEADER_SETS ON)
add_library(stationkeep::stationkeep ALIAS sk_stationkeep)

add_subdirectory(apps)
if(SK_BUILD_PYTHON)
  add_subdirectory(python)  # skips itself, with a message, when pybind11 or NumPy is missing
endif()

# cmake --install: headers under include/sk/, libstationkeep_<module>.a, the stationkeep tool, and the
# CMake package (find_package(stationkeep) → stationkeep::stationkeep).
include(CMakePackageConfigHelpers)
set(SK_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stationkeep)
install(TARGETS sk_stationkeep EXPORT stationkeepTargets FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS stationkeep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT stationkeepTargets NAMESPACE stationkeep:: DESTINATION ${SK_PACKAGE_DIR})
configure_package_config_file(cmake/stationkeepConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/stationkeepConfig.cmake
                              INSTALL_DESTINATION ${SK_PACKAGE_DIR})
# Before 1.0 a minor version may change the API: only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/stationkeepConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/stationkeepConfig.cmake ${PROJECT_BINARY_DIR}/stationkeepConfigVersion.cmake
        DESTINATION ${SK_PACKAGE_DIR})

if(SK_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(tests/install)
  if(SK_PYTHON_BUILT)
    add_subdirectory(tests/python)
  endif()
endif()
if(SK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SK_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
