#pragma once
// What a typical-section run reports: a CSV time history (SI, radians) and progress lines.
#include <fstream>
#include <ostream>
#include <string>

#include "section/SectionRun.hpp"

namespace tether::structure {

// Columns: t, h, alpha, h_dot, alpha_dot, L, M_ea (thesis signs, see TypicalSection.hpp), one row
// per completed step (time window when coupled).
class SectionCsv {
public:
  explicit SectionCsv(const std::string& path); // creates the folder; throws if it cannot write
  void write(const SectionRun& run);
  // A row from values (the adapter buffers the rows of a window until it is accepted).
  void write(double t, double h, double alpha, double hDot, double alphaDot, double lift,
             double moment);

private:
  std::ofstream out_;
};

// A prescribed-signal run's record, forced-motion.csv (the modal participant's format, with the
// section's full matrices since h and alpha are not modes): comment lines mass_matrix,
// stiffness_matrix, damping_matrix (row-major 2 x 2, SI), then time, qh, qalpha (h [m], alpha
// [rad]) and Qh, Qalpha (the generalized loads -L and M_ea per unit span answering them), one row
// per accepted window. Written next to the CSV output.
class SectionForcedRecord {
public:
  SectionForcedRecord(const std::string& path, const TypicalSection& section);
  void write(double t, double h, double alpha, double lift, double moment);
  const std::string& path() const { return path_; }

private:
  std::string path_;
  std::ofstream out_;
};

// The record's path for a CSV output path: forced-motion.csv in the same folder.
std::string forcedRecordPath(const std::string& csvPath);

// "step 300/2000  t = 0.1885 s  h = ... m  alpha = ... deg  L = ... M_ea = ... [forced]"
void printProgress(std::ostream& log, const SectionRun& run, int totalSteps);

// A one-time description: dimensional properties, coupled frequencies, dt, x_ea.
void printSummary(std::ostream& log, const SectionRun& run);

} // namespace tether::structure
