// Name -> command and element-type -> factory registries: every command file
// registers its own entries, so new commands and elements (WRI) plug in without edits.
#pragma once
#include <tcl.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "Args.h"

namespace wrisees {

struct Session;
class Element;

using CommandFn = std::function<void(Session&, Args&)>;
using ElementFactory = std::function<std::unique_ptr<Element>(Session&, Args&, int tag)>;

class CommandRegistry {
 public:
  void add(const std::string& name, CommandFn fn) { commands_[name] = std::move(fn); }
  void addElement(const std::string& type, ElementFactory f) { elements_[type] = std::move(f); }
  const std::map<std::string, CommandFn>& commands() const { return commands_; }
  const ElementFactory* element(const std::string& type) const;
  std::string elementTypes() const;

 private:
  std::map<std::string, CommandFn> commands_;
  std::map<std::string, ElementFactory> elements_;
};

/// Every command group adds itself here.
void registerModelCommands(CommandRegistry& r);
void registerElementCommands(CommandRegistry& r);
void registerAnalysisCommands(CommandRegistry& r);
void registerOutputCommands(CommandRegistry& r);
void registerWRICommands(CommandRegistry& r);
void registerBPTSCommands(CommandRegistry& r);
void registerSignalCommands(CommandRegistry& r);
void registerTrainCommands(CommandRegistry& r);
void registerTrackCommands(CommandRegistry& r);

CommandRegistry& commandRegistry();

/// Create the interpreter commands (and OpenSees' puts-to-stderr) in interp.
int installCommands(Tcl_Interp* interp, Session& s);

/// Result helpers.
void setResult(Args& a, const std::vector<double>& v);
void setResult(Args& a, double v);
void setResult(Args& a, int v);
void setResultString(Args& a, const std::string& s);

}  // namespace wrisees
