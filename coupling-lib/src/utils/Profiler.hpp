#pragma once
// <profiling mode="off|fundamental|all" directory flush-every>: timed sections per participant,
// written as JSON to <directory>/tether-profiling/<participant>-<rank>-<size>.json every
// flush-every finished sections and at finalize, so a crash loses at most flush-every records;
// and every section's begin and end in preCICE's event format (EventTrace), for its tools.
#include "config/Configuration.hpp"
#include "utils/EventTrace.hpp"

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tether::utils {

class Profiler {
public:
  Profiler(std::string participant, int rank, int size);
  ~Profiler();

  void configure(const config::ProfilingConfig& config);
  /// Fundamental sections (initialize, advance, finalize, user sections) are recorded in mode
  /// "fundamental" and "all"; the others (mapping, exchange, acceleration) only in "all".
  void start(const std::string& name, bool fundamental = false);
  void stop();
  /// Writes the timing file now (no-op in mode "off"). Returns its path, or "".
  std::string write() const;
  /// "advance: 4 calls, 0.012 s" lines, sorted by total time.
  std::string summary() const;
  bool enabled() const { return mode_ != "off"; }
  std::size_t openSections() const { return stack_.size(); }

  /// Times a block: `auto scope = profiler.scope("mapping");`
  class Scope {
  public:
    Scope(Profiler& p, const std::string& name, bool fundamental) : p_(p) {
      p_.start(name, fundamental);
    }
    ~Scope() { p_.stop(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    Profiler& p_;
  };
  Scope scope(const std::string& name, bool fundamental = false) {
    return {*this, name, fundamental};
  }

private:
  using Clock = std::chrono::steady_clock;
  struct Statistics {
    long count = 0;
    double total = 0.0, min = 1e300, max = 0.0;
  };
  struct Open {
    std::string name;
    bool recorded;
    Clock::time_point begin;
  };
  std::string participant_;
  int rank_, size_;
  std::string mode_ = "fundamental";
  std::string directory_ = ".";
  int flushEvery_ = 50;
  long sinceFlush_ = 0;
  std::vector<Open> stack_;
  std::map<std::string, Statistics> statistics_;
  std::unique_ptr<EventTrace> trace_; // opened by configure() unless the mode is "off"
};

} // namespace tether::utils
