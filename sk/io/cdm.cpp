#include "sk/io/cdm.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "sk/core/epoch.hpp"
#include "sk/core/error.hpp"
#include "sk/io/cdm_detail.hpp"

namespace sk::io {
namespace cdm_detail {
namespace {

std::vector<Keyword> make_keywords() {
  using S = Section;
  using K = Kind;
  std::vector<Keyword> k = {
      {"CCSDS_CDM_VERS", S::header, K::text, ""},
      {"CREATION_DATE", S::header, K::time, ""},
      {"ORIGINATOR", S::header, K::text, ""},
      {"MESSAGE_FOR", S::header, K::text, ""},
      {"MESSAGE_ID", S::header, K::text, ""},
      {"TCA", S::relative, K::time, ""},
      {"MISS_DISTANCE", S::relative, K::number, "m"},
      {"RELATIVE_SPEED", S::relative, K::number, "m/s"},
      {"RELATIVE_POSITION_R", S::relative, K::number, "m", true},
      {"RELATIVE_POSITION_T", S::relative, K::number, "m", true},
      {"RELATIVE_POSITION_N", S::relative, K::number, "m", true},
      {"RELATIVE_VELOCITY_R", S::relative, K::number, "m/s", true},
      {"RELATIVE_VELOCITY_T", S::relative, K::number, "m/s", true},
      {"RELATIVE_VELOCITY_N", S::relative, K::number, "m/s", true},
      {"START_SCREEN_PERIOD", S::relative, K::time, ""},
      {"STOP_SCREEN_PERIOD", S::relative, K::time, ""},
      {"SCREEN_VOLUME_FRAME", S::relative, K::text, ""},
      {"SCREEN_VOLUME_SHAPE", S::relative, K::text, ""},
      {"SCREEN_VOLUME_X", S::relative, K::number, "m"},
      {"SCREEN_VOLUME_Y", S::relative, K::number, "m"},
      {"SCREEN_VOLUME_Z", S::relative, K::number, "m"},
      {"SCREEN_ENTRY_TIME", S::relative, K::time, ""},
      {"SCREEN_EXIT_TIME", S::relative, K::time, ""},
      {"COLLISION_PROBABILITY", S::relative, K::number, ""},
      {"COLLISION_PROBABILITY_METHOD", S::relative, K::text, ""},
      {"OBJECT", S::metadata, K::text, ""},
      {"OBJECT_DESIGNATOR", S::metadata, K::text, ""},
      {"CATALOG_NAME", S::metadata, K::text, ""},
      {"OBJECT_NAME", S::metadata, K::text, ""},
      {"INTERNATIONAL_DESIGNATOR", S::metadata, K::text, ""},
      {"OBJECT_TYPE", S::metadata, K::text, ""},
      {"OPERATOR_CONTACT_POSITION", S::metadata, K::text, ""},
      {"OPERATOR_ORGANIZATION", S::metadata, K::text, ""},
      {"OPERATOR_PHONE", S::metadata, K::text, ""},
      {"OPERATOR_EMAIL", S::metadata, K::text, ""},
      {"EPHEMERIS_NAME", S::metadata, K::text, ""},
      {"COVARIANCE_METHOD", S::metadata, K::text, ""},
      {"MANEUVERABLE", S::metadata, K::text, ""},
      {"ORBIT_CENTER", S::metadata, K::text, ""},
      {"REF_FRAME", S::metadata, K::text, ""},
      {"GRAVITY_MODEL", S::metadata, K::text, ""},
      {"ATMOSPHERIC_MODEL", S::metadata, K::text, ""},
      {"N_BODY_PERTURBATIONS", S::metadata, K::text, ""},
      {"SOLAR_RAD_PRESSURE", S::metadata, K::text, ""},
      {"EARTH_TIDES", S::metadata, K::text, ""},
      {"INTRACK_THRUST", S::metadata, K::text, ""},
      {"TIME_LASTOB_START", S::od_parameters, K::time, ""},
      {"TIME_LASTOB_END", S::od_parameters, K::time, ""},
      {"RECOMMENDED_OD_SPAN", S::od_parameters, K::number, "d"},
      {"ACTUAL_OD_SPAN", S::od_parameters, K::number, "d"},
      {"OBS_AVAILABLE", S::od_parameters, K::integer, ""},
      {"OBS_USED", S::od_parameters, K::integer, ""},
      {"TRACKS_AVAILABLE", S::od_parameters, K::integer, ""},
      {"TRACKS_USED", S::od_parameters, K::integer, ""},
      {"RESIDUALS_ACCEPTED", S::od_parameters, K::number, "%"},
      {"WEIGHTED_RMS", S::od_parameters, K::number, ""},
      {"AREA_PC", S::additional_parameters, K::number, "m**2"},
      {"AREA_DRG", S::additional_parameters, K::number, "m**2"},
      {"AREA_SRP", S::additional_parameters, K::number, "m**2"},
      {"MASS", S::additional_parameters, K::number, "kg"},
      {"CD_AREA_OVER_MASS", S::additional_parameters, K::number, "m**2/kg"},
      {"CR_AREA_OVER_MASS", S::additional_parameters, K::number, "m**2/kg"},
      {"THRUST_ACCELERATION", S::additional_parameters, K::number, "m/s**2"},
      {"SEDR", S::additional_parameters, K::number, "W/kg"},
      {"X", S::state_vector, K::number, "km"},
      {"Y", S::state_vector, K::number, "km"},
      {"Z", S::state_vector, K::number, "km"},
      {"X_DOT", S::state_vector, K::number, "km/s"},
      {"Y_DOT", S::state_vector, K::number, "km/s"},
      {"Z_DOT", S::state_vector, K::number, "km/s"},
  };
  // Covariance: C<row>_<col> for col ≤ row in the order R, T, N, RDOT, TDOT, NDOT, DRG, SRP, THR;
  // units from the product of the two components' units (CCSDS 508.0-B-1 Table 3-5).
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j <= i; ++j) {
      k.push_back({covariance_keyword(i, j), S::covariance, K::number, covariance_units(i, j)});
    }
  }
  return k;
}

}  // namespace

std::string covariance_keyword(int row, int col) {
  static const char* names[9] = {"R", "T", "N", "RDOT", "TDOT", "NDOT", "DRG", "SRP", "THR"};
  return std::string("C") + names[row] + "_" + names[col];
}

std::string covariance_units(int row, int col) {
  // Component classes: 0 position (m), 1 velocity (m/s), 2 DRG/SRP (m²/kg), 3 THR (m/s²).
  auto cls = [](int i) { return i < 3 ? 0 : i < 6 ? 1 : i < 8 ? 2 : 3; };
  const int a = std::max(cls(row), cls(col)), b = std::min(cls(row), cls(col));
  static const char* table[4][4] = {
      {"m**2", "", "", ""},
      {"m**2/s", "m**2/s**2", "", ""},
      {"m**3/kg", "m**3/(kg*s)", "m**4/kg**2", ""},
      {"m**2/s**2", "m**2/s**3", "m**3/(kg*s**2)", "m**2/s**4"}};
  return table[a][b];
}

const std::vector<Keyword>& keywords() {
  static const std::vector<Keyword> table = make_keywords();
  return table;
}

const Keyword* find_keyword(std::string_view name) {
  for (const Keyword& k : keywords()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

std::string_view xml_container(Section s, bool relative_state) {
  switch (s) {
    case Section::header: return "header";
    case Section::relative: return relative_state ? "relativeStateVector" : "relativeMetadataData";
    case Section::metadata: return "metadata";
    case Section::od_parameters: return "odParameters";
    case Section::additional_parameters: return "additionalParameters";
    case Section::state_vector: return "stateVector";
    case Section::covariance: return "covarianceMatrix";
  }
  return "";
}

namespace {

bool iequal(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

double parse_number(const Item& it, const std::string& file) {
  const std::string& s = it.value;
  if (iequal(s, "nan")) return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  const char* begin = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(begin, s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
    throw InputError(file, it.line, it.keyword, "value '" + s + "' is not a number");
  }
  return v;
}

conjunction::CdmBlock& block_of(conjunction::CdmObject& o, Section s) {
  switch (s) {
    case Section::metadata: return o.metadata;
    case Section::od_parameters: return o.od_parameters;
    case Section::additional_parameters: return o.additional_parameters;
    case Section::state_vector: return o.state_vector;
    default: return o.covariance;
  }
}

void require(const conjunction::CdmBlock& b, std::initializer_list<const char*> names,
             const std::string& file, int line, const std::string& where) {
  for (const char* n : names) {
    if (!b.find(n)) throw InputError(file, line, n, "obligatory keyword missing in " + where);
  }
}

}  // namespace

conjunction::Cdm build(const std::vector<Item>& items, const std::string& file, bool xml) {
  conjunction::Cdm cdm;
  cdm.source = file;
  int objects_seen = 0;
  int phase = 0;  // 0 header, 1 relative, 2 objects
  int relative_line = 0;
  std::vector<std::string> pending_comments;
  conjunction::CdmBlock* last_block = &cdm.header;
  static const std::regex hbr_comment(R"(^\s*HBR\s*=\s*([-+0-9.eE]+)\s*(\[\s*(\w+)\s*\])?)",
                                      std::regex::icase);

  for (const Item& it : items) {
    if (it.keyword == "COMMENT") {
      std::smatch m;
      if (std::regex_search(it.value, m, hbr_comment)) {
        double scale = 1.0;
        if (m[3].matched) {
          if (iequal(m[3].str(), "km")) scale = 1e3;
          else if (!iequal(m[3].str(), "m")) throw InputError(file, it.line, "COMMENT HBR", "units must be m or km");
        }
        try {
          cdm.hard_body_radius_m = std::stod(m[1].str()) * scale;
        } catch (const std::exception&) {
          throw InputError(file, it.line, "COMMENT HBR", "value is not a number");
        }
      }
      pending_comments.push_back(it.value);
      continue;
    }
    const Keyword* kw = find_keyword(it.keyword);
    if (!kw) throw InputError(file, it.line, it.keyword, "not a CDM keyword (CCSDS 508.0-B-1)");
    if (xml && it.container != xml_container(kw->section, kw->relative_state)) {
      throw InputError(file, it.line, it.keyword,
                       fmt::format("element belongs in <{}>, found in <{}>",
                                   xml_container(kw->section, kw->relative_state), it.container));
    }
    conjunction::CdmBlock* block = nullptr;
    if (kw->section == Section::header) {
      if (phase > 0) throw InputError(file, it.line, it.keyword, "header keyword after the header");
      block = &cdm.header;
    } else if (kw->section == Section::relative) {
      if (phase > 1) throw InputError(file, it.line, it.keyword, "relative metadata keyword inside an object");
      if (phase == 0) relative_line = it.line;
      phase = 1;
      block = &cdm.relative;
    } else {
      if (it.keyword == "OBJECT") {
        if (objects_seen == 2) throw InputError(file, it.line, it.keyword, "more than two objects");
        const std::string expected = objects_seen == 0 ? "OBJECT1" : "OBJECT2";
        if (it.value != expected) {
          throw InputError(file, it.line, it.keyword, "expected " + expected + ", found '" + it.value + "'");
        }
        ++objects_seen;
        phase = 2;
        cdm.objects[objects_seen - 1].line = it.line;
      } else if (objects_seen == 0) {
        throw InputError(file, it.line, it.keyword, "object keyword before OBJECT = OBJECT1");
      }
      block = &block_of(cdm.objects[objects_seen - 1], kw->section);
    }
    if (block->find(it.keyword)) throw InputError(file, it.line, it.keyword, "keyword repeated");
    // Value and units.
    if (it.value.empty() && it.keyword != "COLLISION_PROBABILITY_METHOD") {
      throw InputError(file, it.line, it.keyword, "empty value");
    }
    if (it.has_units && !iequal(it.units, kw->units)) {
      throw InputError(file, it.line, it.keyword,
                       kw->units.empty() ? "takes no units, found [" + it.units + "]"
                                         : "units [" + it.units + "], expected [" + kw->units + "]");
    }
    switch (kw->kind) {
      case Kind::number: parse_number(it, file); break;
      case Kind::integer: {
        int v = 0;
        const auto [ptr, ec] = std::from_chars(it.value.data(), it.value.data() + it.value.size(), v);
        if (ec != std::errc() || ptr != it.value.data() + it.value.size()) {
          throw InputError(file, it.line, it.keyword, "value '" + it.value + "' is not an integer");
        }
        break;
      }
      case Kind::time:
        try {
          (void)Epoch::parse(it.value, TimeScale::UTC);
        } catch (const std::exception& e) {
          throw InputError(file, it.line, it.keyword, "bad time '" + it.value + "': " + e.what());
        }
        break;
      case Kind::text: break;
    }
    // Comments go to the block of the keyword that follows them.
    for (auto& c : pending_comments) block->comments.push_back(std::move(c));
    pending_comments.clear();
    block->fields.push_back({it.keyword, it.value, it.units, it.line});
    last_block = block;
  }
  for (auto& c : pending_comments) last_block->comments.push_back(std::move(c));

  // Obligatory content.
  require(cdm.header, {"CCSDS_CDM_VERS", "CREATION_DATE", "ORIGINATOR", "MESSAGE_ID"}, file, 1,
          "the header");
  const int rel_line = relative_line > 0 ? relative_line : 1;
  require(cdm.relative, {"TCA", "MISS_DISTANCE"}, file, rel_line, "the relative metadata");
  if (objects_seen < 2) {
    throw InputError(file, objects_seen == 0 ? rel_line : cdm.objects[0].line, "OBJECT",
                     objects_seen == 0 ? "no object in the message" : "OBJECT2 missing");
  }
  auto number_of = [&](const conjunction::CdmBlock& b, const char* key) {
    const conjunction::CdmField* f = b.find(key);
    Item it{key, f->value, f->units, true, f->line, ""};
    return parse_number(it, file);
  };
  cdm.miss_distance_m = number_of(cdm.relative, "MISS_DISTANCE");
  if (cdm.relative.find("RELATIVE_SPEED")) cdm.relative_speed_mps = number_of(cdm.relative, "RELATIVE_SPEED");
  if (cdm.relative.find("COLLISION_PROBABILITY")) {
    cdm.collision_probability = number_of(cdm.relative, "COLLISION_PROBABILITY");
  }
  auto vec3 = [&](const char* a, const char* b, const char* c) -> std::optional<Vec3d> {
    if (!cdm.relative.find(a) && !cdm.relative.find(b) && !cdm.relative.find(c)) return std::nullopt;
    require(cdm.relative, {a, b, c}, file, rel_line, "the relative state vector");
    return Vec3d(number_of(cdm.relative, a), number_of(cdm.relative, b), number_of(cdm.relative, c));
  };
  cdm.relative_position_rtn_m = vec3("RELATIVE_POSITION_R", "RELATIVE_POSITION_T", "RELATIVE_POSITION_N");
  cdm.relative_velocity_rtn_mps = vec3("RELATIVE_VELOCITY_R", "RELATIVE_VELOCITY_T", "RELATIVE_VELOCITY_N");

  for (int n = 0; n < 2; ++n) {
    conjunction::CdmObject& o = cdm.objects[n];
    const std::string where = n == 0 ? "OBJECT1" : "OBJECT2";
    require(o.metadata, {"OBJECT", "OBJECT_DESIGNATOR", "CATALOG_NAME", "OBJECT_NAME",
                         "INTERNATIONAL_DESIGNATOR", "EPHEMERIS_NAME", "COVARIANCE_METHOD",
                         "MANEUVERABLE", "REF_FRAME"},
            file, o.line, where + " metadata");
    require(o.state_vector, {"X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"}, file, o.line,
            where + " state vector");
    const char* sv[6] = {"X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"};
    for (int i = 0; i < 6; ++i) o.state_km(i) = number_of(o.state_vector, sv[i]);
    // The 6×6 block is obligatory; rows 7–9 (DRG, SRP, THR) are optional but complete when given.
    int dimension = 6;
    for (int i = 6; i < 9; ++i) {
      if (o.covariance.find(covariance_keyword(i, 0))) dimension = i + 1;
    }
    for (int i = 0; i < dimension; ++i) {
      for (int j = 0; j <= i; ++j) {
        const std::string key = covariance_keyword(i, j);
        if (!o.covariance.find(key)) {
          throw InputError(file, o.line, key, "covariance entry missing in " + where);
        }
        const double v = number_of(o.covariance, key.c_str());
        o.covariance_rtn(i, j) = v;
        o.covariance_rtn(j, i) = v;
      }
    }
    o.covariance_dimension = dimension;
  }
  return cdm;
}

}  // namespace cdm_detail

conjunction::Cdm read_cdm_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<') return read_cdm_xml(text, path);
  return read_cdm_kvn(text, path);
}

}  // namespace sk::io
