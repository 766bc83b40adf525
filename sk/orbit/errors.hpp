// Error reporting of sk/orbit: bad arguments become sk::InputError naming the offending quantity
// (the key); there is no file or line for a function argument. Out of line so that the message
// formatting of sk::InputError is compiled once (it also sidesteps GCC 12's false -Wrestrict on the
// inlined std::string concatenation, GCC bug 105651).
#pragma once

#include <string>

namespace sk::orbit {

[[noreturn]] void throw_input_error(const std::string& key, const std::string& message);

}  // namespace sk::orbit
