#include "sk/orbit/errors.hpp"

#include "sk/core/error.hpp"

namespace sk::orbit {

void throw_input_error(const std::string& key, const std::string& message) {
  throw InputError(std::string(), 0, key, message);
}

}  // namespace sk::orbit
