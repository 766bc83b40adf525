// Shared helpers of the Python bindings (issue #18): conversions between sk value types and NumPy
// arrays, epochs as NumPy datetime64, and the registration functions of each binding unit. The
// bindings add no computation of their own: every number comes from the library call they wrap.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"

namespace sk::python {

namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A (n, 6) array (or one 6-vector, then n = 1 and `single` is set) as a list of states.
std::vector<Vec6d> states_from_array(const Array& a, const char* what, bool* single = nullptr);
// n states as an (n, 6) array, or a (6,) array when single.
py::array_t<double> array_from_states(const std::vector<Vec6d>& states, bool single = false);

// UTC calendar of an epoch as NumPy datetime64[us] (POSIX time: a leap second 23:59:60.x reads as
// the next minute's 00.x, as every POSIX clock shows it). For plotting; `t` arrays carry the exact
// elapsed SI seconds.
std::int64_t unix_microseconds_utc(const Epoch& epoch);
py::array datetime64_array(const std::vector<Epoch>& epochs);

// Epochs given as one Epoch or a sequence of Epochs; n = 0 accepts any length.
std::vector<Epoch> epochs_from_object(const py::object& o, std::size_t n, const char* what);

void bind_errors(py::module_& m);
void bind_time(py::module_& m);
void bind_orbit(py::module_& m);
void bind_scenario(py::module_& m);
void bind_run(py::module_& m);
void bind_ccsds(py::module_& m);
void bind_da(py::module_& m);
void bind_planners(py::module_& m);

}  // namespace sk::python
