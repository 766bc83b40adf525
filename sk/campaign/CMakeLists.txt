# Campaigns (issue #19): Monte Carlo runs and parameter sweeps over a base scenario, a thread pool,
# an SQLite results store (Debian libsqlite3-dev) and, when Open MPI is installed (libopenmpi-dev;
# both in scripts/setup.sh), distribution across MPI ranks. SK_WITH_MPI=OFF builds without MPI.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
sk_module(campaign DEPS sk_io sk_sim PRIVATE_DEPS tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt SQLite::SQLite3 Threads::Threads)
option(SK_WITH_MPI "Build the MPI campaign runner when MPI is found" ON)
if(SK_WITH_MPI)
  find_package(MPI COMPONENTS CXX)  # the C API through the CXX component (the project enables C++ only)
endif()
if(SK_WITH_MPI AND MPI_CXX_FOUND)
  target_link_libraries(sk_campaign PRIVATE MPI::MPI_CXX)
  set_source_files_properties(mpi.cpp PROPERTIES COMPILE_DEFINITIONS SK_HAVE_MPI=1)
  set(SK_CAMPAIGN_MPI ON CACHE INTERNAL "the campaign runner has MPI")
  message(STATUS "campaign: MPI found (${MPI_CXX_LIB_NAMES}); stationkeep campaign runs under mpirun")
else()
  set(SK_CAMPAIGN_MPI OFF CACHE INTERNAL "the campaign runner has MPI")
  message(STATUS "campaign: no MPI (libopenmpi-dev); stationkeep campaign runs on one machine only")
endif()
