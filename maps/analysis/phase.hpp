#pragma once
// The phases a vibrated bed can be in (docs/phases.md), their names as files write them, and the
// paper's high-damping suspended phases: defined here only.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace rheomap {

enum class Phase { solid, bouncing_bed, undulations, leidenfrost, buoyancy_convection, bidirectional_leidenfrost, gas };

// Every phase, in the order of the maps' legend.
inline constexpr std::array<Phase, 7> kPhases = {Phase::solid,       Phase::bouncing_bed,        Phase::undulations,
                                                 Phase::leidenfrost, Phase::buoyancy_convection, Phase::bidirectional_leidenfrost,
                                                 Phase::gas};

std::string phase_name(Phase p);
// The name a reader sees in pictures and pages: "bouncing bed", "Leidenfrost", ...
std::string phase_title(Phase p);
std::optional<Phase> phase_from_name(std::string_view name);  // nullopt for a name that is no phase

// Leidenfrost, buoyancy convection and bidirectional Leidenfrost: the paper's HDSPs.
bool is_high_damping_suspended(Phase p);
// The same for an optional label (a point not run or failed is none).
inline bool is_high_damping_suspended(const std::optional<Phase>& p) { return p && is_high_damping_suspended(*p); }
// "leidenfrost, buoyancy_convection, bidirectional_leidenfrost", for legends and help texts.
std::string high_damping_suspended_names();

}  // namespace rheomap
