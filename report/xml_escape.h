#pragma once
// The one XML escaper of the outputs: the run's junit.xml and the merged sweep's junit.xml
// (through the JUnit writer, junit_document.h).
#include <string>

namespace ukemi {

/// The rules XmlEscape applies.
enum class XmlRules {
  /// &, <, >, ", ' as entities; CR as &#13;; LF and tab kept in text and, in an attribute value
  /// (where a parser would fold them into spaces), as &#10; and &#9;; the other characters XML
  /// 1.0 forbids (control characters, DEL) as '?'. The run's junit.xml.
  kStrict,
  /// &, <, >, " as entities; LF and tab kept, in text and in attribute values alike; every
  /// other character below 0x20, CR too, dropped; ' and DEL kept. The merged sweep's junit.xml,
  /// whose bytes stay as they were.
  kMinimal,
};

/// Escapes text for XML content or, with `attribute`, for an attribute value (only kStrict tells
/// the two apart), by `rules`.
std::string XmlEscape(const std::string& text, bool attribute = false,
                      XmlRules rules = XmlRules::kStrict);

}  // namespace ukemi
