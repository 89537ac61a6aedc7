#pragma once
// Surface waves (undulations): the horizontal Fourier modes of the bed's surface height h(x, t)
// about its time-averaged shape.
#include <vector>

namespace rheomap {

// Largest amplitude of the horizontal Fourier modes 1..4 of a row of values.
double largest_mode(const std::vector<double>& row);

// heights[t][i]: the surface over column i in frame t. The time average of each frame's largest
// mode of h - <h>_t: a standing wave swings both ways about the mean shape and counts in full; a
// persistent tilt or dent (the down-welling over a roll) is the mean shape and does not count.
double wave_amplitude(std::vector<std::vector<double>> heights);

}  // namespace rheomap
