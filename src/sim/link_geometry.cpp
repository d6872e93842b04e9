// Link shapes for drawing, link world poses and forward kinematics (see link_geometry.hpp).
#include "selfmodel/sim/link_geometry.hpp"

#include <Eigen/Geometry>
#include <LinearMath/btConvexHullComputer.h>

#include <string>

#include "selfmodel/core/error.hpp"
#include "sim/robot_model_impl.hpp"

namespace selfmodel {

namespace {

Eigen::Isometry3d iso(const std::array<double, 3>& p, const std::array<double, 4>& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return t;
}

Pose to_pose(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  const Eigen::Vector3d p = t.translation();
  return {{p.x(), p.y(), p.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

// The faces of the convex hull of `points`, fan-triangulated (the hull the simulation collides).
LinkShape hull_mesh(const std::vector<std::array<double, 3>>& points) {
  LinkShape s;
  s.kind = LinkShape::Kind::kMesh;
  if (points.empty()) return s;
  btConvexHullComputer hull;
  hull.compute(&points[0][0], static_cast<int>(sizeof(points[0])), static_cast<int>(points.size()), 0.0, 0.0);
  for (int i = 0; i < hull.vertices.size(); ++i)
    s.vertices.push_back({hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z()});
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int v0 = first->getSourceVertex();
    int v1 = first->getTargetVertex();
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace(); e->getTargetVertex() != v0;
         e = e->getNextEdgeOfFace()) {
      s.triangles.push_back({v0, v1, e->getTargetVertex()});
      v1 = e->getTargetVertex();
    }
  }
  return s;
}

}  // namespace

std::vector<std::vector<LinkShape>> link_shapes(const RobotModel& robot) {
  const auto& desc = robot.impl().link_desc;
  std::vector<std::vector<LinkShape>> out(desc.size());
  for (std::size_t l = 0; l < desc.size(); ++l) {
    for (const ShapeDesc& d : desc[l].shapes) {
      LinkShape s;
      s.origin = {d.xyz, d.quat};
      s.radius = d.radius;
      s.length = d.length;
      switch (d.kind) {
        case ShapeDesc::Kind::kSphere: s.kind = LinkShape::Kind::kSphere; break;
        case ShapeDesc::Kind::kBox:
          s.kind = LinkShape::Kind::kBox;
          s.half_extents = d.half_extents;
          break;
        case ShapeDesc::Kind::kCylinder:
        case ShapeDesc::Kind::kCylinderHull: s.kind = LinkShape::Kind::kCylinder; break;
        case ShapeDesc::Kind::kCapsuleZ:
        case ShapeDesc::Kind::kMultiSphere: s.kind = LinkShape::Kind::kCapsule; break;
        case ShapeDesc::Kind::kMesh:
          for (const auto& points : d.mesh->hulls) {
            LinkShape m = hull_mesh(points);
            m.origin = s.origin;
            out[l].push_back(std::move(m));
          }
          continue;
      }
      out[l].push_back(std::move(s));
    }
  }
  return out;
}

void forward_kinematics(const RobotModel& robot, const Pose& torso,
                        const Eigen::Ref<const Eigen::VectorXd>& motor_q, std::vector<Pose>& links) {
  const auto& I = robot.impl();
  if (motor_q.size() != robot.num_motors())
    throw ConfigError("forward_kinematics: expected " + std::to_string(robot.num_motors()) +
                      " motor positions for robot '" + robot.name() + "', found " + std::to_string(motor_q.size()));
  std::vector<double> joint_q(I.joints.size(), 0.0);
  for (std::size_t m = 0; m < I.motors.size(); ++m)
    joint_q[static_cast<std::size_t>(I.motors[m].joint_index)] = motor_q[static_cast<Eigen::Index>(m)];
  // Every link frame relative to the base frame, parents before children.
  std::vector<Eigen::Isometry3d> rel(I.links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t l = 1; l < I.links.size(); ++l) {
    const JointInfo& j = I.joints[l - 1];
    const LinkDesc& d = I.link_desc[l];
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d axis(j.axis[0], j.axis[1], j.axis[2]);
    const double q = joint_q[l - 1];
    if (j.type == JointType::kRevolute || j.type == JointType::kContinuous)
      motion.linear() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
    else if (j.type == JointType::kPrismatic)
      motion.translation() = q * axis;  // Bullet moves along the axis as written
    rel[l] = rel[static_cast<std::size_t>(I.links[l].parent)] * iso(d.joint_xyz, d.joint_quat) * motion;
  }
  const auto t = static_cast<std::size_t>(I.torso_index);
  const Eigen::Isometry3d torso_com_in_base = rel[t] * iso(I.link_desc[t].inertial_xyz, I.link_desc[t].inertial_quat);
  const Eigen::Isometry3d base = iso(torso.position, torso.orientation) * torso_com_in_base.inverse();
  links.resize(I.links.size());
  for (std::size_t l = 0; l < I.links.size(); ++l) links[l] = to_pose(base * rel[l]);
}

std::array<double, 4> quaternion_from_rpy(double roll, double pitch, double yaw) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return {q.x(), q.y(), q.z(), q.w()};
}

}  // namespace selfmodel
