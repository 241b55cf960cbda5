// The words of one command as an option parser reads them, each failure naming the argument:
// the wrisees interpreter implements it over Tcl objects (tcl/Args.h), a plugin over OPS_Get*.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace wrisees {

class OptionWords {
 public:
  virtual ~OptionWords() = default;
  virtual bool more() const = 0;
  virtual std::string peek() const = 0;
  virtual std::size_t pos() const = 0;
  virtual std::string word(int i) const = 0;  ///< absolute index
  virtual std::string str(const char* what) = 0;
  virtual int integer(const char* what) = 0;
  virtual double number(const char* what) = 0;  ///< finite
  /// A braced list of integers, or consecutive integers up to the next non-integer.
  virtual std::vector<int> integerList(const char* what) = 0;
  /// The next word taken as a list (e.g. a braced Tcl list) and split into its elements;
  /// fails with `failMsg` (prefixed by the context) if it is not one.
  virtual std::vector<std::string> list(const char* what, const std::string& failMsg) = 0;
  [[noreturn]] virtual void fail(const std::string& msg) const = 0;
};

}  // namespace wrisees
