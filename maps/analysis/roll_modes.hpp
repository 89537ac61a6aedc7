#pragma once
// Convection rolls (after Rivas et al.): the horizontal Fourier modes of the mean vertical velocity
// in the dense rows of the bed, from drive-phase-binned fields.
#include <array>
#include <complex>
#include <vector>

#include "maps/analysis/cg_fields.hpp"

namespace rheomap {

// Modes 1..4 (index 0 unused) of v_z(x) - its row mean, over columns [i_lo, i_hi), averaged over the
// rows with rows[k] set and then over the bins with equal weight (bins or rows with holes skipped).
std::array<std::complex<double>, 5> roll_modes(const std::vector<cg::Fields>& bins, const std::vector<char>& rows, int i_lo,
                                               int i_hi);

// The rolls from independent estimates of the modes (consecutive parts of a recording): the
// amplitude is the largest mode of their mean; its noise, the standard error of that mean from the
// parts' scatter (rms over the modes), which persistent rolls do not raise.
struct RollEstimate {
  double amplitude_m_s = 0, noise_m_s = 0;
};
RollEstimate roll_estimate(const std::vector<std::array<std::complex<double>, 5>>& parts);

}  // namespace rheomap
