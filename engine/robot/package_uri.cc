#include "engine/robot/package_uri.h"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;

namespace ukemi {

PackageLookup FindPackage(const std::string& package, const std::string& urdf_path) {
  PackageLookup out;
  const fs::path urdf_dir = fs::absolute(urdf_path).parent_path();
  for (fs::path dir = urdf_dir; !dir.empty(); dir = dir.parent_path()) {
    out.searched.push_back(dir.lexically_normal().string());
    const fs::path xml = dir / "package.xml";
    std::error_code ec;
    if (fs::is_regular_file(xml, ec)) {
      std::ifstream in(xml);
      const std::string content((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
      if (content.find("<name>" + package + "</name>") != std::string::npos) {
        out.dir = dir.lexically_normal().string();
        return out;
      }
    }
    if (dir.filename() == package) {
      out.dir = dir.lexically_normal().string();
      return out;
    }
    if (fs::is_directory(dir / package, ec)) {
      out.dir = (dir / package).lexically_normal().string();
      return out;
    }
    if (dir == dir.root_path()) break;
  }
  return out;
}

std::string PackageOf(const std::string& uri) {
  const std::string kPackage = "package://";
  if (uri.rfind(kPackage, 0) != 0) return "";
  const std::string rest = uri.substr(kPackage.size());
  return rest.substr(0, rest.find('/'));
}

std::string ResolveUri(const std::string& uri, const std::string& urdf_path) {
  const fs::path urdf_dir = fs::absolute(urdf_path).parent_path();
  const std::string kPackage = "package://", kFile = "file://";
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const size_t slash = rest.find('/');
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    const PackageLookup found = FindPackage(rest.substr(0, slash), urdf_path);
    if (found.dir) return (fs::path(*found.dir) / inside).lexically_normal().string();
    return (urdf_dir / inside).lexically_normal().string();
  }
  if (uri.rfind(kFile, 0) == 0) return uri.substr(kFile.size());
  if (fs::path(uri).is_absolute()) return uri;
  return (urdf_dir / uri).lexically_normal().string();
}

}  // namespace ukemi
