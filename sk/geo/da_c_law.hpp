// The order-k correction map of one cycle as a feedback law to fly (Carcano 2022 §3.3.2, eq. 3.15 and
// §3.4: "the polynomial map can be evaluated on board"): the initial costates λ0 of the
// energy-optimal arc as a polynomial of the start deviation δx0 = x_C − x_n and the target deviation
// δx_f = x_T − x̄_f (sk/geo/da_eop_map.hpp), written out as one standalone C99 source file — plain
// arrays of the used monomials (each the product of a lower one and one variable, evaluated in
// degree order) and of their coefficients, no dependency beyond the C language, no allocation.
// The generated function evaluates the map as the library's EopMap does (eop_costate_from_map).
#pragma once

#include <string>
#include <string_view>

#include "sk/geo/da_eop_map.hpp"

namespace sk::geo {

struct CLawOptions {
  std::string function_name = "sk_da_costate_law";  // a C identifier; also prefixes the data arrays
  std::string description;  // free text copied into the file's leading comment (e.g. the scenario)
};

// The C source of the law of `map`:
//   void <function_name>(const double start[6], const double target[6], double costate[6]);
// start and target in the model's units (r/L, λ, φ in rad, ṙ, λ̇, φ̇ in L/T, rad/T; the units and the
// arc are listed in the file's comment), costate = λ0 (its last three components give u = −Bᵀλ).
// Throws InputError for a function name that is not a C identifier or an empty map.
std::string eop_map_c_source(const EopMap& map, const SeedModel& model, const CLawOptions& options = {});

}  // namespace sk::geo
