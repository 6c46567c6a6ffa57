#include "engine/robot/package_uri.h"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;

namespace ukemi {

std::string ResolveUri(const std::string& uri, const std::string& urdf_path) {
  const fs::path urdf_dir = fs::absolute(urdf_path).parent_path();
  const std::string kPackage = "package://", kFile = "file://";
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (fs::path dir = urdf_dir; !dir.empty(); dir = dir.parent_path()) {
      const fs::path xml = dir / "package.xml";
      if (fs::is_regular_file(xml)) {
        std::ifstream in(xml);
        const std::string content((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
        if (content.find("<name>" + package + "</name>") != std::string::npos)
          return (dir / inside).lexically_normal().string();
      }
      if (dir.filename() == package) return (dir / inside).lexically_normal().string();
      if (fs::is_directory(dir / package))
        return (dir / package / inside).lexically_normal().string();
      if (dir == dir.root_path()) break;
    }
    return (urdf_dir / inside).lexically_normal().string();
  }
  if (uri.rfind(kFile, 0) == 0) return uri.substr(kFile.size());
  if (fs::path(uri).is_absolute()) return uri;
  return (urdf_dir / uri).lexically_normal().string();
}

}  // namespace ukemi
