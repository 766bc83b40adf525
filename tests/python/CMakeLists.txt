# The Python bindings' tests (pytest, Debian python3-pytest), run from CTest with the package of the
# build tree on PYTHONPATH. Each binding is compared with the C++ result of the same call: the
# numbers of reference_values (the library called from C++) and the files of the stationkeep CLI.
add_executable(python_reference_values reference_values.cpp)
sk_all_modules(python_reference_modules)
target_link_libraries(python_reference_values PRIVATE ${python_reference_modules} nlohmann_json::nlohmann_json)
target_compile_definitions(python_reference_values PRIVATE SK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(sk_python_test_env
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "SK_CLI=$<TARGET_FILE:stationkeep>"
    "SK_REFERENCE_VALUES=$<TARGET_FILE:python_reference_values>"
    "SK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "SK_SHARED_DATA_DIR=${SK_SHARED_DATA_DIR}"
    "SK_CMAKE=${CMAKE_COMMAND}"
    "SK_BUILD_DIR=${PROJECT_BINARY_DIR}"
    "MPLBACKEND=Agg")
file(GLOB sk_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test_file IN LISTS sk_python_tests)
  get_filename_component(name ${test_file} NAME_WE)
  # -p no:cacheprovider: no .pytest_cache written into the source tree; --basetemp: a temporary
  # directory of its own per test file (pytest's shared one is cleaned by whichever session runs, and
  # CTest runs these in parallel).
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp-${name}
                   ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS "python;unit" ENVIRONMENT "${sk_python_test_env}")
endforeach()

# The notebook-style example: the default year from Python, plotted to a PNG (matplotlib, Agg).
add_test(NAME python.example.geo_year
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/geo_year.py
                 ${CMAKE_CURRENT_BINARY_DIR}/geo_year.png
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.example.geo_year PROPERTIES LABELS "python;unit" ENVIRONMENT "${sk_python_test_env}")
