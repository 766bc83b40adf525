#include "sk/io/catalogue.hpp"

#include <fmt/core.h>

#include <filesystem>

#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/core/input_file.hpp"
#include "sk/io/oem.hpp"
#include "sk/io/omm.hpp"
#include "sk/io/tle.hpp"

namespace sk::io {
namespace {

namespace fs = std::filesystem;

enum class FileKind { tle, omm, oem };

FileKind kind_of(const std::string& path, const std::string& text) {
  const std::size_t p = text.find_first_not_of(" \t\r\n");
  if (p == std::string::npos) throw InputError(path + ": the file is empty");
  if (text.compare(p, 14, "CCSDS_OEM_VERS") == 0) return FileKind::oem;
  if (text.compare(p, 14, "CCSDS_OMM_VERS") == 0 || text[p] == '<') return FileKind::omm;
  return FileKind::tle;
}

std::vector<conjunction::CatalogueObject> read_ephemeris(const std::string& path, const std::optional<CatalogueSpan>& span) {
  const Oem oem = read_oem(path);
  std::vector<conjunction::CatalogueObject> out;
  for (std::size_t k = 0; k < oem.segments.size(); ++k) {
    const OemSegment& seg = oem.segments[k];
    const Frame frame = parse_frame(seg.metadata.ref_frame);
    std::vector<conjunction::EphemerisSample> samples;
    samples.reserve(seg.states.size());
    for (const OemStateLine& s : seg.states) {
      conjunction::EphemerisSample e;
      e.epoch = s.epoch;
      e.state = frame == Frame::GCRF ? s.state : transform_state(s.state, frame, Frame::GCRF, s.epoch);
      if (s.acceleration && frame == Frame::GCRF) {
        e.has_acceleration = true;
        e.acceleration = *s.acceleration;
      }
      samples.push_back(e);
    }
    conjunction::CatalogueObject l;
    l.source = path;
    l.object.name = seg.metadata.object_name;
    l.object.id = seg.metadata.object_id;
    try {
      l.object.trajectory = std::make_shared<conjunction::EphemerisTrajectory>(conjunction::ephemeris_from_samples(samples));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: segment {} ({}): {}", path, k + 1, printable(seg.metadata.object_name, 80), e.what()));
    }
    for (const OemCovariance& c : seg.covariances)
      l.covariances.push_back({c.epoch, c.ref_frame.empty() ? seg.metadata.ref_frame : c.ref_frame, c.covariance});
    if (span && span->require_coverage && (l.object.trajectory->start() > span->start || l.object.trajectory->end() < span->end))
      throw InputError(fmt::format("{}: segment {} ({}) covers {} to {}, not the whole screening span {} to {}", path,
                                   k + 1, printable(seg.metadata.object_name, 80),
                                   l.object.trajectory->start().to_iso(), l.object.trajectory->end().to_iso(),
                                   span->start.to_iso(), span->end.to_iso()));
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace

std::vector<conjunction::CatalogueObject> read_catalogue_file(const std::string& path,
                                                              const std::optional<CatalogueSpan>& span) {
  std::error_code ec;
  std::string file = path;
  if (fs::is_directory(path, ec)) {
    file = (fs::path(path) / "ephemeris.oem").string();
    if (!fs::is_regular_file(file, ec))
      throw InputError(path + ": a directory without ephemeris.oem (not a results directory of stationkeep run)");
  }
  const std::string text = read_text_file(file, max_omm_bytes, "TLE, OMM or OEM");
  const FileKind kind = kind_of(file, text);
  if (kind == FileKind::oem) return read_ephemeris(file, span);
  std::vector<TleElements> sets;
  if (kind == FileKind::tle) {
    sets = parse_tle_text(text, file);
  } else {
    for (const OmmMessage& m : parse_omm(text, file)) sets.push_back(m.elements);
  }
  if (sets.empty()) throw InputError(file + ": no element set in the file");
  std::vector<conjunction::CatalogueObject> out;
  out.reserve(sets.size());
  for (const TleElements& e : sets) {
    conjunction::CatalogueObject l;
    l.source = file;
    l.elements = e;
    l.object.name = e.name;
    l.object.id = std::to_string(e.catalog_number);
    if (span) l.object.trajectory = std::make_shared<conjunction::Sgp4Trajectory>(e, span->rotation, span->start, span->end);
    out.push_back(std::move(l));
  }
  return out;
}

TleElements read_element_set(const std::string& path, bool omm, int catalogue_number, std::string_view choice) {
  std::vector<TleElements> sets;
  if (!omm) {
    sets = read_tle_file(path);
  } else {
    for (auto& m : read_omm_file(path)) sets.push_back(std::move(m.elements));
  }
  if (catalogue_number < 0) {
    if (sets.size() != 1)
      throw InputError(path, 0, "", fmt::format("the file holds {} element sets: choose one with {}", sets.size(), choice));
    return sets.front();
  }
  for (const auto& t : sets)
    if (t.catalog_number == catalogue_number) return t;
  throw InputError(path, 0, "", fmt::format("no element set of object {} in the file", catalogue_number));
}

}  // namespace sk::io
