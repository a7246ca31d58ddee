// The URDF reader (see urdf.hpp). tinyxml2 reads the XML and gives every element its line, so
// that each error can name the place in the file; the rest of URDF (visual, collision,
// inertial, gazebo, ros2_control, transmission) is not read. Real files, as xacro writes them,
// carry much that a chain does not need (fixed joints with <axis xyz="0 0 0"/>, grippers' mimic
// fingers, floating bases, rotors limited at 1e16), so the tree (names, parents, origins) is
// read strictly for the whole file and each joint's motion (axis, limits, mimic) only for the
// joints the chain reads. An angle (an rpy angle, a revolute joint's limit) that is a multiple
// of pi/2 to the digits written is taken to be it, so that a URDF's 1.570796327 or 1.5708 gives
// exact zeros and ones (a Kinova Gen3's 7-joint chain: 609 variables in its workspace system
// instead of 5045); each link's home frame is composed in floating point and then made exact
// (urdf_frames.hpp).
#include "urdf/urdf.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include "text/decimal.hpp"
#include "text/names.hpp"
#include "urdf/urdf_frames.hpp"

namespace singc::urdf {
namespace {

using GiNaC::ex;
using linkage::Vec3;
using rigid::operator*;

/// Half a unit of a number's last written digit: 5e-5 for "1.5708", 5e-7 for "2.5e-6".
double rounding_of(const std::string& text) {
  const std::size_t point = text.find('.');
  const std::size_t e = text.find_first_of("eE");
  const std::size_t end = e == std::string::npos ? text.size() : e;
  long exponent = point == std::string::npos || point > end ? 0 : -long(end - point - 1);
  if (e != std::string::npos) exponent += std::strtol(text.c_str() + e + 1, nullptr, 10);
  return 0.5 * std::pow(10.0, double(std::clamp(exponent, -300L, 300L)));
}

std::string trimmed(const std::string& written) {
  const std::size_t first = written.find_first_not_of(" \t\r\n");
  return first == std::string::npos
             ? std::string()
             : written.substr(first, written.find_last_not_of(" \t\r\n") - first + 1);
}

std::string vector_text(const Vec3& v) {
  std::ostringstream s;
  s << "(";
  for (int i = 0; i < 3; ++i) s << (i ? ", " : "") << to_double(v[i]);
  s << ")";
  return s.str();
}

std::string number_text(const ex& e) {
  std::ostringstream s;
  s << to_double(e);
  return s.str();
}

/// A joint's place in the tree, read for every joint of the file (names as written).
struct UrdfJoint {
  std::string name, type, parent, child;
  Vec3 xyz{0, 0, 0}, rpy{0, 0, 0};
  SourceLocation location;
  const tinyxml2::XMLElement* element = nullptr;
  bool moves() const { return type == "revolute" || type == "continuous" || type == "prismatic"; }
};

/// `<mimic joint multiplier offset>`: this joint's value is multiplier * the joint's + offset.
struct Mimic {
  std::string leader;  // as written
  ex multiplier = 1, offset = 0;
  SourceLocation location;
};

/// What a moving joint does, read for the joints of the chain and those they mimic.
struct JointMotion {
  Vec3 axis{1, 0, 0};
  QuantityKind kind = QuantityKind::angle;
  ex lo = -GiNaC::Pi, hi = GiNaC::Pi;
  bool limited = false;  // an angle's whole circle, or a continuous joint, is not
  std::optional<Mimic> mimic;
};

/// Where a joint of the chain takes its value from: itself, or (a follower) another joint of
/// the chain, as multiplier * its value + offset.
struct Tie {
  int leader = -1;  // a joint index
  ex multiplier = 1, offset = 0;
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

/// A robot's name as a C identifier, for the mechanism (singc_add_solver reads it alike).
std::string robot_identifier(const std::string& written) {
  const std::string name = identifier_characters(written);
  return name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) ? "robot_" + name : name;
}

const char* const kTwistParts[6] = {"wx", "wy", "wz", "vx", "vy", "vz"};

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
      throw CompileError(at(robot), std::string("the top element is <") + robot->Name() +
                                        ">, not <robot>: not a URDF file");
    Robot out;
    out.name = robot_identifier(attribute(robot, "name"));
    read_links(robot);
    if (!selection_.root.empty()) selection_.root = find_link(selection_.root);
    if (!selection_.tip.empty()) selection_.tip = find_link(selection_.tip);
    read_joints(robot);
    home_poses(out);
    select(out);
    return out;
  }

 private:
  // --- the XML -----------------------------------------------------------------------------

  SourceLocation at(const tinyxml2::XMLElement* e) const {
    return {path_, e ? e->GetLineNum() : 0, 0};
  }

  std::string attribute(const tinyxml2::XMLElement* e, const char* name) const {
    const char* value = e->Attribute(name);
    if (!value)
      throw CompileError(at(e), std::string("<") + e->Name() + "> has no '" + name + "' attribute");
    return value;
  }

  /// A link's or joint's name: any text but none and control characters, which no output
  /// could show.
  std::string name_of(const tinyxml2::XMLElement* e, const char* attribute_name = "name") const {
    const std::string name = attribute(e, attribute_name);
    if (name.empty())
      throw CompileError(at(e), std::string("<") + e->Name() + "> has an empty name");
    for (const char c : name)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        char code[8];
        std::snprintf(code, sizeof code, "U+%04X", unsigned(static_cast<unsigned char>(c)));
        throw CompileError(at(e), std::string("the name of a <") + e->Name() +
                                      "> holds a control character (" + code +
                                      "), which no file or column could show");
      }
    return name;
  }

  const tinyxml2::XMLElement* child(const tinyxml2::XMLElement* e, const char* name) const {
    const tinyxml2::XMLElement* c = e->FirstChildElement(name);
    if (!c)
      throw CompileError(at(e), std::string("<") + e->Name() + " name=\"" +
                                    (e->Attribute("name") ? e->Attribute("name") : "") +
                                    "\"> has no <" + name + "> element");
    return c;
  }

  /// A number attribute exactly; spaces around it are allowed, as XML attribute values often
  /// carry them. `bounded`: within [-1e9, 1e9], as lengths and angles are (limits need not be).
  ex number(const tinyxml2::XMLElement* e, const char* name, const std::string& written,
            bool bounded = true) const {
    const std::string text = trimmed(written);
    const std::string where = std::string("'") + text + "' in <" + e->Name() + " " + name + ">";
    char* end = nullptr;
    const double approximate = std::strtod(text.c_str(), &end);
    if (!text.empty() && end == text.c_str() + text.size() && !std::isfinite(approximate))
      throw CompileError(at(e), where + " is not a finite number");
    const std::optional<GiNaC::numeric> read = exact_decimal(text, DecimalSyntax::attribute);
    if (!read) throw CompileError(at(e), where + " is not a number");
    const ex value = *read;
    if (bounded && std::abs(to_double(value)) > 1e9)
      throw CompileError(at(e), where + " is out of the range singc takes, [-1e9, 1e9]");
    return value;
  }

  /// An angle attribute, exact where it is a multiple of pi/2 to the digits written.
  ex angle(const tinyxml2::XMLElement* e, const char* name, const std::string& written,
           bool bounded = true) const {
    return exact_angle(number(e, name, written, bounded), rounding_of(trimmed(written)));
  }

  /// "x y z", or `fallback` when the attribute is absent; with `angles`, three angles.
  Vec3 triple(const tinyxml2::XMLElement* e, const char* name, const Vec3& fallback,
              bool angles = false) const {
    const char* value = e ? e->Attribute(name) : nullptr;
    if (!value) return fallback;
    std::istringstream in(value);
    std::vector<std::string> words{std::istream_iterator<std::string>(in),
                                   std::istream_iterator<std::string>()};
    if (words.size() != 3)
      throw CompileError(at(e), std::string("<") + e->Name() + " " + name + "=\"" + value +
                                    "\"> needs three numbers");
    Vec3 out;
    for (int k = 0; k < 3; ++k)
      out[k] = angles ? angle(e, name, words[k]) : number(e, name, words[k]);
    return out;
  }

  // --- the tree: every link and joint ------------------------------------------------------

  void read_links(const tinyxml2::XMLElement* robot) {
    for (auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
      const std::string name = name_of(e);
      if (link_line_.count(name))
        throw CompileError(at(e), "link '" + name + "' is declared twice (first at line " +
                                      std::to_string(link_line_[name]) + ")");
      link_line_[name] = e->GetLineNum();
      links_.push_back(name);
    }
    if (links_.empty()) throw CompileError(at(robot), "the robot has no <link>");
    link_ids_.emplace(links_);
  }

  /// Each joint's name, type, links and origin: what the tree and its home poses need. Links
  /// and joints are separate namespaces in URDF, so a joint may share a link's name.
  void read_joints(const tinyxml2::XMLElement* robot) {
    std::vector<std::string> names;
    for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
      UrdfJoint j;
      j.element = e;
      j.location = at(e);
      j.name = name_of(e);
      j.type = attribute(e, "type");
      if (joint_index_.count(j.name))
        throw CompileError(at(e), "joint '" + j.name + "' is declared twice");
      static const std::set<std::string> types = {"revolute", "continuous", "prismatic",
                                                  "fixed",    "floating",   "planar"};
      if (!types.count(j.type))
        throw CompileError(at(e), "joint '" + j.name + "' has type '" + j.type +
                                      "'; URDF's types are revolute, continuous, prismatic, "
                                      "fixed, floating and planar");
      j.parent = name_of(child(e, "parent"), "link");
      j.child = name_of(child(e, "child"), "link");
      for (const std::string* link : {&j.parent, &j.child})
        if (!link_line_.count(*link))
          throw CompileError(at(e), "joint '" + j.name + "' names link '" + *link +
                                        "', which the file does not declare");
      if (j.parent == j.child)
        throw CompileError(at(e), "joint '" + j.name + "' joins link '" + j.parent + "' to itself");
      const auto* origin = e->FirstChildElement("origin");
      j.xyz = triple(origin, "xyz", {0, 0, 0});
      j.rpy = triple(origin, "rpy", {0, 0, 0}, true);
      joint_index_[j.name] = int(joints_.size());
      names.push_back(j.name);
      joints_.push_back(j);
    }
    joint_ids_.emplace(names);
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
      for (std::size_t k = 0; k < joints_.size(); ++k) {
        if (joints_[k].parent != parent) continue;
        frames[joints_[k].child] = compose(frames.at(parent), origin_frame(int(k)));
        frontier.push_back(joints_[k].child);
      }
    }
    for (const std::string& link : links_)
      if (!frames.count(link))
        throw CompileError({path_, link_line_[link], 0}, "link '" + link +
                                                             "' is not reached from the root '" +
                                                             root_ + "': its joints make a loop");
    // The chain's root is the world: every frame as seen from it.
    const std::string world = selection_.root.empty() ? root_ : selection_.root;
    const Frame base = frames.at(world);
    for (const auto& [link, frame] : frames)
      out.home[link_id(link)] = exact_motion(relative_to(base, frame));
  }

  Frame origin_frame(int k) const {
    const UrdfJoint& j = joints_[k];
    Frame f;
    f.q = rpy_quaternion(to_double(j.rpy[0]), to_double(j.rpy[1]), to_double(j.rpy[2]));
    f.t = {to_double(j.xyz[0]), to_double(j.xyz[1]), to_double(j.xyz[2])};
    return f;
  }

  const std::string& link_id(const std::string& link) const { return (*link_ids_)[link]; }
  const std::string& joint_id(int k) const { return (*joint_ids_)[joints_[k].name]; }

  // --- what the joints of the chain do -------------------------------------------------------

  /// A moving joint's axis, limits and mimic, read once.
  const JointMotion& motion(int k) {
    if (const auto it = motions_.find(k); it != motions_.end()) return it->second;
    const UrdfJoint& j = joints_[k];
    JointMotion m;
    const auto* axis = j.element->FirstChildElement("axis");
    m.axis = triple(axis, "xyz", {1, 0, 0});
    if (rigid::dot(m.axis, m.axis).expand().is_zero())
      throw CompileError(at(axis ? axis : j.element),
                         "joint '" + j.name + "' has an axis of length 0");
    m.kind = j.type == "prismatic" ? QuantityKind::coordinate : QuantityKind::angle;
    if (j.type != "continuous") read_limit(j, m);
    if (const auto* mimic = j.element->FirstChildElement("mimic")) {
      Mimic tie;
      tie.location = at(mimic);
      tie.leader = name_of(mimic, "joint");
      if (const char* v = mimic->Attribute("multiplier"))
        tie.multiplier = number(mimic, "multiplier", v);
      if (const char* v = mimic->Attribute("offset"))
        tie.offset =
            m.kind == QuantityKind::angle ? angle(mimic, "offset", v) : number(mimic, "offset", v);
      m.mimic = tie;
    }
    return motions_[k] = m;
  }

  /// A revolute joint's limits (the whole circle when they are a turn apart or more: a joint
  /// that turns round can do so many times) or a prismatic joint's, of any finite size.
  void read_limit(const UrdfJoint& j, JointMotion& m) const {
    const auto* limit = j.element->FirstChildElement("limit");
    const bool revolute = j.type == "revolute";
    const std::string hint = revolute ? " (a joint that turns all the way round is 'continuous')"
                                      : " (a prismatic joint slides between finite limits)";
    if (!limit)
      throw CompileError(j.location, "joint '" + j.name + "' (" + j.type +
                                         ") has no <limit>, which URDF requires" + hint);
    // URDF reads an absent side as 0; with both absent there is no range at all.
    if (!limit->Attribute("lower") && !limit->Attribute("upper"))
      throw CompileError(at(limit), "joint '" + j.name + "' (" + j.type +
                                        ") has a <limit> with neither 'lower' nor 'upper'" + hint);
    auto side = [&](const char* name) {
      const char* written = limit->Attribute(name);
      if (!written) return ex(0);
      return revolute ? angle(limit, name, written, false) : number(limit, name, written, false);
    };
    ex lo = side("lower"), hi = side("upper");
    if (!(to_double(lo) <= to_double(hi)))
      throw CompileError(at(limit), "joint '" + j.name + "' has its lower limit " +
                                        std::to_string(to_double(lo)) + " above its upper limit " +
                                        std::to_string(to_double(hi)));
    if (revolute && to_double(hi - lo) >= 2 * M_PI - 1e-9) return;  // the whole circle
    m.lo = lo;
    m.hi = hi;
    m.limited = true;
  }

  /// floating and planar joints are not read: on the chain they are an error naming the fix.
  void require_readable(int k, const std::vector<std::string>& chain_links) const {
    const UrdfJoint& j = joints_[k];
    if (j.type != "floating" && j.type != "planar") return;
    if (selection_.tip.empty())
      throw CompileError(j.location, "joint '" + j.name + "' is " + j.type +
                                         ": a .sym file reads a URDF tree of revolute, "
                                         "continuous, prismatic and fixed joints (write a "
                                         "floating base in the .sym file, as a free joint with "
                                         "ranges for its position)");
    throw CompileError(j.location,
                       "joint '" + j.name + "' is " + j.type + ", on the chain from '" +
                           chain_links.front() + "' to '" + selection_.tip +
                           "': singc reads revolute, continuous, prismatic and fixed joints; "
                           "start the chain below it with --root " +
                           j.child +
                           " (or write a floating base in a .sym file, as a free joint with "
                           "ranges for its position)");
  }

  /// The joint a follower takes its value from, through mimics of mimics, as far as the chain
  /// goes: a joint that mimics one off the chain moves freely (its leader is not analysed).
  Tie tie_of(int k, const std::set<int>& chain, std::vector<int>& path) {
    const JointMotion& m = motion(k);
    if (!m.mimic) return {k, 1, 0};
    const Mimic& mimic = *m.mimic;
    const UrdfJoint& j = joints_[k];
    const auto it = joint_index_.find(mimic.leader);
    if (it == joint_index_.end())
      throw CompileError(mimic.location, "joint '" + j.name + "' mimics '" + mimic.leader +
                                             "', which the file does not declare");
    const int leader = it->second;
    if (leader == k) throw CompileError(mimic.location, "joint '" + j.name + "' mimics itself");
    if (!chain.count(leader)) return {k, 1, 0};
    if (!joints_[leader].moves())
      throw CompileError(mimic.location, "joint '" + j.name + "' mimics '" + mimic.leader +
                                             "', a " + joints_[leader].type +
                                             " joint: only a moving joint can be followed");
    if (std::find(path.begin(), path.end(), leader) != path.end())
      throw CompileError(mimic.location, "joint '" + j.name + "' mimics '" + mimic.leader +
                                             "', which follows it back: the <mimic> joints "
                                             "go round in a circle");
    if (motion(leader).kind != m.kind)
      throw CompileError(mimic.location,
                         "joint '" + j.name + "' (" + j.type + ") mimics '" + mimic.leader + "' (" +
                             joints_[leader].type +
                             "): singc ties an angle to an angle and a slide to a slide");
    path.push_back(k);
    const Tie up = tie_of(leader, chain, path);
    return {up.leader, (mimic.multiplier * up.multiplier).expand(),
            (mimic.multiplier * up.offset + mimic.offset).expand()};
  }

  /// A tie the method can take: a whole, nonzero multiplier for an angle (cos(m q) is then a
  /// polynomial in cos q and sin q), a nonzero one for a slide.
  void require_tie(int k, const Tie& tie) {
    const Mimic& mimic = *motion(k).mimic;
    const std::string who = "joint '" + joints_[k].name + "' follows '" + joints_[tie.leader].name +
                            "' with the multiplier " + number_text(tie.multiplier);
    if (tie.multiplier.is_zero())
      throw CompileError(mimic.location,
                         who + ": it never moves; make it a fixed joint at its offset");
    if (motion(k).kind != QuantityKind::angle) return;
    const GiNaC::numeric m = GiNaC::ex_to<GiNaC::numeric>(tie.multiplier);
    if (!m.is_integer() || GiNaC::abs(m) > 16)
      throw CompileError(mimic.location,
                         who +
                             ": singc ties angles by whole multipliers up to 16 (then cos and "
                             "sin of the follower are polynomials in the leader's); remove "
                             "<mimic> to analyse both as independent joints");
  }

  /// The range [a, b] or [b, a], whichever is not empty.
  static std::pair<ex, ex> ordered(const ex& a, const ex& b) {
    return to_double(a) > to_double(b) ? std::pair{b.expand(), a.expand()}
                                       : std::pair{a.expand(), b.expand()};
  }

  /// Where a leader's range [lo, hi] takes its follower: multiplier * x + offset.
  static std::pair<ex, ex> followed(const ex& lo, const ex& hi, const ex& multiplier,
                                    const ex& offset) {
    return ordered(multiplier * lo + offset, multiplier * hi + offset);
  }

  /// Where a follower's range [lo, hi] puts its leader: (x - offset) / multiplier.
  static std::pair<ex, ex> through(const ex& lo, const ex& hi, const ex& multiplier,
                                   const ex& offset) {
    return ordered((lo - offset) / multiplier, (hi - offset) / multiplier);
  }

  /// Narrows a range to another; an angle's range as wide as a turn is no limit.
  void intersect(JointMotion& m, const std::pair<ex, ex>& range, int k, const std::string& why) {
    const double width = to_double(range.second - range.first);
    if (m.kind == QuantityKind::angle && width >= 2 * M_PI - 1e-9) return;
    const ex lo = !m.limited || to_double(range.first) > to_double(m.lo) ? range.first : m.lo;
    const ex hi = !m.limited || to_double(range.second) < to_double(m.hi) ? range.second : m.hi;
    if (!(to_double(lo) < to_double(hi)))
      throw CompileError(joints_[k].location,
                         "joint '" + joints_[k].name + "' " + why +
                             ", and the two joints' limits leave it no range: [" +
                             number_text(m.lo) + ", " + number_text(m.hi) + "] against [" +
                             number_text(range.first) + ", " + number_text(range.second) + "]");
    m.lo = lo;
    m.hi = hi;
    m.limited = true;
  }

  /// Each moving joint of the chain: read, tied to its leader, with the limits of a follower
  /// intersected into its leader's (and a joint whose leader is off the chain limited to where
  /// its leader's limits let it go).
  void tie_joints(const std::vector<int>& chain_joints) {
    const std::set<int> chain(chain_joints.begin(), chain_joints.end());
    for (const int k : chain_joints) {
      if (!joints_[k].moves()) continue;
      std::vector<int> path;
      ties_[k] = tie_of(k, chain, path);
      if (ties_[k].leader != k) require_tie(k, ties_[k]);
    }
    for (const int k : chain_joints) {
      if (!joints_[k].moves()) continue;
      const Tie& tie = ties_[k];
      const JointMotion follower = motion(k);
      if (tie.leader != k) {
        if (follower.limited)
          intersect(motions_[tie.leader],
                    through(follower.lo, follower.hi, tie.multiplier, tie.offset), tie.leader,
                    "is followed by '" + joints_[k].name + "' (<mimic>)");
        continue;
      }
      if (!follower.mimic || !joint_index_.count(follower.mimic->leader)) continue;
      const int leader = joint_index_.at(follower.mimic->leader);
      if (!joints_[leader].moves()) continue;
      const JointMotion& off_chain = motion(leader);
      if (off_chain.kind != follower.kind || !off_chain.limited) continue;
      intersect(
          motions_[k],
          followed(off_chain.lo, off_chain.hi, follower.mimic->multiplier, follower.mimic->offset),
          k, "mimics '" + joints_[leader].name + "', which is off the chain");
    }
  }

  // --- the chain ---------------------------------------------------------------------------

  /// The name of a link as given on the command line: as the file writes it, or as singc
  /// names it.
  std::string find_link(const std::string& name) const {
    if (link_line_.count(name)) return name;
    for (const std::string& link : links_)
      if (link_id(link) == name) return link;
    std::string all;
    for (const auto& l : links_) all += (all.empty() ? "" : ", ") + l;
    throw CompileError({path_, 0, 0},
                       "no link '" + name + "' in the URDF (its links: " + all + ")");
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
    for (const int k : joints) require_readable(k, links);
    tie_joints(joints);
    const std::string ground = selection_.tip.empty() ? root_ : links.front();
    std::map<std::string, int> index;
    for (const std::string& name : links) {
      index[name] = int(out.linkage.links.size());
      linkage::Link link;
      link.name = link_id(name);
      link.ground = name == ground;
      link.location = {path_, link_line_[name], 0};
      link.origin = out.home[link.name].t;
      link.points.push_back({"origin", link.origin, link.location});
      out.linkage.links.push_back(link);
    }
    out.linkage.spatial = true;
    std::map<int, int> linkage_joint;  // file joint -> linkage joint
    for (const int k : joints) {
      linkage_joint[k] = int(out.linkage.joints.size());
      add_joint(k, index, out);
    }
    for (const int k : joints) {
      if (!joints_[k].moves() || ties_[k].leader == k) continue;
      const Tie& tie = ties_[k];
      linkage::Follow follow;
      follow.joint = linkage_joint.at(tie.leader);
      follow.multiplier = tie.multiplier;
      follow.offset = tie.offset;
      if (motion(k).kind == QuantityKind::angle) {
        const auto cs = exact_cosine_sine(to_double(tie.offset));
        follow.cos_offset = cs[0];
        follow.sin_offset = cs[1];
      }
      out.linkage.joints[linkage_joint.at(k)].follows = follow;
      out.followers[joint_id(k)] = joint_id(tie.leader);
    }
    for (std::size_t k = 0; k < joints_.size(); ++k)
      out.joint_names[joints_[k].name] = joint_id(int(k));
    if (!selection_.tip.empty()) chain_roles(out, joints, links, index);
  }

  /// The chain's inputs (its moving joints' rates, but the followers') and output (the tip's
  /// twist, or the components of it chosen).
  void chain_roles(Robot& out, const std::vector<int>& joints,
                   const std::vector<std::string>& links, const std::map<std::string, int>& index) {
    for (std::size_t j = 0; j < out.linkage.joints.size(); ++j) {
      const linkage::Joint& joint = out.linkage.joints[j];
      if (joint.kind == linkage::JointKind::fixed || joint.follows) continue;
      linkage::Velocity rate;
      rate.kind = linkage::VelocityKind::joint_rate;
      rate.index = int(j);
      rate.location = joint.location;
      out.linkage.inputs.push_back(rate);
    }
    const std::string chain = "the chain from '" + links.front() + "' to '" + selection_.tip + "'";
    if (out.linkage.inputs.empty())
      throw CompileError({path_, 0, 0}, chain + " has no joint that moves");
    const std::size_t components = selection_.parts.empty() ? 6 : selection_.parts.size();
    // Fewer outputs than joints: a redundant arm (cspace and workspace); more never move in
    // every direction.
    if (components > out.linkage.inputs.size()) {
      std::string names;
      for (const linkage::Velocity& rate : out.linkage.inputs)
        names += (names.empty() ? "" : ", ") + out.linkage.joints[rate.index].name;
      const std::size_t count = out.linkage.inputs.size();
      const std::string n = std::to_string(count);
      const std::vector<int> moving = moving_parts(joints);
      std::string suggestion;
      for (const int part : moving)
        suggestion += (suggestion.empty() ? "" : ",") + std::string(kTwistParts[part]);
      throw CompileError({path_, 0, 0},
                         chain + " has " + n +
                             (count == 1 ? " moving joint (" : " moving joints (") + names +
                             "), but " + std::to_string(components) + " outputs: choose " + n +
                             " (or fewer, for a redundant arm's workspace) of the tip's twist "
                             "wx, wy, wz, vx, vy, vz with --outputs, e.g. --outputs " +
                             suggestion + ", which move independently at a generic configuration");
    }
    linkage::Velocity twist;
    twist.kind = linkage::VelocityKind::twist;
    twist.index = index.at(links.back());
    twist.location = {path_, 0, 0};
    twist.parts = selection_.parts;
    out.linkage.outputs.push_back(twist);
  }

  /// The twist components that the chain's joints move independently at a configuration drawn
  /// at random (generic with probability 1): the tip origin's velocity first, which is what a
  /// leg or a positioning arm is for, then the angular velocity.
  std::vector<int> moving_parts(const std::vector<int>& joints) {
    std::mt19937 random(20261223);
    std::map<int, double> drawn;  // the leaders' values, by file joint
    std::map<int, int> column;    // the leaders' columns
    for (const int k : joints)
      if (joints_[k].moves() && ties_[k].leader == k) {
        const JointMotion& m = motion(k);
        drawn[k] = std::uniform_real_distribution<double>(to_double(m.lo), to_double(m.hi))(random);
        column.emplace(k, int(column.size()));
      }
    const auto twists = [&](bool home) {
      std::vector<ChainJoint> chain;
      for (const int k : joints) {
        ChainJoint c;
        c.origin = origin_frame(k);
        if (joints_[k].moves()) {
          const JointMotion& m = motion(k);
          const Tie& tie = ties_.at(k);
          c.moves = true;
          c.prismatic = m.kind == QuantityKind::coordinate;
          c.axis = {to_double(m.axis[0]), to_double(m.axis[1]), to_double(m.axis[2])};
          c.column = column.at(tie.leader);
          c.multiplier = to_double(tie.multiplier);
          c.value = c.multiplier * (home ? 0 : drawn.at(tie.leader)) + to_double(tie.offset);
        }
        chain.push_back(c);
      }
      return chain_twists(chain, int(column.size()));
    };
    // Velocities before angular velocities; in each, the rows that move most at home first,
    // so that a pan-tilt head is offered the turns it makes at home.
    const Eigen::MatrixXd home = twists(true);
    std::vector<int> order = {3, 4, 5, 0, 1, 2};
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      if ((a >= 3) != (b >= 3)) return a >= 3;
      return home.row(a).norm() > home.row(b).norm() + 1e-12;
    });
    return independent_rows(twists(false), order);
  }

  void add_joint(int k, const std::map<std::string, int>& index, Robot& out) {
    const UrdfJoint& u = joints_[k];
    const std::string& name = joint_id(k);
    const rigid::Motion& frame = out.home.at(link_id(u.child));  // the joint's frame at home
    linkage::Joint j;
    j.name = name;
    j.location = u.location;
    for (const std::string* side : {&u.parent, &u.child}) {
      linkage::Link& link = out.linkage.links[index.at(*side)];
      link.points.push_back({name, frame.t, u.location});
      (side == &u.parent ? j.first : j.second) = {index.at(*side), int(link.points.size()) - 1};
    }
    std::string what;
    if (!u.moves()) {
      j.kind = linkage::JointKind::fixed;
    } else {
      const JointMotion& m = motion(k);
      const Tie& tie = ties_.at(k);
      j.kind = m.kind == QuantityKind::coordinate ? linkage::JointKind::prismatic
                                                  : linkage::JointKind::revolute;
      j.axes.push_back(rigid::normalized(frame.R * m.axis));
      const bool follows = tie.leader != k;
      // A follower has no quantity; its range is where its leader's takes it.
      const JointMotion& leader = motion(tie.leader);
      const auto [lo, hi] = follows ? followed(leader.lo, leader.hi, tie.multiplier, tie.offset)
                                    : std::pair{m.lo, m.hi};
      j.freedoms.push_back({name, m.kind, lo, hi, !follows && m.limited, u.location});
      what = ", axis " + vector_text(j.axes[0]);
      if (follows)
        what += "; follows " + joint_id(tie.leader) + " (<mimic>): " + name + " = " +
                number_text(tie.multiplier) + " " + joint_id(tie.leader) + " + " +
                number_text(tie.offset);
      else
        what += ", in [" + std::to_string(to_double(m.lo)) + ", " +
                std::to_string(to_double(m.hi)) + "]";
      if (!follows && m.mimic)
        what += "; mimics " + m.mimic->leader + ", which is off the chain: moves on its own";
    }
    const std::string written = name == u.name ? "" : ", \"" + u.name + "\" in the file";
    out.description.push_back("joint " + name + " (" + u.type + ", line " +
                              std::to_string(u.location.line) + written +
                              "): " + link_id(u.parent) + " -> " + link_id(u.child) +
                              ", origin xyz " + vector_text(u.xyz) + " rpy " + vector_text(u.rpy) +
                              "; at home at " + vector_text(frame.t) + what);
    out.linkage.joints.push_back(j);
  }

  std::string path_;
  Selection selection_;
  std::optional<std::string_view> text_;
  std::vector<std::string> links_;  // as written, in the file's order
  std::map<std::string, int> link_line_;
  std::optional<IdentifierMap> link_ids_, joint_ids_;
  std::vector<UrdfJoint> joints_;
  std::map<std::string, int> joint_index_;   // by name as written
  std::map<std::string, int> parent_joint_;  // link -> the joint whose child it is
  std::map<int, JointMotion> motions_;       // by joint, as read
  std::map<int, Tie> ties_;                  // the chain's moving joints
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
