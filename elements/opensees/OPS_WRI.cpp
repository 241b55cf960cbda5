// `element WRI tag wheelNode -rail ... [options]` in OpenSees: the loader calls OPS_WRI with the
// cursor on the tag (docs/opensees-plugin.md); the words go through wrisees' own WRI parser.
#include <Domain.h>
#include <OPS_Globals.h>
#include <elementAPI.h>

#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "StringWords.h"
#include "WRIOpenSees.h"
#include "WRIOptionParser.h"
#include "wrisees/Error.h"

namespace {

using wrisees::InputError;

/// Hidden segment elements take free negative tags, which no script uses.
int freeNegativeTag(Domain* d) {
  static int next = -1;
  while (d->getElement(next) != nullptr) --next;
  return next--;
}

void* makeWRI() {
  int tag = 0, one = 1;
  if (OPS_GetIntInput(&one, &tag) != 0) throw InputError("element WRI: expected an integer element tag");
  const std::string who = "element WRI " + std::to_string(tag);
  std::vector<std::string> words;
  while (OPS_GetNumRemainingInputArgs() > 0) {
    const char* w = OPS_GetString();
    if (!w) break;
    words.emplace_back(w);
  }
  if (OPS_GetNDM() != 3 || OPS_GetNDF() != 6) throw InputError(who + ": needs model BasicBuilder -ndm 3 -ndf 6");
  Domain* d = OPS_GetDomain();
  if (!d) throw InputError(who + ": no domain");
  if (d->getElement(tag) != nullptr) throw InputError(who + ": an element with tag " + std::to_string(tag) + " exists already");
  wrisees::StringWords a(std::move(words), who);
  wrisees::WRISpec spec = wrisees::parseWRI(a);
  const wrisees::WRIConnect layout = spec.options.connect;
  auto shared = std::make_shared<wrisees::WRIOpenSeesShared>(tag, std::move(spec.options), spec.wheel, spec.rails);
  // OpenSees cannot redo a step with another tangent by itself: -fallback n switches to the
  // reference tangent inside the step (and a failed, reverted step is retried with it).
  shared->contact.setFallbackInStep(true);
  shared->setUp(d);
  using L = wrisees::WRIOpenSees::Layout;
  if (layout == wrisees::WRIConnect::All) return new wrisees::WRIOpenSees(tag, shared, L::All);
  if (layout == wrisees::WRIConnect::Window) return new wrisees::WRIOpenSees(tag, shared, L::Window);
  const int nSeg = shared->contact.numSegments();
  for (int k = 1; k < nSeg; ++k) {
    auto* e = new wrisees::WRIOpenSees(freeNegativeTag(d), shared, L::Segment, k);
    if (!d->addElement(e)) {
      delete e;
      throw InputError(who + ": could not add the element of rail segment " + std::to_string(k));
    }
  }
  return new wrisees::WRIOpenSees(tag, shared, L::Segment, 0);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void* OPS_WRI() {
  if (OPS_GetNumRemainingInputArgs() == 0) return new wrisees::WRIOpenSees();
  try {
    return makeWRI();
  } catch (const std::exception& e) {
    opserr << "WARNING " << e.what() << endln;
    return nullptr;
  }
}
