#pragma once
// Reading CalculiX's results of a *FREQUENCY step: the eigenfrequencies from the .dat file's
// "E I G E N V A L U E   O U T P U T" table and the mode shapes from the ASCII .frd file's DISP
// blocks (one per mode, in mode order). CalculiX normalizes the modes to unit generalized mass.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tether::calculix {

// Frequencies in Hz (the CYCLES/TIME column), mode 1 first. Throws std::runtime_error naming the
// file if it has no eigenvalue table.
std::vector<double> readFrequencies(const std::string& datPath);

// One vector of 3 * nodeCount displacements (node id n at 3 (n - 1)) per mode. Nodes missing from
// a block stay zero. Throws std::runtime_error "FILE:LINE: problem".
std::vector<Eigen::VectorXd> readModeShapes(const std::string& frdPath, int nodeCount);

} // namespace tether::calculix
