find_package(GTest REQUIRED)

# Unit tests: one executable per module folder tests/unit/<module>/, one file per feature.
file(GLOB unit_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/unit/*")
foreach(dir IN LISTS unit_dirs)
  if(IS_DIRECTORY "${dir}")
    get_filename_component(mod "${dir}" NAME)
    file(GLOB srcs CONFIGURE_DEPENDS "${dir}/*.cpp")
    if(srcs)
      sk_test_executable(unit_${mod} LABELS unit SOURCES ${srcs})
    endif()
  endif()
endforeach()

# Validation tests: one executable per file; files ending in _slow.cpp also carry the label "slow".
file(GLOB val_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp")
foreach(src IN LISTS val_srcs)
  get_filename_component(name "${src}" NAME_WE)
  set(labels validation)
  if(name MATCHES "_slow$")
    list(APPEND labels slow)
  endif()
  sk_test_executable(validation_${name} LABELS ${labels} SOURCES ${src})
endforeach()

# The command-line tool end to end.
add_test(NAME cli.version COMMAND stationkeep --version)
set_tests_properties(cli.version PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "stationkeep ${PROJECT_VERSION}")
add_test(NAME cli.help COMMAND stationkeep --help)
set_tests_properties(cli.help PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "conjunction")
