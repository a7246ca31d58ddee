// An independent reading of a URDF chain for the tests: tinyxml2 and Eigen transforms, written
// apart from singc's reader (no exact numbers, no identifiers), so that what singc derives from
// a file can be checked against the file itself. Mimic joints follow their leader on the chain.
#pragma once

#include <tinyxml2.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace singc::testing::urdf {

/// One joint of a URDF as the test reads it.
struct Joint {
  std::string name, type, parent, child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis{1, 0, 0};
  std::string leader;  // <mimic joint>, or empty
  double multiplier = 1, offset = 0;
  bool moves() const { return type == "revolute" || type == "continuous" || type == "prismatic"; }
};

inline Eigen::Vector3d triple(const tinyxml2::XMLElement* e, const char* name, Eigen::Vector3d v) {
  if (e && e->Attribute(name)) std::istringstream(e->Attribute(name)) >> v[0] >> v[1] >> v[2];
  return v;
}

/// The joints from `root` (empty: the tree's root) to `tip`, root first.
inline std::vector<Joint> chain(const std::string& path, const std::string& root,
                                const std::string& tip) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error("cannot read " + path);
  std::map<std::string, Joint> by_child;
  for (auto* e = doc.RootElement()->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    Joint j;
    j.name = e->Attribute("name");
    j.type = e->Attribute("type");
    j.parent = e->FirstChildElement("parent")->Attribute("link");
    j.child = e->FirstChildElement("child")->Attribute("link");
    const auto* origin = e->FirstChildElement("origin");
    const Eigen::Vector3d xyz = triple(origin, "xyz", Eigen::Vector3d::Zero());
    const Eigen::Vector3d rpy = triple(origin, "rpy", Eigen::Vector3d::Zero());
    j.origin.translate(xyz);
    j.origin.rotate(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
    if (j.moves()) j.axis = triple(e->FirstChildElement("axis"), "xyz", j.axis).normalized();
    if (const auto* mimic = e->FirstChildElement("mimic")) {
      j.leader = mimic->Attribute("joint");
      mimic->QueryDoubleAttribute("multiplier", &j.multiplier);
      mimic->QueryDoubleAttribute("offset", &j.offset);
    }
    by_child[j.child] = j;
  }
  std::vector<Joint> out;
  for (std::string link = tip; link != root && by_child.count(link); link = out.back().parent)
    out.push_back(by_child.at(link));
  if (!root.empty() && (out.empty() || out.back().parent != root) && root != tip)
    throw std::runtime_error(root + " is not on the path to " + tip);
  return {out.rbegin(), out.rend()};
}

/// A joint's value: its own (`q` by the file's names), or its leader's times the multiplier
/// plus the offset when the leader is on the chain too.
inline double joint_value(const std::vector<Joint>& joints, const Joint& j,
                          const std::map<std::string, double>& q) {
  if (!j.leader.empty())
    for (const Joint& other : joints)
      if (other.name == j.leader) return j.multiplier * joint_value(joints, other, q) + j.offset;
  return q.at(j.name);
}

/// The tip's frame in the root's at the joints' values.
inline Eigen::Isometry3d forward(const std::vector<Joint>& joints,
                                 const std::map<std::string, double>& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (const Joint& j : joints) {
    t = t * j.origin;
    if (!j.moves()) continue;
    const double v = joint_value(joints, j, q);
    if (j.type == "prismatic")
      t.translate(v * j.axis);
    else
      t.rotate(Eigen::AngleAxisd(v, j.axis));
  }
  return t;
}

/// The joints whose values are the chain's: the moving ones that follow no joint of the chain.
inline std::vector<std::string> independent_joints(const std::vector<Joint>& joints) {
  std::vector<std::string> out;
  for (const Joint& j : joints) {
    if (!j.moves()) continue;
    bool follows = false;
    for (const Joint& other : joints) follows = follows || other.name == j.leader;
    if (!follows) out.push_back(j.name);
  }
  return out;
}

/// d(tip twist)/dq by central differences: the angular velocity from dR R^T, the linear one
/// the velocity of the tip frame's origin; rows wx, wy, wz, vx, vy, vz.
inline Eigen::MatrixXd twist_jacobian(const std::vector<Joint>& joints,
                                      std::map<std::string, double> q,
                                      const std::vector<std::string>& names) {
  Eigen::MatrixXd J(6, Eigen::Index(names.size()));
  const double h = 1e-6;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double saved = q[names[k]];
    q[names[k]] = saved + h;
    const Eigen::Isometry3d plus = forward(joints, q);
    q[names[k]] = saved - h;
    const Eigen::Isometry3d minus = forward(joints, q);
    q[names[k]] = saved;
    const Eigen::Matrix3d R = forward(joints, q).linear();
    const Eigen::Matrix3d w = (plus.linear() - minus.linear()) / (2 * h) * R.transpose();
    J.col(Eigen::Index(k)) << w(2, 1), w(0, 2), w(1, 0),
        (plus.translation() - minus.translation()) / (2 * h);
  }
  return J;
}

}  // namespace singc::testing::urdf
