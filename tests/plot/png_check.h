#pragma once
// Checks that a file is a valid PNG, as tests/plot/plot_test.cc does: the signature, every
// chunk's CRC-32 (computed here bit by bit, independent of zlib), IHDR first (8-bit RGB, not
// interlaced) and IEND last, and IDAT data that inflate to exactly height rows of
// (filter byte + width RGB pixels). Needs zlib.
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ukemi::test {

struct PngInfo {
  bool valid = false;
  std::string error;  ///< Why not valid.
  std::uint32_t width = 0, height = 0;
};

inline std::uint32_t PngCrc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}

inline std::uint32_t PngBe32(const std::string& s, size_t at) {
  std::uint32_t v = 0;
  for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

/// Reads and checks the PNG file at `path`.
inline PngInfo CheckPngFile(const std::filesystem::path& path) {
  PngInfo info;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    info.error = "cannot open " + path.string();
    return info;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string png = ss.str();
  if (png.size() < 8 || png.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0) {
    info.error = "bad signature";
    return info;
  }
  std::vector<std::pair<std::string, std::string>> chunks;
  size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = PngBe32(png, at);
    if (at + 12 + length > png.size()) {
      info.error = "truncated chunk";
      return info;
    }
    std::string type = png.substr(at + 4, 4), data = png.substr(at + 8, length);
    if (PngBe32(png, at + 8 + length) != PngCrc32(type + data)) {
      info.error = "bad CRC of " + type;
      return info;
    }
    chunks.emplace_back(std::move(type), std::move(data));
    at += 12 + length;
  }
  if (at != png.size()) {
    info.error = "trailing bytes";
    return info;
  }
  if (chunks.size() < 3 || chunks.front().first != "IHDR" || chunks.back().first != "IEND" ||
      chunks.front().second.size() != 13) {
    info.error = "no IHDR ... IEND";
    return info;
  }
  const std::string& ihdr = chunks.front().second;
  info.width = PngBe32(ihdr, 0);
  info.height = PngBe32(ihdr, 4);
  if (ihdr[8] != 8 || ihdr[9] != 2 || ihdr[12] != 0) {
    info.error = "not 8-bit RGB non-interlaced";
    return info;
  }
  std::string idat;
  for (const auto& c : chunks)
    if (c.first == "IDAT") idat += c.second;
  const size_t row = 1 + static_cast<size_t>(info.width) * 3;
  std::string raw(row * info.height + 1, '\0');  // One spare byte: more data would be an error.
  uLongf size = static_cast<uLongf>(raw.size());
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                 reinterpret_cast<const Bytef*>(idat.data()),
                 static_cast<uLong>(idat.size())) != Z_OK ||
      size != row * info.height) {
    info.error = "IDAT does not inflate to height x (1 + 3 width) bytes";
    return info;
  }
  info.valid = true;
  return info;
}

}  // namespace ukemi::test
