# Shared build settings and the small helpers every module uses.

add_library(sk_options INTERFACE)
target_compile_features(sk_options INTERFACE cxx_std_20)
target_compile_options(sk_options INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${SK_WERROR}>:-Werror>)
target_include_directories(sk_options INTERFACE ${PROJECT_SOURCE_DIR})
# GCC 12 at -O2/-O3 reports spurious -Wrestrict warnings inside libstdc++ for `"literal" + std::string`
# (GCC bug 105651, fixed in GCC 13); silence that one warning there only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(sk_options INTERFACE -Wno-restrict)
endif()

# sk_module(<name> DEPS <targets...>): a library sk_<name> (alias sk::<name>) from every .cpp in the
# calling folder; header-only when there is none.
function(sk_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  if(srcs)
    add_library(sk_${name} STATIC ${srcs})
    target_link_libraries(sk_${name} PUBLIC sk_options ${M_DEPS})
  else()
    add_library(sk_${name} INTERFACE)
    target_link_libraries(sk_${name} INTERFACE sk_options ${M_DEPS})
  endif()
  add_library(sk::${name} ALIAS sk_${name})
  set_property(GLOBAL APPEND PROPERTY SK_MODULES sk_${name})
endfunction()

# All module libraries defined so far, for executables that use the whole library.
function(sk_all_modules out)
  get_property(mods GLOBAL PROPERTY SK_MODULES)
  set(${out} ${mods} PARENT_SCOPE)
endfunction()

# sk_test_executable(<target> <label...> SOURCES <files...>): one GoogleTest executable whose tests
# carry the given CTest labels.
function(sk_test_executable target)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES" ${ARGN})
  add_executable(${target} ${T_SOURCES})
  sk_all_modules(mods)
  target_link_libraries(${target} PRIVATE ${mods} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE SK_SHARED_DATA_DIR="${SK_SHARED_DATA_DIR}"
                                               SK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  # Labels are set by a CTest include file that runs after the discovered tests are added:
  # gtest_discover_tests(PROPERTIES LABELS a;b) keeps only the first label of a list.
  set(label_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
  file(WRITE "${label_file}"
       "if(DEFINED ${target}_TESTS)\n"
       "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_file}")
endfunction()
