#pragma once
// Writes an Image as an 8-bit RGB PNG (zlib-compressed, no filtering), atomically.
#include <string>

#include "dsl/sweep/image.h"

namespace ukemi {

/// The PNG file's bytes.
std::string EncodePng(const Image& image);
/// Writes EncodePng(image) to `path` atomically (throws std::runtime_error on failure).
void WritePng(const std::string& path, const Image& image);

}  // namespace ukemi
