#include "sweep/shard.h"

#include <charconv>

namespace ukemi {

std::optional<Shard> Shard::Parse(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  Shard s;
  const char* b = text.data();
  const char* e = b + text.size();
  const auto k = std::from_chars(b, b + slash, s.index);
  const auto n = std::from_chars(b + slash + 1, e, s.count);
  if (k.ec != std::errc() || k.ptr != b + slash || n.ec != std::errc() || n.ptr != e ||
      slash == 0 || s.count == 0 || s.index >= s.count)
    return std::nullopt;
  return s;
}

std::string Shard::Name() const { return std::to_string(index) + "-of-" + std::to_string(count); }

}  // namespace ukemi
