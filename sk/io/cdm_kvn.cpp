// KVN front end of the CDM reader and the KVN writer (CCSDS 508.0-B-1 §4, keyword = value [units]).
#include <fmt/core.h>

#include <string>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/io/cdm.hpp"
#include "sk/io/cdm_detail.hpp"

namespace sk::io {
namespace {

std::string trim(std::string_view s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const std::size_t b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

void write_block(std::string& out, const conjunction::CdmBlock& b, bool comments_first = true) {
  auto line = [&out](const conjunction::CdmField& f) {
    const auto* kw = cdm_detail::find_keyword(f.keyword);
    const std::string units = kw && !kw->units.empty() ? kw->units : f.units;
    out += fmt::format("{:<36} = {}", f.keyword, f.value);
    if (!units.empty()) out += fmt::format(" [{}]", units);
    out += '\n';
  };
  if (comments_first) {
    for (const auto& c : b.comments) out += "COMMENT " + c + '\n';
  }
  for (const auto& f : b.fields) line(f);
}

}  // namespace

conjunction::Cdm read_cdm_kvn(std::string_view text, const std::string& file) {
  std::vector<cdm_detail::Item> items;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view raw = text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty()) continue;
    cdm_detail::Item it;
    it.line = line_no;
    if (line.rfind("COMMENT", 0) == 0 && (line.size() == 7 || line[7] == ' ' || line[7] == '\t' || line[7] == '=')) {
      it.keyword = "COMMENT";
      it.value = trim(std::string_view(line).substr(7));
      items.push_back(it);
      continue;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) {
      throw InputError(file, line_no, trim(line.substr(0, line.find(' '))), "expected KEYWORD = value");
    }
    it.keyword = trim(std::string_view(line).substr(0, eq));
    std::string value = trim(std::string_view(line).substr(eq + 1));
    if (!value.empty() && value.back() == ']') {
      const std::size_t open = value.rfind('[');
      if (open == std::string::npos) throw InputError(file, line_no, it.keyword, "unbalanced units bracket");
      it.units = trim(std::string_view(value).substr(open + 1, value.size() - open - 2));
      it.has_units = true;
      value = trim(std::string_view(value).substr(0, open));
    }
    it.value = value;
    items.push_back(it);
  }
  return cdm_detail::build(items, file, false);
}

std::string write_cdm_kvn(const conjunction::Cdm& cdm) {
  std::string out;
  // CCSDS_CDM_VERS must be the first line; header comments follow it.
  conjunction::CdmBlock header = cdm.header;
  conjunction::CdmBlock version;
  if (!header.fields.empty() && header.fields.front().keyword == "CCSDS_CDM_VERS") {
    version.fields.push_back(header.fields.front());
    header.fields.erase(header.fields.begin());
  }
  write_block(out, version, false);
  write_block(out, header);
  write_block(out, cdm.relative);
  for (const auto& o : cdm.objects) {
    write_block(out, o.metadata);
    write_block(out, o.od_parameters);
    write_block(out, o.additional_parameters);
    write_block(out, o.state_vector);
    write_block(out, o.covariance);
  }
  return out;
}

}  // namespace sk::io
