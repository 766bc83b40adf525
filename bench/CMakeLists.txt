find_package(benchmark REQUIRED)
# One Google Benchmark program per file; results are recorded in docs/PERFORMANCE.md.
file(GLOB bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
sk_all_modules(mods)
foreach(src IN LISTS bench_srcs)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE ${mods} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(bench_${name} PRIVATE SK_SHARED_DATA_DIR="${SK_SHARED_DATA_DIR}"
                                                    SK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# issue #13 (dalaw): bench_da_control compiles the generated C feedback law at run time.
find_program(SK_C_COMPILER NAMES cc gcc clang)
if(SK_C_COMPILER)
  target_compile_definitions(bench_da_control PRIVATE SK_C_COMPILER="${SK_C_COMPILER}")
endif()
target_link_libraries(bench_da_control PRIVATE ${CMAKE_DL_LIBS})
