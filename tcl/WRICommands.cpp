// `element WRI tag wheelNode -rail n1 ... nN -v V -side left|right [options]`: the
// wheel-rail interaction element (docs/commands.md §WRI, docs/wri-element.md). The words are
// read by the interpreter-neutral parser (elements/WRIOptionParser.h) that a plugin shares.
#include "CommandRegistry.h"
#include "Session.h"
#include "WRIElement.h"
#include "WRIOptionParser.h"

namespace wrisees {

namespace {

std::unique_ptr<Element> makeWRI(Session& s, Args& a, int tag) {
  if (s.ndm != 3 || s.ndf != 6) a.fail("needs model BasicBuilder -ndm 3 -ndf 6");
  WRISpec w = parseWRI(a);
  // -connect window|segments and -window shape the plugin's OpenSees elements only: wrisees
  // assembles the active segment whatever the layout, so they leave its numbers unchanged.
  if (w.options.connect == WRIConnect::All)
    a.fail("-connect all is the OpenSees plugin's naive layout (one element over every rail node, kept to "
           "measure it); wrisees always assembles only the active segment: give -connect window or segments, or leave it out");
  return std::make_unique<WRIElement>(tag, w.wheel, std::move(w.rails), std::move(w.options));
}

}  // namespace

void registerWRICommands(CommandRegistry& r) { r.addElement("WRI", makeWRI); }

}  // namespace wrisees
