#include "report/xml_escape.h"

namespace ukemi {

std::string XmlEscape(const std::string& text, bool attribute, XmlRules rules) {
  const bool strict = rules == XmlRules::kStrict;
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += strict ? "&apos;" : "'";
        break;
      case '\n':
        out += strict && attribute ? "&#10;" : "\n";
        break;
      case '\t':
        out += strict && attribute ? "&#9;" : "\t";
        break;
      case '\r':
        if (strict) out += "&#13;";
        break;
      default:
        if (c >= 0x20 && (c != 0x7f || !strict)) {
          out += ch;
        } else if (strict) {
          out += '?';  // A control character (kMinimal drops it).
        }
    }
  }
  return out;
}

}  // namespace ukemi
