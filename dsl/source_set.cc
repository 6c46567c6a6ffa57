#include "dsl/source_set.h"

#include <algorithm>

namespace ukemi {

const std::string& SourceSet::Add(const std::string& name, std::string text) {
  const bool fresh = files_.count(name) == 0;
  File& f = files_[name];
  if (fresh) f.order = static_cast<int>(files_.size()) - 1;
  f.text = std::move(text);
  f.line_starts.assign(1, 0);
  for (size_t i = 0; i < f.text.size(); ++i)
    if (f.text[i] == '\n') f.line_starts.push_back(i + 1);
  return f.text;
}

int SourceSet::Order(const std::string& name) const {
  const auto it = files_.find(name);
  return it == files_.end() ? -1 : it->second.order;
}

std::string SourceSet::Line(const std::string& name, int line) const {
  const auto it = files_.find(name);
  if (it == files_.end() || line <= 0) return {};
  const File& f = it->second;
  if (static_cast<size_t>(line) > f.line_starts.size()) return {};
  const size_t start = f.line_starts[static_cast<size_t>(line - 1)];
  size_t end = f.text.find('\n', start);
  if (end == std::string::npos) end = f.text.size();
  std::string out = f.text.substr(start, end - start);
  if (!out.empty() && out.back() == '\r') out.pop_back();
  return out;
}

std::string SourceSet::Text(const SourceLocation& where) const {
  const std::string line = Line(where.file, where.line);
  if (where.column <= 0 || static_cast<size_t>(where.column) > line.size()) return {};
  const size_t start = static_cast<size_t>(where.column - 1);
  return line.substr(start, static_cast<size_t>(std::max(1, where.length)));
}

}  // namespace ukemi
