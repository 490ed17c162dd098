#pragma once
// A text table in the layout of preCICE's own log files (iterations, convergence, watch points),
// so scripts written for those read Tether's: every header name after two spaces; each row on a
// new line, entries separated by two spaces, integers 6 wide, reals 15 wide in scientific
// notation with 8 digits; the file ends without a newline. Rows are flushed as they end, so a
// crashed run keeps its history.
#include <fstream>
#include <string>
#include <vector>

namespace tether::utils {

class TextTable {
public:
  TextTable() = default;
  /// Creates `file` with the header; throws if it cannot be written.
  TextTable(const std::string& file, const std::vector<std::string>& columns);

  bool isOpen() const { return out_.is_open(); }
  TextTable& integer(int value);
  TextTable& real(double value);
  void endRow() { out_.flush(), first_ = true; }

private:
  void entry(const char* text);
  std::ofstream out_;
  bool first_ = true;
};

} // namespace tether::utils
