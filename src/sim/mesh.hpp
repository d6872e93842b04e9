#pragma once
// Private: collision meshes (assimp) and their paths, as PyBullet's URDF importer uses them.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace selfmodel {

/// Limits on a collision mesh file (docs/robots.md).
constexpr std::uintmax_t kMaxMeshFileBytes = 32u << 20;  ///< 32 MiB
constexpr std::size_t kMaxMeshVertices = 200000;         ///< vertices read from one file
constexpr double kMaxMeshCoordinate = 1.0e3;             ///< |coordinate| in m, after scaling

/// A bad mesh or mesh path; the caller adds the URDF file and element.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where mesh file names are looked up.
struct MeshSearch {
  std::filesystem::path urdf_dir;                     ///< relative names resolve here
  std::vector<std::filesystem::path> package_paths;   ///< for package://NAME/...
};

/// The point sets of a mesh's convex hulls, as PyBullet builds them: an OBJ file gives one hull
/// per object (nested in a compound), an STL or DAE file one hull. Points are scaled, in the
/// collision frame, in file order.
struct MeshHulls {
  std::filesystem::path file;
  std::vector<std::vector<std::array<double, 3>>> hulls;
  bool nested = false;  ///< OBJ: the hulls sit in a compound of their own (PyBullet)
};

/// Search path for package:// names: `yaml_paths` (robot YAML `package_paths`, already absolute)
/// followed by the entries of ROS_PACKAGE_PATH.
std::vector<std::filesystem::path> package_search_path(const std::vector<std::filesystem::path>& yaml_paths);

/// Resolves a URDF mesh file name: `package://NAME/rest` (NAME found as a directory in, or as
/// the last component of, a search-path entry; the result must stay inside that package),
/// `file://PATH`, an absolute path, or a path relative to the URDF's directory. Throws MeshError.
std::filesystem::path resolve_mesh_path(const std::string& filename, const MeshSearch& search);

/// Reads a collision mesh (OBJ, STL ASCII or binary, DAE) with assimp and checks it (size, vertex
/// count, finite and bounded coordinates). Throws MeshError.
std::shared_ptr<const MeshHulls> load_mesh_hulls(const std::filesystem::path& file, const std::array<double, 3>& scale);

}  // namespace selfmodel
