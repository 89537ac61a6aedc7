#pragma once
// The pictures of a sweep, one plane of it each (docs/design.md section 5): the phase map, the damping
// contour, the montage; and, for a parameter study, how the high-damping phases' regions move.
#include <filesystem>
#include <string>

#include "maps/figures/plane_labels.hpp"
#include "maps/sweep/sweep_table.hpp"
#include "render/image.hpp"

namespace rheomap {

// A cell per point in its phase's colour, psi on it, a legend; on an (A, f) plane, lines of constant Gamma.
render::Image phase_map_picture(const SweepTable& t, const SweepPlane& p, const std::string& title);
// Filled bands of psi with labelled iso-lines and the phase boundaries; empty when the plane has
// fewer than 2 x 2 points or psi does not vary. The title names what is drawn; the picture adds its
// scale (log, or linear where psi spans less than a few 1-2-5 steps) and the boundaries' key.
render::Image damping_contour_picture(const SweepTable& t, const SweepPlane& p, const std::string& title);
// psi against Gamma for every point run, one series per phase, with the points' intervals, each
// point named by its values on any design or study axis; empty without points or where every
// point has one Gamma. `at`: what the title adds (" at A = 4 mm (sweep x)").
render::Image damping_vs_gamma_picture(const SweepTable& t, const std::string& at = "");
// psi against f, a curve per amplitude, on an (A, f) plane; empty on another plane. The y axis
// covers every point of the sweep (its planes side by side compare on one range); a point not run
// (inferred) breaks its curve.
render::Image damping_curves_picture(const SweepTable& t, const SweepPlane& p, const std::string& at = "");
// A design sweep's candidates ranked by psi, each with its interval, coloured by phase.
render::Image ranking_picture(const SweepTable& t, const std::string& at = "");
// The last frame of each point, framed in its phase's colour, psi on it.
render::Image montage_picture(const std::filesystem::path& dir, const SweepTable& t, const SweepPlane& p,
                              const std::string& title);
// A three-axis sweep: a panel per high-damping suspended phase that some point holds, the outline
// of its region on the plane for each value of the third axis; empty where no point holds one.
render::Image study_picture(const SweepTable& t);

}  // namespace rheomap
