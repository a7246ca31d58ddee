// The URDF reader (see urdf.hpp). tinyxml2 reads the XML and gives every element its line, so
// that each error can name the place in the file; the rest of URDF (visual, collision,
// inertial, gazebo, ros2_control, transmission) is not read. An angle (an rpy angle, a revolute
// joint's limit) within 1e-9 of a multiple of pi/2 is taken to be it, so that a URDF's
// 1.570796327 gives exact zeros and ones in the rotations. Each link's home frame is composed
// in floating point and then made exact: its rotation from a rational quaternion (exactly
// orthonormal, within 1e-12 of the file's), its origin the simplest rational within 1e-12, so
// that 0.1625 stays 13/80 and cos(0.1) does not stay a symbol that every product must carry.
#include "urdf.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>

namespace singc::urdf {
namespace {

using GiNaC::ex;
using linkage::Vec3;
using rigid::operator*;
using rigid::operator+;
using rigid::operator-;

/// A number as written, exactly: "0.1625" is 1625/10000.
bool exact_decimal(const std::string& text, ex& out) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  std::string digits;
  long exponent = 0;
  for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i)
    digits += text[i];
  if (i < text.size() && text[i] == '.')
    for (++i; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
      digits += text[i];
      --exponent;
    }
  if (digits.empty()) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t used = 0;
    try {
      const long e = std::stol(text.substr(i + 1), &used);
      if (std::labs(e) > 300) return false;
      exponent += e;
    } catch (const std::exception&) {
      return false;
    }
    i += 1 + used;
  }
  if (i != text.size()) return false;
  // Leading zeros and a long mantissa are fine for GiNaC's exact integers.
  const GiNaC::numeric mantissa(digits.c_str());
  out = (negative ? -1 : 1) * mantissa * GiNaC::pow(GiNaC::numeric(10), exponent);
  return true;
}

double to_double(const ex& e) {
  return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double();
}

/// An angle within 1e-9 of a multiple of pi/2 is that multiple, exactly.
ex exact_angle(const ex& angle) {
  const double a = to_double(angle);
  const double k = std::round(a / (M_PI / 2));
  if (std::abs(a - k * M_PI / 2) < 1e-9) return GiNaC::numeric(long(k)) * GiNaC::Pi / 2;
  return angle;
}

/// The simplest rational within 1e-12 (relative, for large x) of x: the first convergent of its
/// continued fraction that close. A decimal as written (0.1625) comes back exactly (13/80).
GiNaC::numeric simplest_rational(double x) {
  const double tolerance = 1e-12 * std::max(1.0, std::abs(x));
  GiNaC::numeric p0 = 1, q0 = 0, p1 = long(std::floor(x)), q1 = 1;
  double rest = x - std::floor(x);
  for (int step = 0; step < 40 && std::abs(to_double(p1 / q1) - x) > tolerance && rest > 0;
       ++step) {
    const double inverse = 1.0 / rest;
    if (inverse > 1e15) break;  // x is the last convergent to double precision
    const long a = long(std::floor(inverse));
    rest = inverse - std::floor(inverse);
    const GiNaC::numeric p2 = a * p1 + p0, q2 = a * q1 + q0;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
  }
  return p1 / q1;
}

/// A frame in floating point: the rotation as a unit quaternion (w, x, y, z), and the origin.
struct Frame {
  std::array<double, 4> q{1, 0, 0, 0};
  std::array<double, 3> t{0, 0, 0};
};

std::array<double, 4> quaternion_product(const std::array<double, 4>& a,
                                         const std::array<double, 4>& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

std::array<double, 3> rotate(const std::array<double, 4>& q, const std::array<double, 3>& v) {
  const std::array<double, 4> p =
      quaternion_product(quaternion_product(q, {0, v[0], v[1], v[2]}), {q[0], -q[1], -q[2], -q[3]});
  return {p[1], p[2], p[3]};
}

/// URDF's rpy: the rotation Rz(yaw) Ry(pitch) Rx(roll), as a quaternion.
std::array<double, 4> rpy_quaternion(double roll, double pitch, double yaw) {
  const std::array<double, 4> x{std::cos(roll / 2), std::sin(roll / 2), 0, 0};
  const std::array<double, 4> y{std::cos(pitch / 2), 0, std::sin(pitch / 2), 0};
  const std::array<double, 4> z{std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  return quaternion_product(z, quaternion_product(y, x));
}

/// The exact rigid motion nearest a frame: a quaternion scaled to make its largest component 1
/// and the others rational gives a rotation that is exactly orthonormal (a quaternion need not
/// be of unit length: its rotation divides by its squared norm), and turns by multiples of
/// pi/2 come out exact since their scaled components are 0 and +-1.
rigid::Motion exact_motion(const Frame& f) {
  double largest = 0;
  for (const double c : f.q)
    if (std::abs(c) > std::abs(largest)) largest = c;
  std::array<GiNaC::numeric, 4> q;
  for (int k = 0; k < 4; ++k) q[k] = simplest_rational(f.q[k] / largest);
  const GiNaC::numeric &w = q[0], &x = q[1], &y = q[2], &z = q[3];
  const GiNaC::numeric n = w * w + x * x + y * y + z * z;
  rigid::Motion m;
  m.R = {
      Vec3{(w * w + x * x - y * y - z * z) / n, 2 * (x * y - w * z) / n, 2 * (x * z + w * y) / n},
      Vec3{2 * (x * y + w * z) / n, (w * w - x * x + y * y - z * z) / n, 2 * (y * z - w * x) / n},
      Vec3{2 * (x * z - w * y) / n, 2 * (y * z + w * x) / n, (w * w - x * x - y * y + z * z) / n}};
  for (int k = 0; k < 3; ++k) m.t[k] = simplest_rational(f.t[k]);
  m.B = rigid::expanded(rigid::skew(m.t) * m.R);
  return m;
}

std::string vector_text(const Vec3& v) {
  std::ostringstream s;
  s << "(";
  for (int i = 0; i < 3; ++i) s << (i ? ", " : "") << to_double(v[i]);
  s << ")";
  return s.str();
}

struct UrdfJoint {
  std::string name, type, parent, child;
  Vec3 xyz{0, 0, 0}, rpy{0, 0, 0}, axis{1, 0, 0};
  ex lower = 0, upper = 0;
  SourceLocation location;
};

/// What tinyxml2 found wrong, in words.
std::string xml_error(tinyxml2::XMLError error) {
  switch (error) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      return "a closing tag that does not match the element it closes";
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      return "the file is empty";
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      return "an element that is not well formed";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      return "an attribute that is not well formed";
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      return "text that is not well formed";
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
      return "a comment that does not end";
    default:
      return tinyxml2::XMLDocument::ErrorIDToName(error);
  }
}

class Reader {
 public:
  /// A file's reader; with `text`, of that text as the file's.
  Reader(const std::string& path, const Selection& selection,
         std::optional<std::string_view> text = std::nullopt)
      : path_(path), selection_(selection), text_(text) {}

  Robot run() {
    tinyxml2::XMLDocument document;
    const tinyxml2::XMLError loaded =
        text_ ? document.Parse(text_->data(), text_->size()) : document.LoadFile(path_.c_str());
    if (loaded != tinyxml2::XML_SUCCESS) {
      if (document.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
          document.ErrorID() == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
        throw CompileError({path_, 0, 0}, "cannot read the file");
      throw CompileError({path_, document.ErrorLineNum(), 0},
                         "not an XML file: " + xml_error(document.ErrorID()));
    }
    const tinyxml2::XMLElement* robot = document.RootElement();
    if (!robot) throw CompileError({path_, 1, 0}, "the file has no element: not a URDF file");
    if (std::string(robot->Name()) != "robot")
      throw CompileError(at(robot), std::string("the top element is <") +
                                        (robot ? robot->Name() : "") +
                                        ">, not <robot>: not a URDF file");
    Robot out;
    out.name = identifier(attribute(robot, "name"));
    read_links(robot);
    read_joints(robot);
    home_poses(out);
    select(out);
    return out;
  }

 private:
  SourceLocation at(const tinyxml2::XMLElement* e) const {
    return {path_, e ? e->GetLineNum() : 0, 0};
  }

  std::string attribute(const tinyxml2::XMLElement* e, const char* name) const {
    const char* value = e->Attribute(name);
    if (!value)
      throw CompileError(at(e), std::string("<") + e->Name() + "> has no '" + name + "' attribute");
    return value;
  }

  const tinyxml2::XMLElement* child(const tinyxml2::XMLElement* e, const char* name) const {
    const tinyxml2::XMLElement* c = e->FirstChildElement(name);
    if (!c)
      throw CompileError(at(e), std::string("<") + e->Name() + " name=\"" +
                                    (e->Attribute("name") ? e->Attribute("name") : "") +
                                    "\"> has no <" + name + "> element");
    return c;
  }

  /// A number attribute; spaces around it are allowed, as XML attribute values often carry them.
  ex number(const tinyxml2::XMLElement* e, const char* name, const std::string& written) const {
    const std::size_t first = written.find_first_not_of(" \t\r\n");
    const std::string text =
        first == std::string::npos
            ? std::string()
            : written.substr(first, written.find_last_not_of(" \t\r\n") - first + 1);
    ex value;
    if (!exact_decimal(text, value))
      throw CompileError(
          at(e), std::string("'") + text + "' in <" + e->Name() + " " + name + "> is not a number");
    if (std::abs(to_double(value)) > 1e9)
      throw CompileError(at(e), std::string("'") + text + "' in <" + e->Name() + " " + name +
                                    "> is out of the range singc takes, [-1e9, 1e9]");
    return value;
  }

  /// "x y z", or `fallback` when the attribute is absent.
  Vec3 triple(const tinyxml2::XMLElement* e, const char* name, const Vec3& fallback) const {
    const char* value = e ? e->Attribute(name) : nullptr;
    if (!value) return fallback;
    std::istringstream in(value);
    std::vector<std::string> words{std::istream_iterator<std::string>(in),
                                   std::istream_iterator<std::string>()};
    if (words.size() != 3)
      throw CompileError(at(e), std::string("<") + e->Name() + " " + name + "=\"" + value +
                                    "\"> needs three numbers");
    return {number(e, name, words[0]), number(e, name, words[1]), number(e, name, words[2])};
  }

  /// A C identifier from the robot's name: other characters become '_'.
  static std::string identifier(std::string name) {
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name = "robot_" + name;
    return name;
  }

  void read_links(const tinyxml2::XMLElement* robot) {
    for (auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
      const std::string name = attribute(e, "name");
      if (link_line_.count(name))
        throw CompileError(at(e), "link '" + name + "' is declared twice (first at line " +
                                      std::to_string(link_line_[name]) + ")");
      link_line_[name] = e->GetLineNum();
      links_.push_back(name);
    }
    if (links_.empty()) throw CompileError(at(robot), "the robot has no <link>");
  }

  void read_joints(const tinyxml2::XMLElement* robot) {
    std::set<std::string> names;
    for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
      UrdfJoint j;
      j.location = at(e);
      j.name = attribute(e, "name");
      j.type = attribute(e, "type");
      if (!names.insert(j.name).second)
        throw CompileError(at(e), "joint '" + j.name + "' is declared twice");
      if (link_line_.count(j.name))
        throw CompileError(at(e), "joint '" + j.name + "' has the name of a link");
      static const std::set<std::string> types = {"revolute", "continuous", "prismatic",
                                                  "fixed",    "floating",   "planar"};
      if (!types.count(j.type))
        throw CompileError(at(e), "joint '" + j.name + "' has type '" + j.type +
                                      "'; URDF's types are revolute, continuous, prismatic, "
                                      "fixed, floating and planar");
      if (j.type == "floating" || j.type == "planar")
        throw CompileError(at(e), "joint '" + j.name + "' is " + j.type +
                                      ": singc reads revolute, continuous, prismatic and fixed "
                                      "joints (write a floating base in a .sym file, as a free "
                                      "joint with ranges for its position)");
      if (const auto* mimic = e->FirstChildElement("mimic"))
        throw CompileError(at(mimic),
                           "joint '" + j.name + "' mimics '" +
                               (mimic->Attribute("joint") ? mimic->Attribute("joint") : "") +
                               "': singc cannot tie one joint's value to another's; "
                               "remove <mimic> to analyse both as independent joints");
      j.parent = attribute(child(e, "parent"), "link");
      j.child = attribute(child(e, "child"), "link");
      for (const std::string* link : {&j.parent, &j.child})
        if (!link_line_.count(*link))
          throw CompileError(at(e), "joint '" + j.name + "' names link '" + *link +
                                        "', which the file does not declare");
      if (j.parent == j.child)
        throw CompileError(at(e), "joint '" + j.name + "' joins link '" + j.parent + "' to itself");
      const auto* origin = e->FirstChildElement("origin");
      j.xyz = triple(origin, "xyz", {0, 0, 0});
      j.rpy = triple(origin, "rpy", {0, 0, 0});
      for (ex& angle : j.rpy) angle = exact_angle(angle);
      const auto* axis = e->FirstChildElement("axis");
      j.axis = triple(axis, "xyz", {1, 0, 0});
      if (j.type != "fixed" && rigid::dot(j.axis, j.axis).expand().is_zero())
        throw CompileError(at(axis ? axis : e), "joint '" + j.name + "' has an axis of length 0");
      read_limit(e, j);
      joints_.push_back(j);
    }
  }

  void read_limit(const tinyxml2::XMLElement* e, UrdfJoint& j) const {
    if (j.type != "revolute" && j.type != "prismatic") return;
    const auto* limit = e->FirstChildElement("limit");
    if (!limit)
      throw CompileError(at(e), "joint '" + j.name + "' (" + j.type +
                                    ") has no <limit>, which URDF requires" +
                                    (j.type == "revolute" ? " (a joint that turns all the way "
                                                            "round is 'continuous')"
                                                          : ""));
    j.lower = limit->Attribute("lower") ? number(limit, "lower", limit->Attribute("lower")) : ex(0);
    j.upper = limit->Attribute("upper") ? number(limit, "upper", limit->Attribute("upper")) : ex(0);
    if (j.type == "revolute") {
      j.lower = exact_angle(j.lower);
      j.upper = exact_angle(j.upper);
    }
    const double lo = to_double(j.lower);
    const double hi = to_double(j.upper);
    if (!(lo <= hi))
      throw CompileError(at(limit), "joint '" + j.name + "' has its lower limit " +
                                        std::to_string(lo) + " above its upper limit " +
                                        std::to_string(hi));
  }

  /// The tree: each link's parent joint, the root, and every link's home pose from it.
  void home_poses(Robot& out) {
    for (std::size_t k = 0; k < joints_.size(); ++k) {
      const UrdfJoint& j = joints_[k];
      if (const auto it = parent_joint_.find(j.child); it != parent_joint_.end())
        throw CompileError(j.location, "link '" + j.child + "' is the child of joints '" +
                                           joints_[it->second].name + "' and '" + j.name +
                                           "': the joints of a URDF form a tree (close loops in "
                                           "a .sym file that reads it with 'robot')");
      parent_joint_[j.child] = int(k);
    }
    std::vector<std::string> roots;
    for (const std::string& link : links_)
      if (!parent_joint_.count(link)) roots.push_back(link);
    if (roots.size() != 1)
      throw CompileError(
          roots.empty() ? joints_.front().location : SourceLocation{path_, link_line_[roots[1]], 0},
          roots.empty() ? "every link has a parent: the joints make a loop"
                        : "links '" + roots[0] + "' and '" + roots[1] +
                              "' both have no parent: a URDF is one tree");
    root_ = roots[0];
    std::map<std::string, Frame> frames{{root_, Frame{}}};
    std::vector<std::string> frontier{root_};
    while (!frontier.empty()) {
      const std::string parent = frontier.back();
      frontier.pop_back();
      const Frame& above = frames.at(parent);
      for (const UrdfJoint& j : joints_) {
        if (j.parent != parent) continue;
        Frame f;
        f.q = quaternion_product(
            above.q, rpy_quaternion(to_double(j.rpy[0]), to_double(j.rpy[1]), to_double(j.rpy[2])));
        const std::array<double, 3> offset =
            rotate(above.q, {to_double(j.xyz[0]), to_double(j.xyz[1]), to_double(j.xyz[2])});
        for (int k = 0; k < 3; ++k) f.t[k] = above.t[k] + offset[k];
        frames[j.child] = f;
        frontier.push_back(j.child);
      }
    }
    // The chain's root is the world: every frame as seen from it.
    const std::string world = frames.count(selection_.root) ? selection_.root : root_;
    const Frame base = frames.at(world);
    const std::array<double, 4> undo{base.q[0], -base.q[1], -base.q[2], -base.q[3]};
    for (auto& [link, frame] : frames) {
      frame.q = quaternion_product(undo, frame.q);
      frame.t =
          rotate(undo, {frame.t[0] - base.t[0], frame.t[1] - base.t[1], frame.t[2] - base.t[2]});
    }
    for (const auto& [link, frame] : frames) out.home[link] = exact_motion(frame);
    for (const std::string& link : links_)
      if (!out.home.count(link))
        throw CompileError({path_, link_line_[link], 0}, "link '" + link +
                                                             "' is not reached from the root '" +
                                                             root_ + "': its joints make a loop");
  }

  /// The links and joints of the chain from the root to the tip, or of the whole tree.
  void select(Robot& out) {
    std::vector<int> joints;  // in the file's order for the tree, root first for a chain
    std::vector<std::string> links;
    if (selection_.tip.empty()) {
      links = links_;
      for (std::size_t k = 0; k < joints_.size(); ++k) joints.push_back(int(k));
    } else {
      const std::string root = selection_.root.empty() ? root_ : selection_.root;
      for (const std::string& name : {root, selection_.tip})
        if (!link_line_.count(name)) {
          std::string all;
          for (const auto& l : links_) all += (all.empty() ? "" : ", ") + l;
          throw CompileError({path_, 0, 0},
                             "no link '" + name + "' in the URDF (its links: " + all + ")");
        }
      for (std::string link = selection_.tip; link != root;) {
        const auto it = parent_joint_.find(link);
        if (it == parent_joint_.end())
          throw CompileError({path_, 0, 0}, "link '" + root +
                                                "' is not on the path from the "
                                                "tree's root to '" +
                                                selection_.tip + "'");
        joints.push_back(it->second);
        link = joints_[it->second].parent;
      }
      std::reverse(joints.begin(), joints.end());
      links.push_back(root);
      for (const int k : joints) links.push_back(joints_[k].child);
    }
    const std::string ground = selection_.tip.empty() ? root_ : links.front();
    std::map<std::string, int> index;
    for (const std::string& name : links) {
      index[name] = int(out.linkage.links.size());
      linkage::Link link;
      link.name = name;
      link.ground = name == ground;
      link.location = {path_, link_line_[name], 0};
      link.origin = out.home[name].t;
      link.points.push_back({"origin", link.origin, link.location});
      out.linkage.links.push_back(link);
    }
    out.linkage.spatial = true;
    for (const int k : joints) add_joint(joints_[k], index, out);
    if (!selection_.tip.empty()) {
      for (std::size_t j = 0; j < out.linkage.joints.size(); ++j) {
        if (out.linkage.joints[j].kind == linkage::JointKind::fixed) continue;
        linkage::Velocity rate;
        rate.kind = linkage::VelocityKind::joint_rate;
        rate.index = int(j);
        rate.location = out.linkage.joints[j].location;
        out.linkage.inputs.push_back(rate);
      }
      if (out.linkage.inputs.empty())
        throw CompileError({path_, 0, 0}, "the chain from '" + links.front() + "' to '" +
                                              selection_.tip + "' has no joint that moves");
      const std::size_t components = selection_.parts.empty() ? 6 : selection_.parts.size();
      // Fewer outputs than joints: a redundant arm (cspace and workspace); more never move in
      // every direction.
      if (components > out.linkage.inputs.size()) {
        std::string names;
        for (const linkage::Velocity& rate : out.linkage.inputs)
          names += (names.empty() ? "" : ", ") + out.linkage.joints[rate.index].name;
        const std::string n = std::to_string(out.linkage.inputs.size());
        throw CompileError({path_, 0, 0},
                           "the chain from '" + links.front() + "' to '" + selection_.tip +
                               "' has " + n + " moving joints (" + names + "), but " +
                               std::to_string(components) + " outputs: choose " + n +
                               " (or fewer, for a redundant arm's workspace) of the tip's twist "
                               "wx, wy, wz, vx, vy, vz with --outputs (e.g. --outputs vx,vy for "
                               "an arm in the xy plane)");
      }
      linkage::Velocity twist;
      twist.kind = linkage::VelocityKind::twist;
      twist.index = index.at(selection_.tip);
      twist.location = {path_, 0, 0};
      twist.parts = selection_.parts;
      out.linkage.outputs.push_back(twist);
    }
  }

  void add_joint(const UrdfJoint& u, const std::map<std::string, int>& index, Robot& out) const {
    const rigid::Motion& frame = out.home.at(u.child);  // the joint's frame at home
    linkage::Joint j;
    j.name = u.name;
    j.location = u.location;
    for (const std::string* side : {&u.parent, &u.child}) {
      linkage::Link& link = out.linkage.links[index.at(*side)];
      link.points.push_back({u.name, frame.t, u.location});
      (side == &u.parent ? j.first : j.second) = {index.at(*side), int(link.points.size()) - 1};
    }
    const Vec3 axis = rigid::normalized(frame.R * u.axis);
    std::string limits;
    if (u.type == "fixed") {
      j.kind = linkage::JointKind::fixed;
    } else if (u.type == "prismatic") {
      j.kind = linkage::JointKind::prismatic;
      j.axes.push_back(axis);
      j.freedoms.push_back({u.name, QuantityKind::coordinate, u.lower, u.upper, true, u.location});
    } else {
      j.kind = linkage::JointKind::revolute;
      j.axes.push_back(axis);
      const bool limited = u.type == "revolute";
      j.freedoms.push_back({u.name, QuantityKind::angle, limited ? u.lower : ex(-GiNaC::Pi),
                            limited ? u.upper : ex(GiNaC::Pi), limited, u.location});
    }
    if (!j.freedoms.empty())
      limits = ", in [" + std::to_string(to_double(j.freedoms[0].lo)) + ", " +
               std::to_string(to_double(j.freedoms[0].hi)) + "]";
    out.description.push_back("joint " + u.name + " (" + u.type + ", line " +
                              std::to_string(u.location.line) + "): " + u.parent + " -> " +
                              u.child + ", origin xyz " + vector_text(u.xyz) + " rpy " +
                              vector_text(u.rpy) + "; at home at " + vector_text(frame.t) +
                              (j.axes.empty() ? "" : ", axis " + vector_text(axis)) + limits);
    out.linkage.joints.push_back(j);
  }

  std::string path_;
  Selection selection_;
  std::optional<std::string_view> text_;
  std::vector<std::string> links_;
  std::map<std::string, int> link_line_;
  std::vector<UrdfJoint> joints_;
  std::map<std::string, int> parent_joint_;  // link -> the joint whose child it is
  std::string root_;
};

}  // namespace

Robot read_robot(const std::string& path, const Selection& selection) {
  return Reader(path, selection).run();
}

Robot read_robot_text(std::string_view text, const std::string& path, const Selection& selection) {
  return Reader(path, selection, text).run();
}

}  // namespace singc::urdf
