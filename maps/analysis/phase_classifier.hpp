#pragma once
// The phase label of a run from its order parameters (docs/design.md section 4; docs/phases.md gives
// every rule and threshold with its reason). Each phase is one predicate; the predicates exclude
// each other by construction, so exactly one holds for any run. A body thrown between floor and
// lid is a bouncing bed (or undulations) that strikes the lid: `lid_contact` says so.
#include <vector>

#include "maps/analysis/phase.hpp"

namespace rheomap {

struct OrderParameters {
  double gamma = 0, shaking_strength = 0;
  double flight_fraction = 0;         // share of the time the floor carries < 5 % of the bed's weight
  double lid_contact_fraction = 0;    // share of cycles in which the lid pushes on the bed
  double phi_max = 0;                 // peak of the time-averaged packing-fraction profile phi(z)
  double z_at_max_over_d = 0;         // the lowest height of the profile's peak over the drive phases, in d
  double phi_floor = 0, phi_lid = 0;  // the densest the diameter next to the floor / lid gets at any
                                      // phase of the motion's period, from the spheres' volumes in it
  double box_height_over_d = 0;
  int period_cycles = 1;              // the motion's period (1-4 drive cycles) the phase bins span
  double collective_motion = 0;       // the centre of mass's kinetic energy / the fluctuations' (lab frame)
  double lid_impulse = 0;             // the lid's impulse per cycle / (M A omega)
  double lid_power_share = 0;         // the lid's share of the walls' work on the bed
  double lid_temperature_ratio = 0;   // granular temperature in the diameter under the lid / at the peak of phi
  double convection = 0;              // horizontal Fourier modes of the mean vertical velocity / thermal speed
  double convection_noise = 0;        // its noise, from the scatter of the recording's four quarters
  double convection_persistence = 0;  // correlation of the two halves' roll modes (1: the same rolls)
  double undulation_over_d = 0;       // surface-height modes along x, time-averaged amplitude / d
  double column_wave = 0;             // columns' vertical velocities against each other (largest mode) / (A omega)
};

struct PhaseRule {
  Phase phase;
  bool (*holds)(const OrderParameters&);
  const char* rule;  // the rule in words, with its thresholds
};

const std::vector<PhaseRule>& phase_rules();
Phase classify_phase(const OrderParameters& op);  // the one phase whose rule holds
// A bed (not a gas) that strikes the lid: its impulse there per cycle >= 0.1 M A omega.
bool strikes_lid(const OrderParameters& op);
// A mean flow of roll size over a base state that can convect, which the recording is too short to
// confirm (three standard errors, the same rolls in both halves) or reject: worth recording longer.
bool rolls_suspected(const OrderParameters& op);
// Rolls to record longer before the label stands: suspected, or called from the first recording
// alone (on the paper map two 8-cycle recordings called rolls that 32 cycles showed were noise).
bool rolls_to_confirm(const OrderParameters& op);

}  // namespace rheomap
