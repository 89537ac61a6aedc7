#include "maps/analysis/phase.hpp"

namespace rheomap {

std::string phase_name(Phase p) {
  switch (p) {
    case Phase::solid: return "solid";
    case Phase::bouncing_bed: return "bouncing_bed";
    case Phase::undulations: return "undulations";
    case Phase::leidenfrost: return "leidenfrost";
    case Phase::buoyancy_convection: return "buoyancy_convection";
    case Phase::bidirectional_leidenfrost: return "bidirectional_leidenfrost";
    case Phase::gas: return "gas";
  }
  return "unclassified";
}

std::string phase_title(Phase p) {
  switch (p) {
    case Phase::solid: return "solid (moves with the box)";
    case Phase::bouncing_bed: return "bouncing bed";
    case Phase::undulations: return "undulations";
    case Phase::leidenfrost: return "Leidenfrost";
    case Phase::buoyancy_convection: return "buoyancy convection";
    case Phase::bidirectional_leidenfrost: return "bidirectional Leidenfrost";
    case Phase::gas: return "gas";
  }
  return "unclassified";
}

std::optional<Phase> phase_from_name(std::string_view name) {
  for (Phase p : kPhases)
    if (phase_name(p) == name) return p;
  return std::nullopt;
}

bool is_high_damping_suspended(Phase p) {
  return p == Phase::leidenfrost || p == Phase::buoyancy_convection || p == Phase::bidirectional_leidenfrost;
}

std::string high_damping_suspended_names() {
  std::string s;
  for (Phase p : kPhases)
    if (is_high_damping_suspended(p)) s += (s.empty() ? "" : ", ") + phase_name(p);
  return s;
}

}  // namespace rheomap
