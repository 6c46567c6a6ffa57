#include "report/slug.h"

namespace ukemi {

std::string Slugify(const std::string& name) {
  std::string out;
  bool pending_sep = false;
  for (unsigned char c : name) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum) {
      pending_sep = !out.empty();
      continue;
    }
    if (pending_sep) out += '_';
    pending_sep = false;
    out += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  }
  return out.empty() ? "scenario" : out;
}

}  // namespace ukemi
