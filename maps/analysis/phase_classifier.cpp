#include "maps/analysis/phase_classifier.hpp"

namespace rheomap {
namespace {
// Thresholds, with their reasons and the values measured on the paper's plane in docs/phases.md.
constexpr double kFlightSolid = 0.02;   // the bed leaves the floor for < 2 % of the time
constexpr double kDilute = 0.15;        // a peak packing fraction below this: no dense bed at all
constexpr double kFloatRatio = 0.5;     // a layer at half the peak density or less is dilute
constexpr double kFloatHeight = 4.0;    // the peak at least 4 d up: a cluster on a gas cushion
constexpr double kBody = 1.0;           // the centre of mass carries more kinetic energy than the fluctuations
constexpr double kFluidised = 0.1;      // ... or under a tenth of it: no coherent bounce left
constexpr double kLidStrike = 0.1;      // the lid's impulse per cycle over M A omega: a body striking it
constexpr double kLidPower = 0.05;      // the lid's share of the walls' work: it heats the gas under it
constexpr double kHotLid = 1.0;         // the gas under the lid hotter than the cluster's peak
constexpr double kConvection = 0.2;     // mean-flow modes at a fifth of the thermal speed: rolls
constexpr double kSignalToNoise = 3.0;  // ... three times their noise: not a chance pattern
constexpr double kPersistence = 0.5;    // ... and the same pattern in both halves of the recording
constexpr double kUndulation = 1.0;     // surface modes of a diameter or more: waves
constexpr double kColumnWave = 0.4;     // ... or columns moving against each other at 0.4 A omega

bool moving(const OrderParameters& o) { return o.flight_fraction >= kFlightSolid && o.phi_max >= kDilute; }
bool waves(const OrderParameters& o) { return moving(o) && (o.undulation_over_d >= kUndulation || o.column_wave >= kColumnWave); }
bool body(const OrderParameters& o) { return o.collective_motion >= kBody || o.lid_impulse >= kLidStrike; }
bool floated(const OrderParameters& o) { return o.phi_floor <= kFloatRatio * o.phi_max && o.z_at_max_over_d >= kFloatHeight; }
bool fluid(const OrderParameters& o) { return moving(o) && !waves(o) && !body(o); }
bool rolls(const OrderParameters& o) {
  return (floated(o) || o.collective_motion < kFluidised) && o.convection >= kConvection &&
         o.convection >= kSignalToNoise * o.convection_noise && o.convection_persistence >= kPersistence;
}
bool gas_under_lid(const OrderParameters& o) {
  return o.phi_lid <= kFloatRatio * o.phi_max && o.z_at_max_over_d <= o.box_height_over_d - kFloatHeight &&
         o.lid_power_share >= kLidPower && o.lid_temperature_ratio >= kHotLid;
}
}  // namespace

bool strikes_lid(const OrderParameters& o) { return moving(o) && o.lid_impulse >= kLidStrike; }

bool rolls_suspected(const OrderParameters& o) {
  return fluid(o) && (floated(o) || o.collective_motion < kFluidised) && o.convection >= kConvection && !rolls(o);
}

bool rolls_to_confirm(const OrderParameters& o) { return rolls_suspected(o) || classify_phase(o) == Phase::buoyancy_convection; }

const std::vector<PhaseRule>& phase_rules() {
  static const std::vector<PhaseRule> rules = {
      {Phase::solid, [](const OrderParameters& o) { return o.flight_fraction < kFlightSolid; },
       "the floor carries the bed nearly all the time: flight fraction < 0.02"},
      {Phase::gas, [](const OrderParameters& o) { return o.flight_fraction >= kFlightSolid && o.phi_max < kDilute; },
       "no dense region anywhere: peak of phi(z) < 0.15"},
      {Phase::undulations, waves,
       "a dense bed that leaves the floor with surface-height modes >= 1 d (an arched slab too), or whose columns move "
       "against each other at >= 0.4 A omega (a standing wave whose halves land in turn)"},
      {Phase::bouncing_bed,
       [](const OrderParameters& o) { return moving(o) && !waves(o) && (body(o) || (!floated(o) && !rolls(o))); },
       "a dense bed thrown as one body (its centre of mass carries >= 1 x the fluctuations' kinetic energy, or it "
       "strikes the lid with >= 0.1 M A omega a cycle), or one that comes down dense on the floor at some phase of "
       "its period (phi there > 0.5 peak); flat (surface modes < 1 d)"},
      {Phase::buoyancy_convection, [](const OrderParameters& o) { return fluid(o) && rolls(o); },
       "no body, floated or fluidised (centre-of-mass energy < 0.1 x the fluctuations'), with rolls: horizontal "
       "modes of the mean vertical velocity >= 0.2 of the thermal speed, >= 3 times their noise, and correlated "
       ">= 0.5 between the recording's halves"},
      {Phase::bidirectional_leidenfrost,
       [](const OrderParameters& o) { return fluid(o) && !rolls(o) && floated(o) && gas_under_lid(o); },
       "no body: a dense cluster >= 4 d from floor and lid with dilute layers (phi <= 0.5 peak) at both at every "
       "phase of the period, the gas under the lid hotter than the cluster and the lid taking >= 5 % of the walls' work"},
      {Phase::leidenfrost, [](const OrderParameters& o) { return fluid(o) && !rolls(o) && floated(o) && !gas_under_lid(o); },
       "no body: a dense cluster >= 4 d above a dilute floor layer (phi <= 0.5 peak) at every phase of the period, "
       "no heated gas layer under the lid"},
  };
  return rules;
}

Phase classify_phase(const OrderParameters& op) {
  for (const auto& r : phase_rules())
    if (r.holds(op)) return r.phase;
  return Phase::bouncing_bed;  // unreachable: the rules cover every case
}

}  // namespace rheomap
