// Item 8 of issue #15 (outside truth beyond Dani 2022, who re-propagates with the design model
// only): a designed manoeuvre flown open loop — its acceleration profile a_c(t) of the design —
// in the project's force models (EGM96 8×8, Sun and Moon; sk/dynamics), from the state the truth
// back-propagation gives at the manoeuvre start (so that without thrust the truth passes through
// the CDM state at TCA), and the conjunction re-assessed at the new TCA.
#pragma once

#include "sk/cam/geo_cam.hpp"
#include "sk/cam/grid.hpp"
#include "sk/core/epoch.hpp"

namespace sk::cam {

struct TruthCheck {
  std::string model;  // what the truth was
  double state_gap_tca_m = 0.0;   // truth manoeuvred vs design manoeuvred primary at the nominal TCA
  double reentry_gap_m = 0.0;     // truth manoeuvred vs truth unmanoeuvred at t_f (PTPM: should be ~0)
  AfterAssessment after;          // at the TCA recomputed from the truth state
};

// gravity_degree: of the embedded EGM96 field (2 … 8 is plenty for a few revolutions in LEO).
TruthCheck truth_check(const CamProblem& p, const EnergyOptimalSolution& s, const Epoch& tca, int gravity_degree = 8);

// The same for a GEO SK+CAM design (issue #15 item 8): the design's RTN acceleration a_c(t) flown
// open loop in the truth's own RTN frame (what a thruster fixed in the local orbital frame does),
// from the truth back-propagation of the CDM state. reentry_gap_m is then the truth's final
// position against the design's (linear EOE) final position, i.e. how far the SK target is missed;
// the longitude and semi-major axis misses at t_f are reported too (model frame of the design).
struct GeoTruthCheck {
  TruthCheck check;
  double final_longitude_miss_deg = 0.0;  // truth − design at t_f
  double final_a_miss_m = 0.0;            // osculating, truth − design at t_f
  double final_inclination_vector_miss = 0.0;  // |Δ(i_x, i_y)|
};
GeoTruthCheck geo_truth_check(const GeoCamCase& c, const GeoCamSolution& s, const Epoch& tca, int gravity_degree = 8);

}  // namespace sk::cam
