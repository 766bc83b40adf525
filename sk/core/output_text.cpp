#include "sk/core/output_text.hpp"

#include <cctype>

namespace sk {

std::string csv_field(std::string_view value) {
  if (value.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(value);
  std::string quoted = "\"";
  for (const char c : value) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string file_name_token(std::string_view value, std::size_t max_bytes, std::string_view fallback) {
  if (value.empty()) return std::string(fallback);
  std::string token;
  for (const char c : value.substr(0, max_bytes))
    token += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return token;
}

}  // namespace sk
