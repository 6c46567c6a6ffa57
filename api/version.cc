#include "ukemi/version.h"

namespace ukemi {

const char* LibraryVersion() { return UKEMI_VERSION_STRING; }

}  // namespace ukemi
