// Text put into output files: a value as one CSV field (RFC 4180 quoting) and a value as a safe
// piece of a file name. Shared by the results directory of `stationkeep run`, `conjunction screen`
// and the campaign summaries, so that a name with a comma or a slash is written the same way
// everywhere.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sk {

// `value` as one CSV field (RFC 4180 §2.6–2.7): unchanged when it holds no comma, double quote,
// CR or LF; otherwise in double quotes with each double quote doubled.
std::string csv_field(std::string_view value);

// `value` made a safe part of a file name: letters, digits, '-' and '_' kept, every other byte
// '_', cut to `max_bytes`; `fallback` when `value` is empty. ("2023-001A/B" → "2023-001A_B".)
std::string file_name_token(std::string_view value, std::size_t max_bytes = 40, std::string_view fallback = "object");

}  // namespace sk
