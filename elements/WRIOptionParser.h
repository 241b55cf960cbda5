// The words of `element WRI tag wheelNode -rail ... [options]` after the tag -> the element's
// nodes and options, with every check and error text; one parser for wrisees and the plugin.
#pragma once
#include <vector>

#include "OptionWords.h"
#include "WRIOptions.h"

namespace wrisees {

struct WRISpec {
  int wheel = 0;
  std::vector<int> rails;
  WRIOptions options;
};

/// Reads from the wheel node to the end (docs/wri-element.md for the syntax); fails through
/// `a.fail` naming the option and what was expected.
WRISpec parseWRI(OptionWords& a);

}  // namespace wrisees
