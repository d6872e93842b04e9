// Collision meshes: path resolution (relative, file://, package://) and reading with assimp into
// the point sets of the convex hulls PyBullet's URDF importer builds.
#include "sim/mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace selfmodel {
namespace fs = std::filesystem;

namespace {

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// True if `path` (after resolving symbolic links) lies inside `root`.
bool inside(const fs::path& path, const fs::path& root) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  if (ec) return false;
  const fs::path r = fs::weakly_canonical(root, ec);
  if (ec) return false;
  const fs::path rel = p.lexically_relative(r);
  return !rel.empty() && *rel.begin() != "..";
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, bool transform,
             std::vector<std::vector<std::array<double, 3>>>& hulls, bool hull_per_node, std::vector<const aiMesh*>& seen) {
  const aiMatrix4x4 world = parent * node.mTransformation;
  if (node.mNumMeshes > 0) {
    if (hull_per_node || hulls.empty()) hulls.emplace_back();
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
      const aiMesh* mesh = scene.mMeshes[node.mMeshes[m]];
      seen.push_back(mesh);
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        aiVector3D p = mesh->mVertices[v];
        if (transform) p = world * p;
        hulls.back().push_back({p.x, p.y, p.z});
      }
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], world, transform, hulls, hull_per_node, seen);
}

}  // namespace

std::vector<fs::path> package_search_path(const std::vector<fs::path>& yaml_paths) {
  std::vector<fs::path> out = yaml_paths;
  if (const char* env = std::getenv("ROS_PACKAGE_PATH"); env && *env) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':'))
      if (!item.empty()) out.emplace_back(item);
  }
  return out;
}

fs::path resolve_mesh_path(const std::string& filename, const MeshSearch& search) {
  if (filename.empty()) throw MeshError("empty mesh file name");
  const std::string package = "package://", file = "file://";
  if (starts_with(filename, package)) {
    const std::string rest = filename.substr(package.size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size())
      throw MeshError("mesh file name '" + filename + "' must have the form package://NAME/PATH");
    const std::string name = rest.substr(0, slash), rel = rest.substr(slash + 1);
    if (search.package_paths.empty())
      throw MeshError("cannot resolve '" + filename +
                      "': no package search path (set package_paths in the robot YAML or ROS_PACKAGE_PATH)");
    std::string tried;
    for (const auto& dir : search.package_paths) {
      for (const fs::path& root : {dir / name, dir.filename() == name ? dir : fs::path()}) {
        std::error_code ec;
        if (root.empty() || !fs::is_directory(root, ec)) continue;
        const fs::path candidate = (root / rel).lexically_normal();
        if (!inside(candidate, root))
          throw MeshError("mesh path '" + filename + "' escapes its package directory " + root.string());
        return candidate;
      }
      tried += (tried.empty() ? "" : ", ") + dir.string();
    }
    throw MeshError("package '" + name + "' of mesh '" + filename + "' not found in the package search path (" +
                    tried + ")");
  }
  fs::path p = starts_with(filename, file) ? fs::path(filename.substr(file.size())) : fs::path(filename);
  if (p.is_relative()) p = search.urdf_dir / p;
  return p.lexically_normal();
}

std::shared_ptr<const MeshHulls> load_mesh_hulls(const fs::path& file, const std::array<double, 3>& scale) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) throw MeshError("mesh file not found: " + name);
  if (!fs::is_regular_file(file, ec)) throw MeshError("mesh path is not a regular file: " + name);
  const auto size = fs::file_size(file, ec);
  if (ec) throw MeshError("cannot read mesh file " + name + ": " + ec.message());
  if (size == 0) throw MeshError("mesh file is empty: " + name);
  if (size > kMaxMeshFileBytes)
    throw MeshError("mesh file too large: " + name + " (" + std::to_string(size) + " bytes, limit " +
                    std::to_string(kMaxMeshFileBytes) + ")");
  const std::string ext = lower(file.extension().string());
  if (ext != ".obj" && ext != ".stl" && ext != ".dae")
    throw MeshError("unsupported mesh format '" + file.extension().string() + "' of " + name +
                    " (expected .obj, .stl or .dae)");
  for (double s : scale)
    if (!std::isfinite(s) || s == 0.0) throw MeshError("mesh scale must be three finite non-zero numbers (" + name + ")");

  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(name, 0);
  if (!scene || !scene->mRootNode)
    throw MeshError("not a readable " + ext.substr(1) + " mesh: " + name + " (" + importer.GetErrorString() + ")");
  std::size_t count = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) count += scene->mMeshes[m]->mNumVertices;
  if (count == 0) throw MeshError("mesh has no vertices (empty mesh): " + name);
  if (count > kMaxMeshVertices)
    throw MeshError("mesh has " + std::to_string(count) + " vertices, more than the limit of " +
                    std::to_string(kMaxMeshVertices) + ": " + name);

  auto out = std::make_shared<MeshHulls>();
  out->file = file;
  out->nested = ext == ".obj";
  std::vector<const aiMesh*> seen;
  // OBJ: one hull per object node (PyBullet: one per tinyobj shape); STL, DAE: one hull, DAE with
  // its node transforms (PyBullet's Collada loader applies the instances' world transforms).
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), ext == ".dae", out->hulls, out->nested, seen);
  if (ext != ".dae")  // meshes not referenced by any node (assimp always references them for OBJ/STL)
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
      if (std::find(seen.begin(), seen.end(), scene->mMeshes[m]) == seen.end()) {
        out->hulls.emplace_back();
        for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
          const aiVector3D& p = scene->mMeshes[m]->mVertices[v];
          out->hulls.back().push_back({p.x, p.y, p.z});
        }
      }
  std::size_t index = 0;
  for (auto& hull : out->hulls)
    for (auto& p : hull) {
      for (int k = 0; k < 3; ++k) {
        const double c = p[static_cast<std::size_t>(k)] * scale[static_cast<std::size_t>(k)];
        if (!std::isfinite(c))
          throw MeshError("mesh vertex " + std::to_string(index) + " has a non-finite coordinate: " + name);
        if (std::abs(c) > kMaxMeshCoordinate) {
          std::ostringstream msg;
          msg << "mesh vertex " << index << " has coordinate " << c << " m after scaling, beyond the limit of "
              << kMaxMeshCoordinate << " m: " << name;
          throw MeshError(msg.str());
        }
        p[static_cast<std::size_t>(k)] = c;
      }
      ++index;
    }
  out->hulls.erase(std::remove_if(out->hulls.begin(), out->hulls.end(), [](const auto& h) { return h.empty(); }),
                   out->hulls.end());
  return out;
}

}  // namespace selfmodel
