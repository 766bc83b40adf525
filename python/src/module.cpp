// The compiled part of the Python package `stationkeep` (stationkeep/_core): see
// python/stationkeep/__init__.py for what the package exposes and docs/python.md for a tour.
#include "common.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "stationkeep: satellite station keeping and collision avoidance (C++ core)";
  sk::python::bind_errors(m);
  sk::python::bind_time(m);
  sk::python::bind_orbit(m);
  sk::python::bind_scenario(m);
  sk::python::bind_run(m);
  sk::python::bind_ccsds(m);
  sk::python::bind_da(m);
  sk::python::bind_planners(m);
}
