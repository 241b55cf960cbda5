#include "CommandRegistry.h"

#include "Session.h"
#include "wrisees/Error.h"

namespace wrisees {

const ElementFactory* CommandRegistry::element(const std::string& type) const {
  auto it = elements_.find(type);
  return it == elements_.end() ? nullptr : &it->second;
}

std::string CommandRegistry::elementTypes() const {
  std::string s;
  for (auto& [k, v] : elements_) s += (s.empty() ? "" : ", ") + k;
  return s;
}

namespace {

struct Binding {
  Session* session;
  const CommandFn* fn;
  std::string name;
};

/// Core messages that already start with the command name are not prefixed twice.
std::string prefixed(const std::string& cmd, const std::string& msg) {
  if (msg.rfind(cmd + ":", 0) == 0 || msg.rfind(cmd + " ", 0) == 0) return msg;
  return cmd + ": " + msg;
}

int dispatch(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  auto* b = static_cast<Binding*>(cd);
  Args args(interp, objc, objv, b->name);
  Tcl_ResetResult(interp);
  try {
    (*b->fn)(*b->session, args);
    return TCL_OK;
  } catch (const CommandError& e) {
    Tcl_SetObjResult(interp, Tcl_NewStringObj(e.what(), -1));
  } catch (const InputError& e) {
    Tcl_SetObjResult(interp, Tcl_NewStringObj(prefixed(b->name, e.what()).c_str(), -1));
  } catch (const NumericalError& e) {
    Tcl_SetObjResult(interp, Tcl_NewStringObj(prefixed(b->name, e.what()).c_str(), -1));
  } catch (const std::exception& e) {
    Tcl_SetObjResult(interp, Tcl_NewStringObj((b->name + ": internal error: " + e.what()).c_str(), -1));
  }
  return TCL_ERROR;
}

void deleteBinding(ClientData cd) { delete static_cast<Binding*>(cd); }

CommandRegistry& theRegistry() {
  static CommandRegistry r;
  static bool filled = false;
  if (!filled) {
    registerModelCommands(r);
    registerElementCommands(r);
    registerAnalysisCommands(r);
    registerOutputCommands(r);
    registerWRICommands(r);
    registerBPTSCommands(r);
    registerTrackCommands(r);
    registerSignalCommands(r);
    registerTrainCommands(r);
    filled = true;
  }
  return r;
}

// OpenSees writes `puts` without a channel to stderr (its console stream).
const char* kPutsScript = R"tcl(
rename puts ::wrisees::tcl_puts
proc puts {args} {
  set n [llength $args]
  if {$n == 1} { return [::wrisees::tcl_puts stderr [lindex $args 0]] }
  if {$n == 2 && [lindex $args 0] eq "-nonewline"} {
    return [::wrisees::tcl_puts -nonewline stderr [lindex $args 1]]
  }
  return [uplevel 1 [list ::wrisees::tcl_puts {*}$args]]
}
)tcl";

}  // namespace

CommandRegistry& commandRegistry() { return theRegistry(); }

int installCommands(Tcl_Interp* interp, Session& s) {
  CommandRegistry& r = theRegistry();
  for (auto& [name, fn] : r.commands())
    Tcl_CreateObjCommand(interp, name.c_str(), dispatch, new Binding{&s, &fn, name}, deleteBinding);
  Tcl_Eval(interp, "namespace eval ::wrisees {}");
  if (!getenv("WRISEES_PUTS_STDOUT")) return Tcl_Eval(interp, kPutsScript);
  return TCL_OK;
}

void setResult(Args& a, const std::vector<double>& v) {
  Tcl_Obj* list = Tcl_NewListObj(0, nullptr);
  for (double x : v) Tcl_ListObjAppendElement(a.interp(), list, Tcl_NewDoubleObj(x));
  Tcl_SetObjResult(a.interp(), list);
}
void setResult(Args& a, double v) { Tcl_SetObjResult(a.interp(), Tcl_NewDoubleObj(v)); }
void setResult(Args& a, int v) { Tcl_SetObjResult(a.interp(), Tcl_NewIntObj(v)); }
void setResultString(Args& a, const std::string& s) {
  Tcl_SetObjResult(a.interp(), Tcl_NewStringObj(s.c_str(), -1));
}

}  // namespace wrisees
