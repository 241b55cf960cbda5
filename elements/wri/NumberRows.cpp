#include "NumberRows.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "BoundedFile.h"

namespace wri {

std::vector<NumberRow> readNumberRows(const std::string& path, const std::string& what, bool allowHeader) {
  try {
    checkInputFile(path, what, kMaxTextInputBytes);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open " + what + " '" + path + "'");
  std::vector<NumberRow> rows;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    for (char& ch : line)
      if (ch == ',' || ch == ';' || ch == '\t' || ch == '\r') ch = ' ';
    std::istringstream ss(line);
    NumberRow row;
    row.line = lineNo;
    std::string tok;
    while (ss >> tok) {
      // strtod, not stod: stod refuses an underflow (1e-310, a subnormal, is a number), and an
      // overflow (1e999) gets its own message.
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      const std::size_t used = static_cast<std::size_t>(end - tok.c_str());
      if (used == tok.size() && used > 0 && errno == ERANGE && std::fabs(v) == HUGE_VAL)
        throw std::invalid_argument(what + " '" + path + "' line " + std::to_string(lineNo) + ": '" + tok +
                                    "' is beyond the range of a double");
      if (used != tok.size() || used == 0) {
        if (allowHeader && rows.empty() && row.values.empty()) break;  // a header line
        throw std::invalid_argument(what + " '" + path + "' line " + std::to_string(lineNo) + ": '" + tok +
                                    "' is not a number");
      }
      row.values.push_back(v);
    }
    if (!row.values.empty()) rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace wri
