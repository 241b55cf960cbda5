// Reading a command's words with clear errors: every failure names the command, the
// argument and what was expected (the Tcl layer turns it into TCL_ERROR).
#pragma once
#include <tcl.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "OptionWords.h"

namespace wrisees {

struct CommandError : std::runtime_error {
  explicit CommandError(const std::string& m) : std::runtime_error(m) {}
};

class Args final : public OptionWords {
 public:
  Args(Tcl_Interp* interp, int objc, Tcl_Obj* const objv[], std::string command);

  const std::string& command() const { return command_; }
  /// Prefix for messages, e.g. "element twoNodeLink 5".
  void setContext(const std::string& c) { context_ = c; }
  const std::string& context() const { return context_; }

  int size() const { return objc_; }
  std::size_t pos() const override { return pos_; }
  void seek(std::size_t p) { pos_ = p; }
  bool more() const override { return static_cast<int>(pos_) < objc_; }
  int remaining() const { return objc_ - static_cast<int>(pos_); }
  std::string peek() const override;
  std::string word(int i) const override;  ///< absolute index
  Tcl_Obj* obj(int i) const { return objv_[i]; }

  std::string str(const char* what) override;
  int integer(const char* what) override;
  long long integer64(const char* what);  ///< a 64-bit integer (counts that may pass 2^31)
  double number(const char* what) override;
  /// The next word if it is a number (does not consume otherwise).
  bool nextIsNumber() const;
  bool nextIsInteger() const;
  /// A braced list of numbers, or consecutive numbers up to the next non-number.
  std::vector<double> numberList(const char* what);
  std::vector<int> integerList(const char* what) override;
  std::vector<std::string> list(const char* what, const std::string& failMsg) override;
  bool accept(const char* flag);  ///< consume the flag if it is next

  [[noreturn]] void fail(const std::string& msg) const override;
  Tcl_Interp* interp() const { return interp_; }

 private:
  Tcl_Interp* interp_;
  int objc_;
  Tcl_Obj* const* objv_;
  std::string command_, context_;
  std::size_t pos_ = 1;
};

}  // namespace wrisees
