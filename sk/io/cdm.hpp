// Reader and writer of CCSDS Conjunction Data Messages (CCSDS 508.0-B-1), KVN and XML. Every
// keyword is checked against the standard's list, its block and its units; obligatory keywords,
// the state vector and the 6×6 covariance of both objects must be present. Errors name the file,
// the line and the keyword (sk::InputError). COMMENT lines and NaN values are accepted.
#pragma once

#include <string>
#include <string_view>

#include "sk/conjunction/cdm.hpp"

namespace sk::io {

conjunction::Cdm read_cdm_kvn(std::string_view text, const std::string& file = "<kvn>");
conjunction::Cdm read_cdm_xml(std::string_view text, const std::string& file = "<xml>");
// Reads a file, KVN or XML by its first non-blank character ('<' for XML).
conjunction::Cdm read_cdm_file(const std::string& path);

std::string write_cdm_kvn(const conjunction::Cdm& cdm);
std::string write_cdm_xml(const conjunction::Cdm& cdm);

}  // namespace sk::io
