#pragma once
// Where configuration problems go: parseConfiguration wants the first one thrown,
// validateConfiguration wants all of them collected. Checks report through this and need not care.
#include "config/Configuration.hpp"

#include <vector>

namespace tether::config {

class Diagnostics {
public:
  explicit Diagnostics(bool collectAll) : collectAll_(collectAll) {}

  /// Throws `error` unless collecting, in which case it is stored and checking continues.
  void report(ConfigError error) {
    if (!collectAll_)
      throw error;
    errors_.push_back(std::move(error));
  }

  void report(const SourceLocation& where, std::string element, std::string attribute,
              std::string problem, std::string hint = {}) {
    report(ConfigError(where.file, where.line, std::move(element), std::move(attribute),
                       std::move(problem), std::move(hint)));
  }

  /// Something preCICE accepts that is likely a mistake, or a deprecated spelling: reported, never
  /// an error ("file:line: <element> attribute 'a': problem (hint)").
  void warn(const SourceLocation& where, std::string element, std::string attribute,
            std::string problem, std::string hint = {}) {
    warnings_.push_back(ConfigError(where.file, where.line, std::move(element),
                                    std::move(attribute), std::move(problem), std::move(hint))
                            .what());
  }
  std::vector<std::string> takeWarnings() { return std::move(warnings_); }

  bool hasErrors() const { return !errors_.empty(); }
  std::size_t count() const { return errors_.size(); }
  std::vector<ConfigError> take() { return std::move(errors_); }

private:
  bool collectAll_;
  std::vector<ConfigError> errors_;
  std::vector<std::string> warnings_;
};

} // namespace tether::config
