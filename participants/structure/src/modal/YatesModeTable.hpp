#pragma once
// Reader for Yates' calculated mode shapes of the AGARD 445.6 weakened wing (NASA TM-100492 /
// AGARD-R-765; tutorials/agard-445.6/data/yates-modes.dat and its README.md).
//
// The file: '#' comment lines; each mode block starts with a line "# mode N" and holds one row
// "x y z dx dy dz" per point (121 points on an 11 x 11 grid, six blocks). Everything in the file is
// in INCHES; the ModeSet returned is in METRES (positions and shapes x 0.0254, the modal coordinate
// unchanged). Blocks are numbered by their order in the file, not by the header text, because the
// public copy labels the first block 'Mode 2'. Every block must list the same points.
//
// The file has no frequencies, masses or connectivity: the frequencies come from the caller, the
// generalized mass is Yates' unit normalization 1 lbf s²/in = 175.127 kg with deflections in
// inches, i.e. 175.127 kg x 0.0254² = 0.112985 kg with deflections in metres; triangles are made
// from the grid's rows of equal y (two per cell) when all rows have the same number of points.
#include <string>
#include <vector>

#include "modal/ModeSet.hpp"

namespace tether::structure {

struct YatesOptions {
  std::vector<int> modes = {1, 2, 3, 4}; // 1-based mode numbers to keep, in this order
  // Hz, frequencies[k-1] for mode k. Mode 6 (in-plane) has none in the sources: selecting it
  // needs a sixth value.
  std::vector<double> frequencies = {9.5992, 38.1650, 48.3482, 91.5448, 118.11};
  double generalizedMass = 0.112985; // kg per mode, for shapes in metres
  double dampingRatio = 0;           // the same for every mode kept
};

inline constexpr double inch = 0.0254; // m

// Throws std::runtime_error "FILE:LINE: problem" (without LINE for problems of the whole file).
ModeSet readYatesModeTable(const std::string& path, const YatesOptions& options = {});

} // namespace tether::structure
