#include "sk/conjunction/cdm.hpp"

#include <charconv>

namespace sk::conjunction {

const CdmField* CdmBlock::find(std::string_view keyword) const {
  for (const CdmField& f : fields) {
    if (f.keyword == keyword) return &f;
  }
  return nullptr;
}

std::string CdmBlock::value_or(std::string_view keyword, std::string fallback) const {
  const CdmField* f = find(keyword);
  return f ? f->value : fallback;
}

std::optional<double> CdmObject::area_pc_m2() const {
  const CdmField* f = additional_parameters.find("AREA_PC");
  if (!f) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(f->value.data(), f->value.data() + f->value.size(), v);
  if (ec != std::errc() || ptr != f->value.data() + f->value.size()) return std::nullopt;
  return v;
}

}  // namespace sk::conjunction
