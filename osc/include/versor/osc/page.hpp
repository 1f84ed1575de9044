// The browser surface's page layout (docs/browser.md): the patch's [[osc.page]] tables, each a control of
// the page in the order given, with a label and a group; without them the page lays itself out from the
// OSCQuery tree. Served as /web/layout.json with what the page cannot read from the tree: the patch's
// name and which entities sound (carry a voice).
//
//     [[osc.page]]
//     address = "/voice/tone/frequency"   # a node of the address space (docs/osc.md)
//     label = "pitch"                     # shown instead of the address (default: its last part)
//     group = "sound"                     # the heading it is shown under (default: "page")
//
//     auto layout = versor::osc::page_layout(scene.patch());   // layout.json, layout.errors
#pragma once

#include <string>
#include <vector>
#include <versor/scene/patch.hpp>

namespace versor::osc {

struct PageLayout {
  // {"title": ..., "sounding": [entity...], "controls": [{"address", "label", "group"}...] or null}
  std::string json;
  std::vector<std::string> errors;  // each with the file, line and key
};

[[nodiscard]] PageLayout page_layout(const scene::Patch& patch);

}  // namespace versor::osc
