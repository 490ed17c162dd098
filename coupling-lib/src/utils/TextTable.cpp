#include "utils/TextTable.hpp"

#include <tether/Error.hpp>

#include <cstdio>

namespace tether::utils {

TextTable::TextTable(const std::string& file, const std::vector<std::string>& columns)
    : out_(file) {
  if (!out_)
    throw Error("cannot write '" + file + "' in the working directory");
  for (const std::string& c : columns)
    out_ << "  " << c;
  out_.flush();
}

void TextTable::entry(const char* text) {
  out_ << (first_ ? "\n" : "  ") << text;
  first_ = false;
}

TextTable& TextTable::integer(int value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%6d", value);
  entry(buffer);
  return *this;
}

TextTable& TextTable::real(double value) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%15.8e", value);
  entry(buffer);
  return *this;
}

} // namespace tether::utils
