#pragma once
// Where an element of a robot's XML file (URDF, SRDF, MJCF) is, for a diagnostic: TinyXML's row
// and column, moved onto `token` (an attribute's value, a name) when the element's line holds
// it, so that the caret is under the offending text.
#include <tinyxml.h>

#include <algorithm>
#include <string>

#include "engine/common/diagnostic.h"

namespace ukemi {

/// `node`'s place in `path` (whose text is `text`), on `token` of its line when it is there;
/// line 0 for a null node.
inline SourceLocation XmlLocation(const std::string& path, const std::string& text,
                                  const TiXmlNode* node, const std::string& token = {}) {
  SourceLocation loc{path, node ? node->Row() : 0, node ? node->Column() : 0, 1};
  if (node && !token.empty()) {
    const std::string line = LineOf(text, loc.line);
    const size_t at = line.find(token, static_cast<size_t>(std::max(0, loc.column - 1)));
    if (at != std::string::npos) {
      loc.column = static_cast<int>(at) + 1;
      loc.length = static_cast<int>(token.size());
    }
  }
  return loc;
}

}  // namespace ukemi
