// Reading one URDF link: inertial (file or collision-derived), collision shapes (primitives and
// meshes), and PyBullet's <contact> extension (read with TinyXML, which urdfdom also uses).
#include "sim/urdf_links.hpp"

#include <tinyxml.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>

#include "selfmodel/core/error.hpp"
#include "sim/bullet.hpp"
#include "sim/shapes.hpp"

namespace selfmodel {
namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, const std::string& where, const std::string& rule) {
  throw RobotError(file.string() + ": " + where + ": " + rule);
}

bool finite3(double a, double b, double c) {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}

std::array<double, 4> quat_of(const urdf::Rotation& r) { return {r.x, r.y, r.z, r.w}; }

Eigen::Quaterniond eq(const std::array<double, 4>& q) { return Eigen::Quaterniond(q[3], q[0], q[1], q[2]); }

void check_pose(const fs::path& file, const std::string& where, const urdf::Pose& p) {
  if (!finite3(p.position.x, p.position.y, p.position.z))
    fail(file, where, "origin xyz must be finite numbers");
  if (!std::isfinite(p.rotation.x) || !std::isfinite(p.rotation.y) || !std::isfinite(p.rotation.z) ||
      !std::isfinite(p.rotation.w))
    fail(file, where, "origin rpy must be finite numbers");
}

PrincipalAxes principal_axes(const Eigen::Matrix3d& inertia) {
  // PyBullet (BulletURDFImporter::getMassAndInertia) diagonalises with btMatrix3x3::diagonalize
  // (Jacobi rotations, threshold 1e-6, 30 sweeps) and rotates the inertial frame by the result.
  // The principal frame is observable (the base pose and the torso orientation are those of the
  // base's inertial frame), so the same routine is used here: Jacobi rotations keep the axes
  // near the file's axes and never reflect them. A sorted eigen-decomposition picks other axes
  // (eigenvector signs and order are arbitrary), which placed the base rotated by pi.
  btMatrix3x3 tensor(inertia(0, 0), inertia(0, 1), inertia(0, 2), inertia(1, 0), inertia(1, 1), inertia(1, 2),
                     inertia(2, 0), inertia(2, 1), inertia(2, 2));
  btMatrix3x3 rot;
  tensor.diagonalize(rot, btScalar(1.0e-6), 30);
  PrincipalAxes out;
  for (int i = 0; i < 3; ++i) {
    out.moments[i] = tensor[i][i];
    for (int j = 0; j < 3; ++j) out.rotation(i, j) = rot[i][j];
  }
  return out;
}

void read_link_physics(const fs::path& file, const urdf::Link& link, UrdfOptions& options, LinkInfo& info,
                       LinkDesc& desc) {
  const std::string where = "link '" + link.name + "'";
  if (link.inertial) {
    const auto& in = *link.inertial;
    check_pose(file, where + " <inertial><origin>", in.origin);
    if (!std::isfinite(in.mass)) fail(file, where + " <mass>", "mass must be a finite number");
    if (in.mass < 0) fail(file, where + " <mass>", "mass must be >= 0 (found " + std::to_string(in.mass) + ")");
    const double v[6] = {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
    for (double x : v)
      if (!std::isfinite(x)) fail(file, where + " <inertia>", "inertia entries must be finite numbers");
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    info.mass = in.mass;
    desc.inertial_xyz = {in.origin.position.x, in.origin.position.y, in.origin.position.z};
    Eigen::Quaterniond q = eq(quat_of(in.origin.rotation));
    if (options.inertia_from_collision) {
      // PyBullet without URDF_USE_INERTIA_FROM_FILE: the tensor is ignored, the inertial frame
      // is the file's origin, the inertia comes from the collision shapes (below).
      info.inertia_diagonal = {0, 0, 0};
    } else if (in.mass == 0.0) {
      if (I.cwiseAbs().maxCoeff() != 0.0)
        fail(file, where + " <inertia>",
             "a massless link (mass 0) must have zero inertia (massless links are allowed only as "
             "joint intermediates)");
      info.inertia_diagonal = {0, 0, 0};
    } else {
      Eigen::Vector3d d;
      const bool diagonal = in.ixy == 0.0 && in.ixz == 0.0 && in.iyz == 0.0;
      if (diagonal) {
        d = I.diagonal();
      } else {
        const PrincipalAxes pa = principal_axes(I);
        d = pa.moments;
        q = q * Eigen::Quaterniond(pa.rotation);
      }
      if (d.minCoeff() <= 0.0)
        fail(file, where + " <inertia>",
             "inertia must be positive definite (principal moments > 0); to compute it from the collision "
             "shapes and the mass as PyBullet's loadURDF does by default, set 'inertia: collision' in the "
             "robot YAML");
      const double tol = 1e-9 * d.sum();
      if (d[0] + d[1] < d[2] - tol || d[0] + d[2] < d[1] - tol || d[1] + d[2] < d[0] - tol)
        fail(file, where + " <inertia>",
             "principal moments violate the triangle inequality (each must be <= the sum of the others)");
      info.inertia_diagonal = {d[0], d[1], d[2]};
    }
    q.normalize();
    desc.inertial_quat = {q.x(), q.y(), q.z(), q.w()};
    info.com = desc.inertial_xyz;
  }
  for (const auto& col : link.collision_array) {
    if (!col || !col->geometry) fail(file, where + " <collision>", "collision without geometry");
    const std::string cw = where + " <collision" + (col->name.empty() ? "" : " name='" + col->name + "'") + ">";
    check_pose(file, cw + " <origin>", col->origin);
    ShapeDesc s;
    s.xyz = {col->origin.position.x, col->origin.position.y, col->origin.position.z};
    s.quat = quat_of(col->origin.rotation);
    switch (col->geometry->type) {
      case urdf::Geometry::SPHERE: {
        const auto& g = static_cast<const urdf::Sphere&>(*col->geometry);
        if (!std::isfinite(g.radius) || g.radius <= 0) fail(file, cw, "sphere radius must be a finite number > 0");
        s.kind = ShapeDesc::Kind::kSphere;
        s.radius = g.radius;
        break;
      }
      case urdf::Geometry::BOX: {
        const auto& g = static_cast<const urdf::Box&>(*col->geometry);
        if (!finite3(g.dim.x, g.dim.y, g.dim.z) || g.dim.x <= 0 || g.dim.y <= 0 || g.dim.z <= 0)
          fail(file, cw, "box size must be three finite numbers > 0");
        s.kind = ShapeDesc::Kind::kBox;
        s.half_extents = {0.5 * g.dim.x, 0.5 * g.dim.y, 0.5 * g.dim.z};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& g = static_cast<const urdf::Cylinder&>(*col->geometry);
        const bool capsule = col->name == "capsule" || col->name == "capsule_z";
        if (!std::isfinite(g.radius) || g.radius <= 0) fail(file, cw, "cylinder radius must be a finite number > 0");
        if (!std::isfinite(g.length) || g.length < 0 || (!capsule && g.length == 0))
          fail(file, cw, "cylinder length must be a finite number > 0 (>= 0 for capsules)");
        s.kind = col->name == "capsule"     ? ShapeDesc::Kind::kMultiSphere
                 : col->name == "capsule_z" ? ShapeDesc::Kind::kCapsuleZ
                 : options.cylinder_hull    ? ShapeDesc::Kind::kCylinderHull
                                            : ShapeDesc::Kind::kCylinder;
        s.radius = g.radius;
        s.length = g.length;
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& g = static_cast<const urdf::Mesh&>(*col->geometry);
        const std::string mw = cw + " <mesh filename='" + g.filename + "'>";
        try {
          const fs::path path = resolve_mesh_path(g.filename, options.mesh);
          const std::array<double, 3> scale{g.scale.x, g.scale.y, g.scale.z};
          auto& cached = options.cache[{path.string(), scale}];
          if (!cached) cached = load_mesh_hulls(path, scale);
          s.mesh = cached;
        } catch (const MeshError& e) {
          fail(file, mw, e.what());
        }
        s.kind = ShapeDesc::Kind::kMesh;
        break;
      }
      default:
        fail(file, cw, "unknown collision geometry type");
    }
    desc.shapes.push_back(s);
  }
  if (options.inertia_from_collision && info.mass > 0) info.inertia_diagonal = collision_inertia(desc, info.mass);
}

namespace {

// A <contact> child's value attribute (PyBullet's UrdfParser requires it).
double contact_value(const fs::path& file, const std::string& where, const TiXmlElement& e) {
  const char* v = e.Attribute("value");
  if (!v) fail(file, where + " <" + e.ValueStr() + ">", "needs a value attribute");
  char* end = nullptr;
  const double x = std::strtod(v, &end);
  if (end == v || *end != '\0' || !std::isfinite(x))
    fail(file, where + " <" + e.ValueStr() + ">", std::string("value must be a finite number (found '") + v + "')");
  if (x < 0) fail(file, where + " <" + e.ValueStr() + ">", std::string("value must be >= 0 (found '") + v + "')");
  return x;
}

}  // namespace

std::map<std::string, ContactInfo> read_contact_tags(const fs::path& file, const std::string& xml) {
  std::map<std::string, ContactInfo> out;
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return out;  // urdfdom has accepted the file; its own errors were reported
  const TiXmlElement* robot = doc.RootElement();
  if (!robot) return out;
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    const TiXmlElement* contact = link->FirstChildElement("contact");
    if (!name || !contact) continue;
    const std::string where = std::string("link '") + name + "' <contact>";
    ContactInfo c;
    for (const TiXmlElement* e = contact->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->ValueStr();
      if (tag == "lateral_friction") c.lateral_friction = contact_value(file, where, *e);
      else if (tag == "rolling_friction") c.rolling_friction = contact_value(file, where, *e);
      else if (tag == "spinning_friction") c.spinning_friction = contact_value(file, where, *e);
      else if (tag == "restitution") c.restitution = contact_value(file, where, *e);
      else if (tag == "stiffness") c.stiffness = contact_value(file, where, *e);
      else if (tag == "damping") c.damping = contact_value(file, where, *e);
      else if (tag == "friction_anchor") c.friction_anchor = true;
      else
        fail(file, where + " <" + tag + ">",
             "unsupported contact parameter (supported: lateral_friction, rolling_friction, spinning_friction, "
             "restitution, stiffness, damping, friction_anchor)");
    }
    // PyBullet sets both together (either one enables the pair); we ask for both explicitly.
    if (c.stiffness.has_value() != c.damping.has_value())
      fail(file, where, "stiffness and damping must be given together (contact stiffness and damping)");
    out[name] = c;
  }
  return out;
}

}  // namespace selfmodel
