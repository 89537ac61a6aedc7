#include "maps/analysis/phase_classifier.hpp"

namespace rheomap {
namespace {
// Thresholds, with their reasons in docs/phases.md.
constexpr double kFlightSolid = 0.02;   // the bed leaves the floor for < 2 % of the time
constexpr double kDilute = 0.15;        // a peak packing fraction below this: no dense bed at all
constexpr double kFloatRatio = 0.5;     // a layer at half the peak density or less is dilute
constexpr double kFloatHeight = 4.0;    // the peak at least 4 d up: a cluster on a gas cushion
constexpr double kLidContact = 0.5;     // the lid pushes in more than half of the cycles
constexpr double kConvection = 0.2;     // mean-flow modes at a fifth of the thermal speed: rolls
constexpr double kSignalToNoise = 3.0;  // ... and three times their noise: not a chance pattern
constexpr double kUndulation = 1.0;     // surface modes of a diameter or more: waves

bool dense(const OrderParameters& o) { return o.flight_fraction >= kFlightSolid && o.phi_max >= kDilute; }
bool floated(const OrderParameters& o) { return o.phi_floor <= kFloatRatio * o.phi_max && o.z_at_max_over_d >= kFloatHeight; }
bool lid_gas(const OrderParameters& o) {
  return o.phi_lid <= kFloatRatio * o.phi_max && o.z_at_max_over_d <= o.box_height_over_d - kFloatHeight &&
         o.lid_contact_fraction > kLidContact;
}
bool rolls(const OrderParameters& o) {
  return o.convection >= kConvection && o.convection >= kSignalToNoise * o.convection_noise;
}
}  // namespace

const std::vector<PhaseRule>& phase_rules() {
  static const std::vector<PhaseRule> rules = {
      {Phase::solid, [](const OrderParameters& o) { return o.flight_fraction < kFlightSolid; },
       "the floor carries the bed nearly all the time: flight fraction < 0.02"},
      {Phase::gas, [](const OrderParameters& o) { return o.flight_fraction >= kFlightSolid && o.phi_max < kDilute; },
       "no dense region anywhere: peak of phi(z) < 0.15"},
      {Phase::buoyancy_convection, [](const OrderParameters& o) { return dense(o) && rolls(o); },
       "dense and with rolls: horizontal modes of the mean vertical velocity >= 0.2 of the thermal speed and >= 3 "
       "times their noise (from the scatter of the recording's four quarters)"},
      {Phase::bidirectional_leidenfrost,
       [](const OrderParameters& o) { return dense(o) && !rolls(o) && floated(o) && lid_gas(o); },
       "a dense cluster >= 4 d from floor and lid with dilute layers (phi <= 0.5 peak) at both, the lid "
       "in contact in > 0.5 of the cycles"},
      {Phase::leidenfrost, [](const OrderParameters& o) { return dense(o) && !rolls(o) && floated(o) && !lid_gas(o); },
       "a dense cluster >= 4 d above a dilute floor layer (phi <= 0.5 peak), no gas layer under the lid"},
      {Phase::undulations,
       [](const OrderParameters& o) { return dense(o) && !rolls(o) && !floated(o) && o.undulation_over_d >= kUndulation; },
       "a dense bed on the floor that leaves it, with surface-height modes >= 1 d"},
      {Phase::bouncing_bed,
       [](const OrderParameters& o) { return dense(o) && !rolls(o) && !floated(o) && o.undulation_over_d < kUndulation; },
       "a dense bed on the floor that leaves it, flat (surface modes < 1 d); lid impacts are recorded, "
       "a slab thrown against the lid is still a bouncing bed"},
  };
  return rules;
}

Phase classify_phase(const OrderParameters& op) {
  for (const auto& r : phase_rules())
    if (r.holds(op)) return r.phase;
  return Phase::bouncing_bed;  // unreachable: the rules cover every case
}

}  // namespace rheomap
