// Collision probability without the short-term assumptions: Coppola's formulation (Coppola 2012,
// "Including velocity uncertainty in the probability of collision between space objects", AAS
// 12-247). The probability is the time integral of the probability flux entering the combined
// hard-body sphere, Ṗ(t) = R²∮ f_r(Rn̂) E[(−n̂·v)⁺ | r = Rn̂] dΩ, with the joint Gaussian of the
// relative position and velocity carried along the two-body motion of both objects by their
// linearised state-transition matrices. It counts every entry, so it is an upper bound when the
// relative trajectory can enter the sphere more than once within the window. The window is the
// linear-conjunction one (t_c ± (8σ_c + 2R)/v): on slow encounters the rate has further humps
// outside it (Alfano 2009 case 1: 0.150 here, 0.217 with them), which pc_hall_3d integrates.
#pragma once

#include "sk/conjunction/monte_carlo.hpp"

namespace sk::conjunction {

struct Coppola3dOptions {
  double window_s = 0.0;   // half-width about TCA; 0: default_encounter_window
  int time_panels = 24;    // minimum composite 8-point Gauss–Legendre panels over [−window, window]
  int polar_nodes = 16;    // Gauss–Legendre nodes in cos θ per hemisphere (pole along v_rel)
  int azimuth_nodes = 32;  // trapezoid nodes in φ
};

double pc_coppola_3d(const ObjectState& primary, const ObjectState& secondary,
                     double hard_body_radius, const Coppola3dOptions& options = {});

}  // namespace sk::conjunction
