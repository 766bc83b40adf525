// Gravity of the Earth (or any body) from spherical harmonics: the coefficient model and its file
// readers (gravity_model.hpp) and the evaluator of acceleration and gradient
// (gravity_harmonics.hpp).
#pragma once

#include "sk/env/gravity_harmonics.hpp"
#include "sk/env/gravity_model.hpp"
