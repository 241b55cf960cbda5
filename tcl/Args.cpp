#include "Args.h"

#include <limits>

#include <cmath>

namespace wrisees {

Args::Args(Tcl_Interp* interp, int objc, Tcl_Obj* const objv[], std::string command)
    : interp_(interp), objc_(objc), objv_(objv), command_(std::move(command)), context_(command_) {}

std::string Args::word(int i) const { return i < objc_ ? Tcl_GetString(objv_[i]) : std::string(); }

std::string Args::peek() const { return more() ? word(static_cast<int>(pos_)) : std::string(); }

void Args::fail(const std::string& msg) const { throw CommandError(context_ + ": " + msg); }

std::vector<std::string> Args::list(const char* what, const std::string& failMsg) {
  const std::string v = str(what);
  int n = 0;
  const char** words = nullptr;
  if (Tcl_SplitList(interp_, v.c_str(), &n, &words) != TCL_OK) fail(failMsg + ", got '" + v + "'");
  std::vector<std::string> out(words, words + n);
  Tcl_Free(reinterpret_cast<char*>(words));
  return out;
}

std::string Args::str(const char* what) {
  if (!more()) fail(std::string("missing ") + what);
  return word(static_cast<int>(pos_++));
}

int Args::integer(const char* what) {
  // Read wide, so that a value beyond 32 bits is an error, not wrapped (Tcl's GetInt takes
  // 3000000000 as -1294967296).
  const long long v = integer64(what);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    --pos_;
    fail(std::string(what) + ": expected an integer from " + std::to_string(std::numeric_limits<int>::min()) + " to " +
         std::to_string(std::numeric_limits<int>::max()) + ", got '" + Tcl_GetString(objv_[pos_]) + "'");
  }
  return static_cast<int>(v);
}

long long Args::integer64(const char* what) {
  if (!more()) fail(std::string("missing ") + what + " (an integer)");
  Tcl_WideInt v;
  Tcl_Obj* o = objv_[pos_];
  if (Tcl_GetWideIntFromObj(nullptr, o, &v) != TCL_OK)
    fail(std::string(what) + ": expected an integer, got '" + Tcl_GetString(o) + "'");
  ++pos_;
  return static_cast<long long>(v);
}

double Args::number(const char* what) {
  if (!more()) fail(std::string("missing ") + what + " (a number)");
  double v;
  Tcl_Obj* o = objv_[pos_];
  if (Tcl_GetDoubleFromObj(nullptr, o, &v) != TCL_OK)
    fail(std::string(what) + ": expected a number, got '" + Tcl_GetString(o) + "'");
  // ±Inf would pass every later range check and surface as a singular system or a NaN.
  if (!std::isfinite(v))
    fail(std::string(what) + ": expected a finite number, got '" + Tcl_GetString(o) + "'");
  ++pos_;
  return v;
}

bool Args::nextIsNumber() const {
  if (!more()) return false;
  double v;
  return Tcl_GetDoubleFromObj(nullptr, objv_[pos_], &v) == TCL_OK;
}

bool Args::nextIsInteger() const {
  if (!more()) return false;
  int v;
  return Tcl_GetIntFromObj(nullptr, objv_[pos_], &v) == TCL_OK;
}

std::vector<double> Args::numberList(const char* what) {
  std::vector<double> out;
  if (!more()) fail(std::string("missing ") + what);
  // One braced list?
  int n = 0;
  Tcl_Obj** elems = nullptr;
  if (!nextIsNumber() && Tcl_ListObjGetElements(nullptr, objv_[pos_], &n, &elems) == TCL_OK) {
    for (int i = 0; i < n; ++i) {
      double v;
      if (Tcl_GetDoubleFromObj(nullptr, elems[i], &v) != TCL_OK)
        fail(std::string(what) + ": expected a list of numbers, got '" + Tcl_GetString(elems[i]) + "'");
      if (!std::isfinite(v))
        fail(std::string(what) + ": expected finite numbers, got '" + Tcl_GetString(elems[i]) + "'");
      out.push_back(v);
    }
    ++pos_;
    return out;
  }
  while (nextIsNumber()) out.push_back(number(what));
  return out;
}

std::vector<int> Args::integerList(const char* what) {
  std::vector<int> out;
  if (!more()) fail(std::string("missing ") + what);
  int n = 0;
  Tcl_Obj** elems = nullptr;
  if (!nextIsInteger() && Tcl_ListObjGetElements(nullptr, objv_[pos_], &n, &elems) == TCL_OK && n > 1) {
    for (int i = 0; i < n; ++i) {
      int v;
      if (Tcl_GetIntFromObj(nullptr, elems[i], &v) != TCL_OK)
        fail(std::string(what) + ": expected a list of integers, got '" + Tcl_GetString(elems[i]) + "'");
      out.push_back(v);
    }
    ++pos_;
    return out;
  }
  while (nextIsInteger()) out.push_back(integer(what));
  return out;
}

bool Args::accept(const char* flag) {
  if (more() && peek() == flag) {
    ++pos_;
    return true;
  }
  return false;
}

}  // namespace wrisees
