// Mesh file lookup and bounding boxes; see include/gaittune/model/mesh_bounds.hpp.
#include "gaittune/model/mesh_bounds.hpp"

#include <assimp/config.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gaittune {
namespace fs = std::filesystem;
namespace {

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

bool isDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// The <name> of a ROS package.xml, trimmed; "" when there is none. A text search is enough: the element is
// plain text in every package.xml format (1–3), and a wrong answer only means the package is not found here.
std::string packageName(const fs::path& packageXml) {
  std::ifstream in(packageXml);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const size_t a = s.find("<name>");
  if (a == std::string::npos) return "";
  const size_t b = s.find("</name>", a);
  if (b == std::string::npos) return "";
  std::string name = s.substr(a + 6, b - a - 6);
  const char* space = " \t\r\n";
  const size_t first = name.find_first_not_of(space);
  if (first == std::string::npos) return "";
  return name.substr(first, name.find_last_not_of(space) - first + 1);
}

void accumulate(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, MeshBounds& out) {
  const aiMatrix4x4 T = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh* mesh = scene.mMeshes[node.mMeshes[k]];
    if (!mesh) continue;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = T * mesh->mVertices[v];
      const Vec3 x(p.x, p.y, p.z);
      if (!x.allFinite()) continue;
      out.lo = out.vertices == 0 ? x : Vec3(out.lo.cwiseMin(x));
      out.hi = out.vertices == 0 ? x : Vec3(out.hi.cwiseMax(x));
      ++out.vertices;
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    if (node.mChildren[c]) accumulate(scene, *node.mChildren[c], T, out);
}

}  // namespace

std::string resolveMeshPath(const std::string& filename, const std::string& urdfPath) {
  const fs::path urdfDir = fs::absolute(fs::path(urdfPath)).parent_path();
  const std::string pkgScheme = "package://", fileScheme = "file://";
  if (filename.rfind(pkgScheme, 0) == 0) {
    const std::string rest = filename.substr(pkgScheme.size());
    const size_t slash = rest.find('/');
    const std::string pkg = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (pkg.empty()) return "";
    std::string firstCandidate;
    for (fs::path dir = urdfDir;; dir = dir.parent_path()) {
      std::vector<fs::path> roots;
      if (dir.filename() == pkg || packageName(dir / "package.xml") == pkg) roots.push_back(dir);
      if (isDirectory(dir / pkg)) roots.push_back(dir / pkg);
      // A package checked out under another folder name (a workspace's src/ holding several packages).
      std::error_code ec;
      for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
           it.increment(ec))
        if (it->path().filename() != pkg && isDirectory(it->path()) && packageName(it->path() / "package.xml") == pkg)
          roots.push_back(it->path());
      for (const fs::path& r : roots) {
        const fs::path candidate = r / inside;
        if (isFile(candidate)) return candidate.lexically_normal().string();
        if (firstCandidate.empty()) firstCandidate = candidate.lexically_normal().string();
      }
      if (dir == dir.parent_path() || dir.empty()) break;
    }
    return firstCandidate;
  }
  if (filename.rfind(fileScheme, 0) == 0) return filename.substr(fileScheme.size());
  const fs::path p(filename);
  if (p.is_absolute()) return p.string();
  return (urdfDir / p).lexically_normal().string();
}

std::optional<MeshBounds> readMeshBounds(const std::string& path, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<MeshBounds> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (path.empty()) return fail("the package was not found");
  if (!isFile(path)) return fail("no such file");
  try {
    Assimp::Importer importer;
    // A URDF mesh is in its link's coordinates as stored: assimp would turn a Collada file's Z_UP into its own
    // Y-up convention (ROS viewers switch that off too). Its <unit> scale is kept: that is the file's metre.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    // No post-processing: the vertices as stored are all a bounding box needs.
    const aiScene* scene = importer.ReadFile(path, 0);
    if (!scene || !scene->mRootNode) return fail(std::string("assimp cannot read it: ") + importer.GetErrorString());
    MeshBounds b;
    accumulate(*scene, *scene->mRootNode, aiMatrix4x4(), b);
    if (b.vertices == 0) return fail("it holds no vertices");
    return b;
  } catch (const std::exception& e) {
    return fail(std::string("assimp failed: ") + e.what());
  } catch (...) {
    return fail("assimp failed");
  }
}

}  // namespace gaittune
