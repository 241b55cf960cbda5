// OptionWords over plain strings, for front ends that hand the parser words, not Tcl objects
// (the OpenSees plugin reads every word with OPS_GetString); numbers parsed as Tcl would.
#pragma once
#include <string>
#include <vector>

#include "OptionWords.h"

namespace wrisees {

class StringWords final : public OptionWords {
 public:
  /// `context` prefixes every message, e.g. "element WRI 90011".
  StringWords(std::vector<std::string> words, std::string context)
      : words_(std::move(words)), context_(std::move(context)) {}

  bool more() const override { return pos_ < words_.size(); }
  std::string peek() const override { return more() ? words_[pos_] : std::string(); }
  std::size_t pos() const override { return pos_; }
  std::string word(int i) const override;
  std::string str(const char* what) override;
  int integer(const char* what) override;
  double number(const char* what) override;
  /// A word holding several integers (a braced Tcl list arrives as one word), or consecutive
  /// integer words up to the next non-integer.
  std::vector<int> integerList(const char* what) override;
  /// Splits the next word at white space (braces inside the list are not interpreted).
  std::vector<std::string> list(const char* what, const std::string& failMsg) override;
  [[noreturn]] void fail(const std::string& msg) const override;

  /// Whole-word parses with Tcl 8.6's rules for the cases scripts use (decimal, 0x and
  /// leading-zero octal integers; leading/trailing white space allowed).
  static bool parseInt(const std::string& s, int& v);
  static bool parseDouble(const std::string& s, double& v);
  static std::vector<std::string> splitWhite(const std::string& s);

 private:
  std::vector<std::string> words_;
  std::string context_;
  std::size_t pos_ = 0;
};

}  // namespace wrisees
