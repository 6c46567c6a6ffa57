#pragma once
// An Image as an 8-bit RGB PNG (zlib-compressed, no filtering). Writing the bytes to a file is the
// caller's (report/atomic_write.h).
#include <string>

#include "image/image.h"

namespace ukemi {

/// The PNG file's bytes.
std::string EncodePng(const Image& image);

}  // namespace ukemi
