#include "utils/EventTrace.hpp"

#include <tether/Error.hpp>

#include <ctime>
#include <filesystem>

namespace tether::utils {

EventTrace::EventTrace(const std::string& directory, const std::string& participant, int rank,
                       int size, const std::string& mode, int flushEvery)
    : start_(Clock::now()), flushEvery_(flushEvery) {
  const std::filesystem::path dir = std::filesystem::path(directory) / "precice-profiling";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const auto path =
      dir / (participant + "-" + std::to_string(rank) + "-" + std::to_string(size) + ".txt");
  out_.open(path);
  if (!out_)
    throw Error("cannot write the profiling file '" + path.string() +
                "'; check <profiling directory=\"" + directory + "\">");
  // The header: wall-clock time of the start (microseconds since the epoch, and local time).
  const auto now = std::chrono::system_clock::now();
  const long long unixUs =
      std::chrono::duration_cast<std::chrono::microseconds>(now.time_since_epoch()).count();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  std::tm local{};
  localtime_r(&seconds, &local);
  char tinit[32];
  std::strftime(tinit, sizeof tinit, "%Y-%m-%dT%H:%M:%S", &local);
  char millis[8];
  std::snprintf(millis, sizeof millis, ".%03d", static_cast<int>((unixUs / 1000) % 1000));
  out_ << "{\"name\":\"" << participant << "\",\"rank\":" << rank << ",\"size\":" << size
       << ",\"unix_us\":\"" << unixUs << "\",\"tinit\":\"" << tinit << millis << "\",\"mode\":\""
       << mode << "\",\"compression\":false,\"file_version\":2}\n";
  begin("_GLOBAL");
}

EventTrace::~EventTrace() {
  end("_GLOBAL");
  flush();
}

int EventTrace::id(const std::string& name) {
  const auto [it, inserted] = ids_.emplace(name, static_cast<int>(ids_.size()));
  if (inserted)
    buffer_ += "N" + std::to_string(it->second) + ":" + name + "\n";
  return it->second;
}

void EventTrace::record(char kind, int id) {
  const long long us =
      std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start_).count();
  buffer_ += kind + std::to_string(id) + ":" + std::to_string(us) + "\n";
  if (flushEvery_ > 0 && ++pending_ >= flushEvery_)
    flush();
}

void EventTrace::flush() {
  out_ << buffer_;
  out_.flush();
  buffer_.clear();
  pending_ = 0;
}

} // namespace tether::utils
