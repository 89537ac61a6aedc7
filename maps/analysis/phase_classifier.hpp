#pragma once
// The phase label of a run from its order parameters (docs/design.md section 4; docs/phases.md gives
// every rule and threshold with its reason). Each phase is one predicate; the predicates exclude
// each other by construction, so exactly one holds for any run.
#include <vector>

#include "maps/analysis/phase.hpp"

namespace rheomap {

struct OrderParameters {
  double gamma = 0, shaking_strength = 0;
  double flight_fraction = 0;         // share of the time the floor carries < 5 % of the bed's weight
  double lid_contact_fraction = 0;    // share of cycles in which the lid pushes on the bed
  double phi_max = 0;                 // peak of the time-averaged packing-fraction profile phi(z)
  double z_at_max_over_d = 0;         // the lowest height of the profile's peak over the drive phases, in d
  double phi_floor = 0, phi_lid = 0;  // the densest phi(z) gets in the diameter next to the floor / lid
                                      // at any drive phase
  double box_height_over_d = 0;
  double convection = 0;         // horizontal Fourier modes of the mean vertical velocity / thermal speed
  double convection_noise = 0;   // its noise, from the scatter of the recording's four quarters
  double undulation_over_d = 0;  // surface-height modes along x, time-averaged amplitude / d
};

struct PhaseRule {
  Phase phase;
  bool (*holds)(const OrderParameters&);
  const char* rule;  // the rule in words, with its thresholds
};

const std::vector<PhaseRule>& phase_rules();
Phase classify_phase(const OrderParameters& op);  // the one phase whose rule holds

}  // namespace rheomap
