// A fast reader for the plain subset of YAML that eigenhand's writers emit
// (block maps and lists by indentation, one-line flow maps and lists, plain
// scalars, comments): it gives the same events, with the same marks, as
// yaml-cpp's parser, about ten times faster. Anything else (quotes, anchors
// and aliases, tags, multi-line flows or scalars, block scalars, empty
// values, tabs, CR, non-ASCII bytes, several documents, ...) stops it with
// FastYamlUnsupported, possibly after some events: the caller then reads the
// whole text again with yaml-cpp. It never reports a syntax error itself.
#pragma once

#include <string_view>

namespace YAML {
class EventHandler;
}

namespace eigenhand::io {

struct FastYamlUnsupported {};

// Emits the events of the first (only) document of `text` to `handler`.
void scan_fast_yaml(std::string_view text, YAML::EventHandler& handler);

}  // namespace eigenhand::io
