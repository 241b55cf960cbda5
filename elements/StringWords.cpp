#include "StringWords.h"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

#include "wrisees/Error.h"

namespace wrisees {

namespace {

bool onlySpaceFrom(const char* p) {
  while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
  return *p == '\0';
}

}  // namespace

bool StringWords::parseInt(const std::string& s, int& v) {
  const char* b = s.c_str();
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(b, &end, 0);
  if (end == b || errno == ERANGE || x < INT_MIN || x > INT_MAX || !onlySpaceFrom(end)) return false;
  v = static_cast<int>(x);
  return true;
}

bool StringWords::parseDouble(const std::string& s, double& v) {
  const char* b = s.c_str();
  char* end = nullptr;
  v = std::strtod(b, &end);
  return end != b && onlySpaceFrom(end);
}

std::vector<std::string> StringWords::splitWhite(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string StringWords::word(int i) const {
  return i >= 0 && static_cast<std::size_t>(i) < words_.size() ? words_[i] : std::string();
}

void StringWords::fail(const std::string& msg) const { throw InputError(context_ + ": " + msg); }

std::string StringWords::str(const char* what) {
  if (!more()) fail(std::string("missing ") + what);
  return words_[pos_++];
}

int StringWords::integer(const char* what) {
  if (!more()) fail(std::string("missing ") + what + " (an integer)");
  int v;
  if (!parseInt(words_[pos_], v)) fail(std::string(what) + ": expected an integer, got '" + words_[pos_] + "'");
  ++pos_;
  return v;
}

double StringWords::number(const char* what) {
  if (!more()) fail(std::string("missing ") + what + " (a number)");
  double v;
  if (!parseDouble(words_[pos_], v)) fail(std::string(what) + ": expected a number, got '" + words_[pos_] + "'");
  // ±Inf would pass every later range check and surface as a singular system or a NaN.
  if (!std::isfinite(v)) fail(std::string(what) + ": expected a finite number, got '" + words_[pos_] + "'");
  ++pos_;
  return v;
}

std::vector<int> StringWords::integerList(const char* what) {
  std::vector<int> out;
  if (!more()) fail(std::string("missing ") + what);
  int v;
  if (!parseInt(words_[pos_], v)) {
    const std::vector<std::string> items = splitWhite(words_[pos_]);
    if (items.size() > 1) {
      for (const std::string& s : items) {
        if (!parseInt(s, v)) fail(std::string(what) + ": expected a list of integers, got '" + s + "'");
        out.push_back(v);
      }
      ++pos_;
      return out;
    }
  }
  while (more() && parseInt(words_[pos_], v)) {
    out.push_back(v);
    ++pos_;
  }
  return out;
}

std::vector<std::string> StringWords::list(const char* what, const std::string& failMsg) {
  const std::string v = str(what);
  for (char c : v)
    if (c == '{' || c == '}' || c == '"') fail(failMsg + " without braces or quotes inside, got '" + v + "'");
  return splitWhite(v);
}

}  // namespace wrisees
