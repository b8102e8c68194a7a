// A URDF written from a table, and the table's own kinematics, for checking the loader independently:
// 4x4 homogeneous transforms straight from the URDF definitions (rpy = Rz(yaw) Ry(pitch) Rx(roll), child
// link frame = joint frame moved by the joint), none of the project's Transform or Inertia code.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace gaittune::testing {

struct LinkSpec {
  std::string name;
  bool hasInertial = false;
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), comRpy = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();  // about the COM, in the inertial frame
};

struct JointSpec {
  std::string name, type;  // revolute, continuous, prismatic, fixed
  int parent = 0, child = 0;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitX();
  double lower = -1, upper = 1;
};

struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // world <- link
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

inline Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy) {
  auto rx = [](double a) {
    Eigen::Matrix3d m;
    m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
    return m;
  };
  auto ry = [](double a) {
    Eigen::Matrix3d m;
    m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
    return m;
  };
  auto rz = [](double a) {
    Eigen::Matrix3d m;
    m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    return m;
  };
  return rz(rpy.z()) * ry(rpy.y()) * rx(rpy.x());
}

// Rodrigues' formula for a rotation by angle q about unit axis u.
inline Eigen::Matrix3d rodrigues(const Eigen::Vector3d& u, double q) {
  Eigen::Matrix3d K;
  K << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  return Eigen::Matrix3d::Identity() + std::sin(q) * K + (1 - std::cos(q)) * K * K;
}

struct TreeSpec {
  std::string name = "spec";
  std::vector<LinkSpec> links;     // links[0] is the root
  std::vector<JointSpec> joints;   // in declaration order
  std::vector<int> linkDeclOrder;  // order the links are written in

  std::string xml() const {
    auto v = [](const Eigen::Vector3d& x) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g", x.x(), x.y(), x.z());
      return std::string(buf);
    };
    auto d = [](double x) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", x);
      return std::string(buf);
    };
    std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"" + name + "\">\n";
    std::vector<int> order = linkDeclOrder;
    if (order.empty()) {
      order.resize(links.size());
      std::iota(order.begin(), order.end(), 0);
    }
    for (int li : order) {
      const LinkSpec& l = links[li];
      s += "  <link name=\"" + l.name + "\">\n";
      if (l.hasInertial) {
        const auto& I = l.I;
        s += "    <inertial>\n      <origin xyz=\"" + v(l.com) + "\" rpy=\"" + v(l.comRpy) + "\"/>\n";
        s += "      <mass value=\"" + d(l.mass) + "\"/>\n";
        s += "      <inertia ixx=\"" + d(I(0, 0)) + "\" ixy=\"" + d(I(0, 1)) + "\" ixz=\"" + d(I(0, 2)) + "\" iyy=\"" +
             d(I(1, 1)) + "\" iyz=\"" + d(I(1, 2)) + "\" izz=\"" + d(I(2, 2)) + "\"/>\n    </inertial>\n";
      }
      s += "  </link>\n";
    }
    for (const JointSpec& j : joints) {
      s += "  <joint name=\"" + j.name + "\" type=\"" + j.type + "\">\n";
      s += "    <parent link=\"" + links[j.parent].name + "\"/>\n    <child link=\"" + links[j.child].name + "\"/>\n";
      s += "    <origin xyz=\"" + v(j.xyz) + "\" rpy=\"" + v(j.rpy) + "\"/>\n";
      if (j.type != "fixed") {
        s += "    <axis xyz=\"" + v(j.axis) + "\"/>\n";
        s += "    <limit lower=\"" + d(j.lower) + "\" upper=\"" + d(j.upper) + "\" effort=\"10\" velocity=\"5\"/>\n";
      }
      s += "  </joint>\n";
    }
    return s + "</robot>\n";
  }

  const JointSpec* parentJoint(int link) const {
    for (const auto& j : joints)
      if (j.child == link) return &j;
    return nullptr;
  }

  // Link poses in the world for a base pose and joint values by joint name.
  std::vector<Pose> linkPoses(const Pose& base, const std::map<std::string, double>& q) const {
    std::vector<Pose> T(links.size());
    std::vector<bool> done(links.size(), false);
    T[0] = base;
    done[0] = true;
    std::function<void(int)> pose = [&](int li) {
      if (done[li]) return;
      const JointSpec& j = *parentJoint(li);
      pose(j.parent);
      const Pose& P = T[j.parent];
      Pose J{P.R * rpyMatrix(j.rpy), P.p + P.R * j.xyz};  // the joint frame
      const Eigen::Vector3d u = j.axis.normalized();
      if (j.type == "revolute" || j.type == "continuous") {
        J.R = J.R * rodrigues(u, q.at(j.name));
      } else if (j.type == "prismatic") {
        J.p = J.p + J.R * (u * q.at(j.name));
      }
      T[li] = J;
      done[li] = true;
    };
    for (size_t li = 0; li < links.size(); ++li) pose(static_cast<int>(li));
    return T;
  }

  // Total mass, first moment sum m c and rotational inertia about the world origin, all in world coordinates.
  void massProperties(const std::vector<Pose>& T, double& m, Eigen::Vector3d& h, Eigen::Matrix3d& I0) const {
    m = 0;
    h.setZero();
    I0.setZero();
    for (size_t li = 0; li < links.size(); ++li) {
      const LinkSpec& l = links[li];
      if (!l.hasInertial) continue;
      const Eigen::Vector3d c = T[li].p + T[li].R * l.com;
      const Eigen::Matrix3d R = T[li].R * rpyMatrix(l.comRpy);
      m += l.mass;
      h += l.mass * c;
      I0 += R * l.I * R.transpose() + l.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    }
  }

  // Moving links (the root first) in depth-first preorder, children by joint declaration order.
  std::vector<std::string> expectedBodyOrder() const {
    std::vector<std::string> out;
    std::function<void(int)> dfs = [&](int li) {
      for (const JointSpec& j : joints) {  // declaration order
        if (j.parent != li) continue;
        if (j.type != "fixed") out.push_back(links[j.child].name);
        dfs(j.child);
      }
    };
    out.push_back(links[0].name);
    dfs(0);
    return out;
  }
};

// A random tree: a root, fixed links (some massless), revolute, continuous and prismatic joints with rotated
// origins and unnormalised axes, full inertia tensors with rotated inertial frames; links and joints written
// in shuffled orders so that declaration order differs from numbering and from alphabetical order.
inline TreeSpec randomSpec(unsigned seed, int nLinks) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), pos(-0.3, 0.3), ang(-3.1, 3.1), mass(0.3, 2.5);
  std::normal_distribution<double> n(0, 1);
  TreeSpec s;
  s.name = "random" + std::to_string(seed);
  auto inertiaFor = [&](double m) {
    const Eigen::Vector3d dd(0.2 + 0.8 * std::abs(u(rng)), 0.2 + 0.8 * std::abs(u(rng)), 0.2 + 0.8 * std::abs(u(rng)));
    const Eigen::Vector3d moments(dd.y() + dd.z(), dd.x() + dd.z(), dd.x() + dd.y());
    const Eigen::Matrix3d R = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    return Eigen::Matrix3d(R * (0.01 * m * moments).asDiagonal() * R.transpose());
  };
  // Shuffled link names so that numbering, names and order are unrelated.
  std::vector<int> perm(nLinks);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  for (int i = 0; i < nLinks; ++i) {
    LinkSpec l;
    l.name = "link_" + std::to_string(perm[i]);
    s.links.push_back(l);
  }
  std::uniform_int_distribution<int> typePick(0, 9);
  for (int i = 1; i < nLinks; ++i) {
    JointSpec j;
    j.parent = std::uniform_int_distribution<int>(0, i - 1)(rng);
    j.child = i;
    const int t = typePick(rng);
    j.type = t < 3 ? "fixed" : t < 6 ? "revolute" : t < 8 ? "continuous" : "prismatic";
    j.name = "joint_" + std::to_string(perm[i]);
    j.xyz = Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
    j.rpy = Eigen::Vector3d(ang(rng), 0.7 * ang(rng) / 3.1 * 1.5, ang(rng));
    j.axis = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 2.5;
    j.lower = j.type == "prismatic" ? -0.2 : -2.0;
    j.upper = j.type == "prismatic" ? 0.3 : 2.0;
    s.joints.push_back(j);
  }
  for (int i = 0; i < nLinks; ++i) {
    LinkSpec& l = s.links[i];
    const bool fixedChild = i > 0 && s.joints[i - 1].type == "fixed";
    l.hasInertial = !(fixedChild && typePick(rng) < 5);  // about half the fixed links are massless
    if (l.hasInertial) {
      l.mass = i == 0 ? 8.0 : mass(rng);
      l.com = Eigen::Vector3d(pos(rng), pos(rng), pos(rng)) * 0.5;
      l.comRpy = Eigen::Vector3d(ang(rng), 0.4 * ang(rng), ang(rng));
      l.I = inertiaFor(l.mass);
    }
  }
  std::shuffle(s.joints.begin(), s.joints.end(), rng);
  s.linkDeclOrder.resize(nLinks);
  std::iota(s.linkDeclOrder.begin(), s.linkDeclOrder.end(), 0);
  std::shuffle(s.linkDeclOrder.begin(), s.linkDeclOrder.end(), rng);
  return s;
}

}  // namespace gaittune::testing
