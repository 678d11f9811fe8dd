#pragma once
// The scenario text parsed into its one YAML document, with a document loop that cannot spin.
//
// yaml-cpp 0.7's YAML::LoadAll loops "while the parser yields a document"; on some inputs (a lone ',' at
// the top level) the parser yields an empty document without consuming the token that stopped it, so
// LoadAll appends null documents forever and memory grows until the kernel kills the process. This reader
// walks the documents itself and stops with a syntax error as soon as a document starts where the previous
// one started (no token was consumed), so the number of documents it looks at is bounded by the text.
#include <yaml-cpp/yaml.h>

#include <string>

namespace pdamp::loader {

// The one document of `text`. Throws InputError naming `file` (and the line) for a YAML syntax error, an
// input the parser cannot advance through, an empty text and a text with more than one document.
YAML::Node loadSingleDocument(const std::string& text, const std::string& file);

} // namespace pdamp::loader
