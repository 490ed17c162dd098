#include "utils/Profiler.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tether::utils {

Profiler::Profiler(std::string participant, int rank, int size)
    : participant_(std::move(participant)), rank_(rank), size_(size) {}

Profiler::~Profiler() = default;

void Profiler::configure(const config::ProfilingConfig& config) {
  mode_ = config.mode;
  directory_ = config.directory;
  flushEvery_ = config.flushEvery;
  trace_.reset();
  if (enabled())
    trace_ =
        std::make_unique<EventTrace>(directory_, participant_, rank_, size_, mode_, flushEvery_);
}

void Profiler::start(const std::string& name, bool fundamental) {
  const bool recorded = mode_ == "all" || (mode_ == "fundamental" && fundamental);
  stack_.push_back({name, recorded, Clock::now()});
  if (recorded && trace_)
    trace_->begin(name);
}

void Profiler::stop() {
  if (stack_.empty())
    throw Error("stopLastProfilingSection() called, but no profiling section is open");
  const Open open = stack_.back();
  stack_.pop_back();
  if (!open.recorded)
    return;
  if (trace_)
    trace_->end(open.name);
  const double seconds = std::chrono::duration<double>(Clock::now() - open.begin).count();
  Statistics& s = statistics_[open.name];
  ++s.count;
  s.total += seconds;
  s.min = std::min(s.min, seconds);
  s.max = std::max(s.max, seconds);
  if (flushEvery_ > 0 && ++sinceFlush_ >= flushEvery_) {
    sinceFlush_ = 0;
    write();
  }
}

std::string Profiler::write() const {
  if (!enabled())
    return {};
  if (trace_)
    trace_->flush();
  const std::filesystem::path dir = std::filesystem::path(directory_) / "tether-profiling";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const auto path =
      dir / (participant_ + "-" + std::to_string(rank_) + "-" + std::to_string(size_) + ".json");
  // Write to a temporary file and rename, so a crash never leaves a truncated file behind.
  const auto temporary = std::filesystem::path(path.string() + ".tmp");
  {
    std::ofstream out(temporary);
    if (!out)
      throw Error("cannot write the profiling file '" + path.string() +
                  "'; check <profiling directory=\"" + directory_ + "\">");
    out << "{\n  \"participant\": \"" << participant_ << "\",\n  \"rank\": " << rank_
        << ",\n  \"size\": " << size_ << ",\n  \"mode\": \"" << mode_ << "\",\n  \"events\": [";
    bool first = true;
    for (const auto& [name, s] : statistics_) {
      out << (first ? "\n" : ",\n") << "    {\"name\": \"" << name << "\", \"count\": " << s.count
          << ", \"total_s\": " << s.total << ", \"min_s\": " << s.min << ", \"max_s\": " << s.max
          << "}";
      first = false;
    }
    out << "\n  ]\n}\n";
  }
  std::filesystem::rename(temporary, path, ec);
  return path.string();
}

std::string Profiler::summary() const {
  std::vector<std::pair<std::string, Statistics>> rows(statistics_.begin(), statistics_.end());
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.second.total > b.second.total; });
  std::ostringstream out;
  for (const auto& [name, s] : rows) {
    char line[160];
    std::snprintf(line, sizeof line, "%-28s %6ld calls %10.4f s total %10.6f s max", name.c_str(),
                  s.count, s.total, s.max);
    out << line << '\n';
  }
  return out.str();
}

} // namespace tether::utils
