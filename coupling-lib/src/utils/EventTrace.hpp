#pragma once
// The profiling events in preCICE's own file format (file_version 2, uncompressed), so that
// preCICE's profiling tools (`precice-profiling merge`, then `trace`/`analyze`) read Tether's
// runs: <directory>/precice-profiling/<participant>-<rank>-<size>.txt, a JSON header line, then
// one line per record — "N<id>:<name>" when a name is first used, "B<id>:<us>" and "E<id>:<us>"
// for a section's begin and end in microseconds since the start; "_GLOBAL" spans the run. Records
// are buffered and appended every `flushEvery` records and at the end.
#include <chrono>
#include <fstream>
#include <map>
#include <string>

namespace tether::utils {

class EventTrace {
public:
  /// Opens the file and writes the header and the begin of "_GLOBAL".
  EventTrace(const std::string& directory, const std::string& participant, int rank, int size,
             const std::string& mode, int flushEvery);
  /// Ends "_GLOBAL" and flushes.
  ~EventTrace();
  EventTrace(const EventTrace&) = delete;
  EventTrace& operator=(const EventTrace&) = delete;

  void begin(const std::string& name) { record('B', id(name)); }
  void end(const std::string& name) { record('E', id(name)); }
  void flush();

private:
  using Clock = std::chrono::steady_clock;
  int id(const std::string& name);
  void record(char kind, int id);

  std::ofstream out_;
  std::string buffer_;
  Clock::time_point start_;
  std::map<std::string, int> ids_;
  int flushEvery_;
  int pending_ = 0;
};

} // namespace tether::utils
