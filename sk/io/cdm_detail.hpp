// Internal to the CDM reader/writer: the keyword table of CCSDS 508.0-B-1 and the block builder
// shared by the KVN and XML front ends.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sk/conjunction/cdm.hpp"

namespace sk::io::cdm_detail {

enum class Section { header, relative, metadata, od_parameters, additional_parameters, state_vector, covariance };
enum class Kind { text, number, integer, time };

struct Keyword {
  std::string name;
  Section section;
  Kind kind;
  std::string units;  // expected units (empty: none)
  bool relative_state = false;  // XML: inside <relativeStateVector>
};

const Keyword* find_keyword(std::string_view name);
// "CR_R", "CT_R", …; row, col ∈ [0, 9) in the order R T N RDOT TDOT NDOT DRG SRP THR, col ≤ row.
std::string covariance_keyword(int row, int col);
std::string covariance_units(int row, int col);
const std::vector<Keyword>& keywords();
// The XML element that holds the keywords of a section.
std::string_view xml_container(Section s, bool relative_state = false);

// One keyword = value [units] occurrence, or a COMMENT (keyword "COMMENT", value = text).
struct Item {
  std::string keyword;
  std::string value;
  std::string units;
  bool has_units = false;
  int line = 0;
  std::string container;  // XML parent element, empty for KVN
};

conjunction::Cdm build(const std::vector<Item>& items, const std::string& file, bool xml);

}  // namespace sk::io::cdm_detail
