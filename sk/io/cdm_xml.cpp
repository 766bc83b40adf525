// XML front end of the CDM reader and the XML writer (CCSDS 505.0-B NDM/XML, CDM schema 1.0).
#include <fmt/core.h>

#include <set>
#include <string>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/io/cdm.hpp"
#include "sk/io/cdm_detail.hpp"
#include "sk/io/xml.hpp"

namespace sk::io {
namespace {

std::string trim(std::string_view s) {
  const std::size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string_view::npos) return {};
  const std::size_t b = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(a, b - a + 1));
}

const std::set<std::string>& containers() {
  static const std::set<std::string> c = {"header", "body", "relativeMetadataData", "relativeStateVector",
                                          "segment", "metadata", "data", "odParameters",
                                          "additionalParameters", "stateVector", "covarianceMatrix"};
  return c;
}

void flatten(const XmlElement& e, const std::string& file, std::vector<cdm_detail::Item>& items) {
  for (const XmlElement& child : e.children) {
    if (containers().count(child.name)) {
      flatten(child, file, items);
      continue;
    }
    if (!child.children.empty()) {
      throw InputError(file, child.line, child.name, "unexpected nested element <" + child.children.front().name + ">");
    }
    cdm_detail::Item it;
    it.keyword = child.name;
    it.value = trim(child.text);
    it.line = child.line;
    it.container = e.name;
    if (const std::string* u = child.attribute("units")) {
      it.units = trim(*u);
      it.has_units = true;
    }
    if (it.keyword == "COMMENT") it.container.clear();
    items.push_back(it);
  }
}

void write_fields(std::string& out, const conjunction::CdmBlock& b, bool relative_state_only,
                  bool skip_relative_state) {
  for (const auto& f : b.fields) {
    const auto* kw = cdm_detail::find_keyword(f.keyword);
    const bool rs = kw && kw->relative_state;
    if ((relative_state_only && !rs) || (skip_relative_state && rs)) continue;
    const std::string units = kw && !kw->units.empty() ? kw->units : f.units;
    out += "<" + f.keyword;
    if (!units.empty()) out += " units=\"" + xml_escape(units) + "\"";
    out += ">" + xml_escape(f.value) + "</" + f.keyword + ">\n";
  }
}

void write_comments(std::string& out, const conjunction::CdmBlock& b) {
  for (const auto& c : b.comments) out += "<COMMENT>" + xml_escape(c) + "</COMMENT>\n";
}

void write_simple(std::string& out, const char* tag, const conjunction::CdmBlock& b) {
  if (b.fields.empty() && b.comments.empty()) return;
  out += fmt::format("<{}>\n", tag);
  write_comments(out, b);
  write_fields(out, b, false, false);
  out += fmt::format("</{}>\n", tag);
}

}  // namespace

conjunction::Cdm read_cdm_xml(std::string_view text, const std::string& file) {
  const XmlElement root = parse_xml(text, file);
  if (root.name != "cdm") throw InputError(file, root.line, root.name, "root element must be <cdm>");
  std::vector<cdm_detail::Item> items;
  // The version is an attribute of <cdm> in NDM/XML; present it as the KVN keyword.
  if (const std::string* v = root.attribute("version")) {
    items.push_back({"CCSDS_CDM_VERS", *v, "", false, root.line, "header"});
  }
  flatten(root, file, items);
  return cdm_detail::build(items, file, true);
}

std::string write_cdm_xml(const conjunction::Cdm& cdm) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  const std::string version = cdm.header.value_or("CCSDS_CDM_VERS", "1.0");
  out += "<cdm xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://sanaregistry.org/r/ndmxml/ndmxml-1.0-master.xsd\" "
         "id=\"CCSDS_CDM_VERS\" version=\"" + xml_escape(version) + "\">\n";
  conjunction::CdmBlock header = cdm.header;
  std::erase_if(header.fields, [](const conjunction::CdmField& f) { return f.keyword == "CCSDS_CDM_VERS"; });
  write_simple(out, "header", header);
  out += "<body>\n<relativeMetadataData>\n";
  write_comments(out, cdm.relative);
  // Keywords before the relative state vector, the vector, then the rest (schema order).
  bool state_written = false;
  for (const auto& f : cdm.relative.fields) {
    const auto* kw = cdm_detail::find_keyword(f.keyword);
    if (kw && kw->relative_state) {
      if (!state_written) {
        out += "<relativeStateVector>\n";
        write_fields(out, cdm.relative, true, false);
        out += "</relativeStateVector>\n";
        state_written = true;
      }
      continue;
    }
    conjunction::CdmBlock one;
    one.fields.push_back(f);
    write_fields(out, one, false, false);
  }
  out += "</relativeMetadataData>\n";
  for (const auto& o : cdm.objects) {
    out += "<segment>\n";
    write_simple(out, "metadata", o.metadata);
    out += "<data>\n";
    write_simple(out, "odParameters", o.od_parameters);
    write_simple(out, "additionalParameters", o.additional_parameters);
    write_simple(out, "stateVector", o.state_vector);
    write_simple(out, "covarianceMatrix", o.covariance);
    out += "</data>\n</segment>\n";
  }
  out += "</body>\n</cdm>\n";
  return out;
}

}  // namespace sk::io
