// CCSDS messages and conjunction assessment: read_cdm (KVN or XML, sk/io/cdm.hpp), assess(cdm,
// methods=[...]) (sk/conjunction/assess.hpp, every Pc method of the library), read_oem / write_oem /
// format_oem (CCSDS 502.0-B-2, sk/io/oem.hpp) with states as NumPy arrays.
#include "common.hpp"
#include "sk/conjunction/assess.hpp"
#include "sk/core/error.hpp"
#include "sk/io/cdm.hpp"
#include "sk/io/oem.hpp"

namespace sk::python {

namespace {

py::dict block_dict(const conjunction::CdmBlock& b) {
  py::dict d;
  for (const auto& f : b.fields) d[py::str(f.keyword)] = f.value;
  return d;
}

}  // namespace

void bind_ccsds(py::module_& m) {
  using conjunction::Cdm;
  using conjunction::CdmObject;
  py::class_<CdmObject>(m, "CdmObject", "One object of a CDM: metadata, state (km, km/s in its REF_FRAME) and RTN covariance.")
      .def_property_readonly("name", &CdmObject::name)
      .def_property_readonly("designator", &CdmObject::designator)
      .def_property_readonly("ref_frame", &CdmObject::ref_frame)
      .def_property_readonly("area_pc_m2", &CdmObject::area_pc_m2)
      .def_readonly("line", &CdmObject::line)
      .def_property_readonly("state_km", [](const CdmObject& o) { return array_from_states({o.state_km}, true); },
                             "[x, y, z, vx, vy, vz] in km and km/s, as written.")
      .def_readonly("covariance_rtn", &CdmObject::covariance_rtn,
                    "9×9 RTN covariance in m², m²/s, m²/s² (the 6×6 block only when covariance_dimension is 6).")
      .def_readonly("covariance_dimension", &CdmObject::covariance_dimension)
      .def_property_readonly("metadata", [](const CdmObject& o) { return block_dict(o.metadata); })
      .def_property_readonly("od_parameters", [](const CdmObject& o) { return block_dict(o.od_parameters); })
      .def_property_readonly("additional_parameters", [](const CdmObject& o) { return block_dict(o.additional_parameters); });
  py::class_<Cdm>(m, "Cdm", "A conjunction data message (CCSDS 508.0-B-1), as read by read_cdm.")
      .def_readonly("source", &Cdm::source)
      .def_property_readonly("tca", &Cdm::tca_text)
      .def_readonly("miss_distance_m", &Cdm::miss_distance_m)
      .def_readonly("relative_speed_mps", &Cdm::relative_speed_mps)
      .def_readonly("relative_position_rtn_m", &Cdm::relative_position_rtn_m)
      .def_readonly("relative_velocity_rtn_mps", &Cdm::relative_velocity_rtn_mps)
      .def_readonly("collision_probability", &Cdm::collision_probability)
      .def_property_readonly("collision_probability_method", &Cdm::collision_probability_method)
      .def_readonly("hard_body_radius_m", &Cdm::hard_body_radius_m)
      .def_property_readonly("header", [](const Cdm& c) { return block_dict(c.header); })
      .def_property_readonly("relative", [](const Cdm& c) { return block_dict(c.relative); })
      .def_property_readonly("objects", [](py::object self) {
        auto& c = self.cast<Cdm&>();
        return py::make_tuple(py::cast(&c.objects[0], py::return_value_policy::reference_internal, self),
                              py::cast(&c.objects[1], py::return_value_policy::reference_internal, self));
      })
      .def("to_kvn", &io::write_cdm_kvn)
      .def("to_xml", &io::write_cdm_xml)
      .def("__repr__", [](const Cdm& c) {
        return "Cdm('" + c.source + "', " + c.objects[0].name() + " vs " + c.objects[1].name() + ", TCA " + c.tca_text() + ")";
      });
  m.def("read_cdm", &io::read_cdm_file, py::arg("path"), "Reads a CDM file, KVN or XML (InputError names file, line, key).");
  m.def("parse_cdm", [](const std::string& text, const std::string& name, bool xml) {
          return xml ? io::read_cdm_xml(text, name) : io::read_cdm_kvn(text, name);
        },
        py::arg("text"), py::arg("name") = "<string>", py::arg("xml") = false);

  using conjunction::Assessment;
  py::class_<conjunction::ShortTermCheck>(m, "ShortTermCheck")
      .def_readonly("encounter_duration_s", &conjunction::ShortTermCheck::encounter_duration_s)
      .def_readonly("path_curvature_m", &conjunction::ShortTermCheck::path_curvature_m)
      .def_readonly("velocity_spread_m", &conjunction::ShortTermCheck::velocity_spread_m)
      .def_readonly("smallest_scale_m", &conjunction::ShortTermCheck::smallest_scale_m)
      .def_readonly("holds", &conjunction::ShortTermCheck::holds);
  py::class_<conjunction::MonteCarloResult>(m, "MonteCarloResult")
      .def_readonly("pc", &conjunction::MonteCarloResult::pc)
      .def_readonly("lower_95", &conjunction::MonteCarloResult::lower)
      .def_readonly("upper_95", &conjunction::MonteCarloResult::upper)
      .def_readonly("hits", &conjunction::MonteCarloResult::hits)
      .def_readonly("samples", &conjunction::MonteCarloResult::samples)
      .def_readonly("window_s", &conjunction::MonteCarloResult::window_s);
  py::class_<Assessment>(m, "Assessment", "What assess() returns: the encounter and Pc by method (dict pc).")
      .def_readonly("source", &Assessment::source)
      .def_readonly("tca", &Assessment::tca)
      .def_readonly("primary", &Assessment::primary)
      .def_readonly("secondary", &Assessment::secondary)
      .def_readonly("miss_distance_m", &Assessment::miss_distance_m)
      .def_readonly("relative_speed_mps", &Assessment::relative_speed_mps)
      .def_readonly("mahalanobis_sq", &Assessment::mahalanobis_sq)
      .def_readonly("hard_body_radius_m", &Assessment::hard_body_radius_m)
      .def_readonly("hard_body_radius_source", &Assessment::hard_body_radius_source)
      .def_readonly("cdm_pc", &Assessment::cdm_pc)
      .def_readonly("cdm_pc_method", &Assessment::cdm_pc_method)
      .def_readonly("pc", &Assessment::pc)
      .def_readonly("monte_carlo", &Assessment::monte_carlo)
      .def_readonly("short_term", &Assessment::short_term)
      .def_readonly("warnings", &Assessment::warnings)
      .def_readonly("clamped", &Assessment::clamped);
  m.def("pc_methods", &conjunction::known_methods, "The names assess() accepts.");
  m.def(
      "assess",
      [](const Cdm& cdm, const std::vector<std::string>& methods, std::optional<double> hard_body_radius_m,
         int chan_terms, std::size_t samples, std::uint64_t seed) {
        conjunction::AssessmentOptions options;
        options.methods = methods;
        options.hard_body_radius_m = hard_body_radius_m;
        options.chan_terms = chan_terms;
        options.monte_carlo_samples = samples;
        options.monte_carlo_seed = seed;
        // [pc3d] as `--samples N` of the command: sdmc draws exactly `samples` samples.
        options.sdmc_max_samples = samples;
        options.sdmc_rel_accuracy = 0.0;
        conjunction::check_options(options);
        if (samples < 1 || samples > conjunction::max_monte_carlo_samples)
          throw InputError("", 0, "samples", "give 1 to " + std::to_string(conjunction::max_monte_carlo_samples) + " samples");
        py::gil_scoped_release no_gil;
        return conjunction::assess(cdm, options);
      },
      py::arg("cdm"), py::arg("methods") = conjunction::AssessmentOptions{}.methods, py::arg("hard_body_radius_m") = py::none(),
      py::arg("chan_terms") = 4, py::arg("samples") = std::size_t(100000), py::arg("seed") = std::uint64_t(20061992),
      "Collision probability of a CDM by each method (pc_methods(): foster, chan, alfano, alfano_strips, patera, "
      "alfriend, max, max_scaled, coppola3d, montecarlo, hall3d, sdmc); the same call as `stationkeep conjunction "
      "assess --samples N` (montecarlo and sdmc draw exactly `samples` samples).");

  // OEM.
  py::class_<io::OemSegment>(m, "OemSegment",
                             "One OEM segment: metadata fields and the states (epochs, (n, 6) array in m, m/s).")
      .def(py::init<>())
      .def_property("object_name", [](const io::OemSegment& s) { return s.metadata.object_name; },
                    [](io::OemSegment& s, const std::string& v) { s.metadata.object_name = v; })
      .def_property("object_id", [](const io::OemSegment& s) { return s.metadata.object_id; },
                    [](io::OemSegment& s, const std::string& v) { s.metadata.object_id = v; })
      .def_property("center_name", [](const io::OemSegment& s) { return s.metadata.center_name; },
                    [](io::OemSegment& s, const std::string& v) { s.metadata.center_name = v; })
      .def_property("ref_frame", [](const io::OemSegment& s) { return s.metadata.ref_frame; },
                    [](io::OemSegment& s, const std::string& v) { s.metadata.ref_frame = v; })
      .def_property("time_system", [](const io::OemSegment& s) { return s.metadata.time_system; },
                    [](io::OemSegment& s, const std::string& v) { s.metadata.time_system = v; })
      .def_property("start_time", [](const io::OemSegment& s) { return s.metadata.start_time; },
                    [](io::OemSegment& s, const Epoch& v) { s.metadata.start_time = v; })
      .def_property("stop_time", [](const io::OemSegment& s) { return s.metadata.stop_time; },
                    [](io::OemSegment& s, const Epoch& v) { s.metadata.stop_time = v; })
      .def_property("interpolation", [](const io::OemSegment& s) { return s.metadata.interpolation; },
                    [](io::OemSegment& s, const std::string& v) { s.metadata.interpolation = v; })
      .def_property("interpolation_degree", [](const io::OemSegment& s) { return s.metadata.interpolation_degree; },
                    [](io::OemSegment& s, int v) { s.metadata.interpolation_degree = v; })
      .def_property("comments", [](const io::OemSegment& s) { return s.metadata.comments; },
                    [](io::OemSegment& s, const std::vector<std::string>& v) { s.metadata.comments = v; })
      .def_property_readonly("epochs", [](const io::OemSegment& s) {
        std::vector<Epoch> e;
        for (const auto& l : s.states) e.push_back(l.epoch);
        return e;
      }, "The state epochs as Epoch objects.")
      .def_property_readonly("datetime64", [](const io::OemSegment& s) {
        std::vector<Epoch> e;
        for (const auto& l : s.states) e.push_back(l.epoch);
        return datetime64_array(e);
      })
      .def_property_readonly("states", [](const io::OemSegment& s) {
        std::vector<Vec6d> x;
        for (const auto& l : s.states) x.push_back(l.state);
        return array_from_states(x);
      }, "(n, 6) array, m and m/s.")
      .def_property_readonly("covariances", [](const io::OemSegment& s) {
        py::list out;
        for (const auto& c : s.covariances) out.append(py::make_tuple(c.epoch, c.ref_frame, c.covariance));
        return out;
      }, "[(epoch, ref_frame, 6×6 covariance in SI)]")
      .def("set_states",
           [](io::OemSegment& s, const py::object& epochs, const Array& states) {
             const std::vector<Vec6d> x = states_from_array(states, "states");
             const std::vector<Epoch> t = epochs_from_object(epochs, x.size(), "epochs");
             s.states.clear();
             for (std::size_t k = 0; k < x.size(); ++k) s.states.push_back({t[k], x[k], std::nullopt});
             if (!t.empty()) s.metadata.start_time = t.front(), s.metadata.stop_time = t.back();
           },
           py::arg("epochs"), py::arg("states"),
           "Replaces the states (epochs: n Epochs; states (n, 6) in m, m/s); START_TIME and STOP_TIME become the first "
           "and last epoch.");
  py::class_<io::Oem>(m, "Oem", "An orbit ephemeris message (CCSDS 502.0-B-2, KVN).")
      .def(py::init<>())
      .def_readwrite("version", &io::Oem::version)
      .def_readwrite("creation_date", &io::Oem::creation_date)
      .def_readwrite("originator", &io::Oem::originator)
      .def_readwrite("comments", &io::Oem::comments)
      .def_readwrite("segments", &io::Oem::segments, "The segments (a copy: assign the list back after editing).")
      .def("__repr__", [](const io::Oem& o) { return "Oem(" + std::to_string(o.segments.size()) + " segment(s))"; });
  m.def("read_oem", &io::read_oem, py::arg("path"));
  m.def("parse_oem", &io::parse_oem, py::arg("text"), py::arg("source") = "<string>");
  m.def("format_oem", &io::format_oem, py::arg("oem"));
  m.def("write_oem", [](const std::string& path, const io::Oem& oem) { io::write_oem(path, oem); }, py::arg("path"),
        py::arg("oem"));
}

}  // namespace sk::python
