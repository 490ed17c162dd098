#pragma once
// Test harness: writes a configuration to a temporary file and runs two participants in two
// (or more) threads of this process over Tether's in-process transport, rethrowing the first
// failure.
#include <tether/InProcess.hpp>

#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace tether::testing {

inline std::string writeConfig(const std::string& name, const std::string& xml) {
  const auto dir = std::filesystem::temp_directory_path() / "tether-tests";
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".xml");
  std::ofstream(path) << xml;
  return path.string();
}

/// Runs `first` and `second` concurrently; a receive that waits longer than `timeout` seconds
/// fails the run instead of hanging it.
inline void runCoupled(const std::function<void()>& first, const std::function<void()>& second,
                       double timeout = 20.0) {
  std::exception_ptr failure[2];
  {
    InProcessCoupling session(timeout);
    auto guarded = [&](int i, const std::function<void()>& body) {
      try {
        body();
      } catch (...) {
        failure[i] = std::current_exception();
      }
    };
    std::thread a(guarded, 0, std::cref(first));
    std::thread b(guarded, 1, std::cref(second));
    a.join();
    b.join();
  }
  for (auto& f : failure)
    if (f)
      std::rethrow_exception(f);
}

/// Runs every body in its own thread, as runCoupled does for two.
inline void runCoupledAll(const std::vector<std::function<void()>>& bodies, double timeout = 20.0) {
  std::vector<std::exception_ptr> failures(bodies.size());
  {
    InProcessCoupling session(timeout);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < bodies.size(); ++i)
      threads.emplace_back([&, i] {
        try {
          bodies[i]();
        } catch (...) {
          failures[i] = std::current_exception();
        }
      });
    for (auto& t : threads)
      t.join();
  }
  for (auto& f : failures)
    if (f)
      std::rethrow_exception(f);
}

} // namespace tether::testing
