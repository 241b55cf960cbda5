// The wrisees interpreter: a Tcl shell with the OpenSees commands, used like OpenSees
// (`wrisees script.tcl args...`, or interactive with no script).
#include <tcl.h>

#include <cstdio>

#include "CommandRegistry.h"
#include "Session.h"

namespace {

wrisees::Session* theSession = nullptr;

int appInit(Tcl_Interp* interp) {
  if (Tcl_Init(interp) == TCL_ERROR) return TCL_ERROR;
  theSession = new wrisees::Session();
  if (wrisees::installCommands(interp, *theSession) != TCL_OK) return TCL_ERROR;
  Tcl_SetVar(interp, "tcl_rcFileName", "~/.wriseesrc", TCL_GLOBAL_ONLY);
  return TCL_OK;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 1)
    std::fprintf(stderr, "wrisees %s - OpenSees-compatible train-track-bridge interpreter\n",
                 "0.1.0");
  Tcl_Main(argc, argv, appInit);
  return 0;
}
