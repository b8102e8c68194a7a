// URDF loading with urdfdom; see include/gaittune/model/urdf.hpp for what is produced.
#include "gaittune/model/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/common/utf8.hpp"
#include "gaittune/common/warn_once.hpp"

namespace gaittune {
namespace {

// ---------------------------------------------------------------------------------------------------------
// A small XML scan of our own. urdfdom keeps links and joints in std::maps, so the declaration order of the
// joints (which fixes the order of children, hence the body numbering) is lost; it also reports XML errors
// without a line. The scan records the root element's direct children (tag, name attribute, line) in file
// order and, for a malformed file, the line of the first unbalanced tag. It relies on urdfdom for everything
// else, so it only needs to be right for well-formed XML.
struct XmlElement {
  std::string tag, name;
  int line = 0;
};

struct XmlScan {
  std::vector<XmlElement> topLevel;
  std::string error;  // empty when the tags balance
};

// The value of a name="..." attribute among a tag's attributes ("" when there is none).
std::string nameAttribute(const std::string& attrs) {
  size_t k = 0;
  while ((k = attrs.find("name", k)) != std::string::npos) {
    const bool boundary = k == 0 || std::isspace(static_cast<unsigned char>(attrs[k - 1]));
    size_t m = k + 4;
    while (m < attrs.size() && std::isspace(static_cast<unsigned char>(attrs[m]))) ++m;
    if (boundary && m < attrs.size() && attrs[m] == '=') {
      ++m;
      while (m < attrs.size() && std::isspace(static_cast<unsigned char>(attrs[m]))) ++m;
      if (m < attrs.size() && (attrs[m] == '"' || attrs[m] == '\'')) {
        const size_t e = attrs.find(attrs[m], m + 1);
        if (e != std::string::npos) return attrs.substr(m + 1, e - m - 1);
      }
      return "";
    }
    k += 4;
  }
  return "";
}

// The scan as a cursor over the text, '<' by '<': markup that holds no element is skipped, tags open and close
// elements on a stack; the first error ends it.
class XmlScanner {
 public:
  explicit XmlScanner(const std::string& xml) : xml_(xml) {}

  XmlScan scan() {
    while ((i_ = xml_.find('<', i_)) != std::string::npos) {
      const Markup m = skipMarkup();
      if (m == Markup::Unclosed) return out_;
      if (m == Markup::Skipped) continue;
      if (!element()) return out_;
    }
    if (!stack_.empty())
      out_.error =
          "<" + stack_.back().tag + "> opened on line " + std::to_string(stack_.back().line) + " is never closed";
    return out_;
  }

 private:
  enum class Markup { None, Skipped, Unclosed };
  struct Open {
    std::string tag;
    int line;
  };

  // Lines are counted forward only, from where the last count ended.
  int lineAt(size_t pos) {
    line_ += static_cast<int>(std::count(xml_.begin() + lineCountedTo_, xml_.begin() + pos, '\n'));
    lineCountedTo_ = pos;
    return line_;
  }

  bool fail(size_t pos, const std::string& what) {
    out_.error = "line " + std::to_string(lineAt(pos)) + ": " + what;
    return false;
  }

  // A comment, CDATA section, processing instruction or <! declaration at the cursor: passed over.
  Markup skipMarkup() {
    static const struct {
      const char *open, *close, *unclosed;
    } kKinds[] = {{"<!--", "-->", "comment never closed"},
                  {"<![CDATA[", "]]>", "CDATA section never closed"},
                  {"<?", "?>", "processing instruction never closed"},
                  {"<!", ">", "<! declaration never closed"}};
    for (const auto& k : kKinds) {
      if (xml_.compare(i_, std::char_traits<char>::length(k.open), k.open) != 0) continue;
      const size_t e = xml_.find(k.close, i_);
      if (e == std::string::npos) return fail(i_, k.unclosed), Markup::Unclosed;
      i_ = e + std::char_traits<char>::length(k.close);
      return Markup::Skipped;
    }
    return Markup::None;
  }

  // A tag at the cursor: closes the open element, or opens one (recorded when it is the root's direct child).
  bool element() {
    const size_t n = xml_.size(), start = i_;
    const bool closing = i_ + 1 < n && xml_[i_ + 1] == '/';
    size_t j = i_ + (closing ? 2 : 1);
    const size_t nameStart = j;
    while (j < n && !std::isspace(static_cast<unsigned char>(xml_[j])) && xml_[j] != '>' && xml_[j] != '/') ++j;
    const std::string tag = xml_.substr(nameStart, j - nameStart);
    // Attributes up to the closing '>', honouring quotes.
    char quote = 0;
    const size_t attrStart = j;
    for (; j < n; ++j) {
      const char c = xml_[j];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      }
    }
    if (j >= n) return fail(start, "tag <" + tag + "> never closed with '>'");
    const bool selfClosing = !closing && xml_[j - 1] == '/';
    if (tag.empty()) return fail(start, "a '<' that starts no tag");
    if (closing) {
      if (stack_.empty()) return fail(start, "</" + tag + "> closes no open element");
      if (stack_.back().tag != tag)
        return fail(start, "</" + tag + "> closes <" + stack_.back().tag + "> opened on line " +
                               std::to_string(stack_.back().line));
      stack_.pop_back();
    } else {
      if (stack_.size() == 1)
        out_.topLevel.push_back({tag, nameAttribute(xml_.substr(attrStart, j - attrStart)), lineAt(start)});
      if (!selfClosing) stack_.push_back({tag, lineAt(start)});
    }
    i_ = j + 1;
    return true;
  }

  const std::string& xml_;
  XmlScan out_;
  std::vector<Open> stack_;
  size_t i_ = 0, lineCountedTo_ = 0;
  int line_ = 1;
};

XmlScan scanXml(const std::string& xml) { return XmlScanner(xml).scan(); }

// ---------------------------------------------------------------------------------------------------------
// urdfdom reports problems only through console_bridge. While parsing, a handler of ours collects the
// messages (for the InputError) and keeps them off the terminal. console_bridge's handler is global, so
// parses are serialised.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages.push_back(text);
  }
  std::vector<std::string> messages;  // errors only: urdfdom's warnings are dropped
};

struct CaptureGuard {
  explicit CaptureGuard(CapturingHandler* h)
      : previous(console_bridge::getOutputHandler()), level(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(h);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);  // errors reach us whatever was set
  }
  ~CaptureGuard() {
    console_bridge::setLogLevel(level);
    console_bridge::useOutputHandler(previous);
  }
  console_bridge::OutputHandler* previous;
  console_bridge::LogLevel level;
};

urdf::ModelInterfaceSharedPtr parseCaptured(const std::string& xml, std::vector<std::string>& messages) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  CapturingHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  {
    CaptureGuard guard(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.messages.push_back(e.what());
      model.reset();
    }
  }
  messages = std::move(handler.messages);
  return model;
}

std::string joinMessages(const std::vector<std::string>& messages) {
  std::string s;
  for (const auto& m : messages) {
    if (m.empty()) continue;
    if (!s.empty()) s += "; ";
    s += m;
  }
  return s;
}

Mat3 rotationOf(const urdf::Rotation& r) { return Quat(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(); }
Vec3 vectorOf(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
// Pose of a child frame c in its parent p as cX_p.
Transform transformOf(const urdf::Pose& pose) {
  return Transform::fromPose(rotationOf(pose.rotation), vectorOf(pose.position));
}

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// ---------------------------------------------------------------------------------------------------------
class Builder {
 public:
  Builder(const std::string& source, const XmlScan& scan) : source_(source) {
    int order = 0;
    for (const auto& e : scan.topLevel) {
      if (e.tag == "joint") {
        jointOrder_.emplace(e.name, order++);
        jointLine_.emplace(e.name, e.line);
      } else if (e.tag == "link") {
        linkLine_.emplace(e.name, e.line);
      }
    }
  }

  Model build(const urdf::ModelInterface& urdfModel) {
    model_ = Model{};
    model_.name = urdfModel.getName();
    model_.sourceFile = source_;
    const auto root = urdfModel.getRoot();
    if (!root) throw InputError(source_, "robot", "no root link");
    Body base;
    base.name = root->name;
    base.parent = -1;
    base.jointType = JointType::Floating;
    model_.bodies.push_back(base);
    visit(*root, 0, Transform::identity(), true);  // the root: often a dummy frame, its mass in fixed children
    checkMasses();
    model_.finalize();
    return std::move(model_);
  }

 private:
  std::string linkWhere(const std::string& name, const std::string& sub = "") const {
    std::string s = "link '" + name + "'";
    if (!sub.empty()) s += " " + sub;
    if (auto it = linkLine_.find(name); it != linkLine_.end()) s += " (line " + std::to_string(it->second) + ")";
    return s;
  }
  std::string jointWhere(const std::string& name, const std::string& sub = "") const {
    std::string s = "joint '" + name + "'";
    if (!sub.empty()) s += " " + sub;
    if (auto it = jointLine_.find(name); it != jointLine_.end()) s += " (line " + std::to_string(it->second) + ")";
    return s;
  }

  // The link's inertia about its own origin, in its own frame; checks what a single link must satisfy.
  // merged: the link hangs off its body through fixed joints (or is the root), so it is only a part of a body.
  Inertia linkInertia(const urdf::Link& link, bool merged) const {
    if (!link.inertial) return Inertia{};
    const urdf::Inertial& in = *link.inertial;
    const std::string where = linkWhere(link.name, "<inertial>");
    if (!std::isfinite(in.mass) || in.mass < 0)
      throw InputError(source_, where, "a mass >= 0 kg (got " + num(in.mass) + ")");
    Mat3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite()) throw InputError(source_, where, "finite inertia values");
    // Each link's tensor must at least be positive semi-definite (a massless frame or point mass is fine
    // when merged; a moving body's combined inertia is checked for definiteness in checkMasses).
    Eigen::SelfAdjointEigenSolver<Mat3> es(I);
    const double scale = std::max(1e-300, es.eigenvalues().cwiseAbs().maxCoeff());
    if (es.eigenvalues().minCoeff() < -1e-12 * scale) {
      if (!merged)
        throw InputError(source_, where,
                         "a positive semi-definite inertia tensor (smallest principal moment " +
                             num(es.eigenvalues().minCoeff()) + " kg m^2)");
      // Published URDFs give sensor frames placeholder tensors (mass 1e-6, every entry 1e-6, some signs
      // flipped), which need not be positive semi-definite. Such a part only adds to its body, whose own
      // tensor is checked below: keep its mass and COM, drop the negative principal moments, and say so.
      const std::string warning = "warning: " + source_ + ": " + where +
                                  ": inertia tensor not positive semi-definite (smallest principal moment " +
                                  num(es.eigenvalues().minCoeff()) +
                                  " kg m^2); merged with its negative principal "
                                  "moments set to 0";
      if (firstTimeInProcess(warning)) std::cerr << warning << "\n";
      I = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
    }
    const Mat3 R = rotationOf(in.origin.rotation);
    return Inertia::fromMassComInertia(in.mass, vectorOf(in.origin.position), R * I * R.transpose());
  }

  // Depth-first over the URDF links. body: the body this link belongs to; X_link_body = linkX_body.
  void visit(const urdf::Link& link, int body, const Transform& X_link_body, bool merged) {
    model_.frames.push_back(Frame{link.name, body, X_link_body});
    model_.bodies[body].inertia =
        model_.bodies[body].inertia + linkInertia(link, merged).transformedToParent(X_link_body);

    std::vector<urdf::JointSharedPtr> joints = link.child_joints;
    std::stable_sort(joints.begin(), joints.end(),
                     [&](const auto& a, const auto& b) { return orderOf(a->name) < orderOf(b->name); });
    for (const auto& jp : joints) {
      const urdf::Joint& j = *jp;
      const auto child = std::find_if(link.child_links.begin(), link.child_links.end(),
                                      [&](const auto& l) { return l->name == j.child_link_name; });
      if (child == link.child_links.end())
        throw InputError(source_, jointWhere(j.name, "<child>"), "a link of the robot");
      // The joint frame (= child link frame) relative to the body: childX_link * linkX_body.
      const Transform X_child_body = transformOf(j.parent_to_joint_origin_transform) * X_link_body;
      switch (j.type) {
        case urdf::Joint::FIXED:
          visit(**child, body, X_child_body, true);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          Body b;
          b.name = (*child)->name;
          b.jointName = j.name;
          b.parent = body;
          b.jointType = j.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
          const Vec3 axis = vectorOf(j.axis);
          if (!axis.allFinite() || axis.norm() < 1e-12)
            throw InputError(source_, jointWhere(j.name, "<axis>"),
                             "a non-zero axis (got " + num(axis.x()) + " " + num(axis.y()) + " " + num(axis.z()) + ")");
          b.axis = axis.normalized();
          b.Xtree = X_child_body;
          b.limits = limitsOf(j);
          const int index = model_.numBodies();
          model_.bodies.push_back(b);
          visit(**child, index, Transform::identity(), false);
          break;
        }
        case urdf::Joint::PLANAR:
          throw InputError(source_, jointWhere(j.name),
                           "a revolute, continuous, prismatic or fixed joint (planar joints are not supported)");
        case urdf::Joint::FLOATING:
          throw InputError(source_, jointWhere(j.name),
                           "a revolute, continuous, prismatic or fixed joint (floating joints are only allowed as the "
                           "implicit joint of the root link; this one is inside the tree)");
        default:
          throw InputError(source_, jointWhere(j.name), "a known joint type");
      }
    }
  }

  int orderOf(const std::string& jointName) const {
    const auto it = jointOrder_.find(jointName);
    return it == jointOrder_.end() ? std::numeric_limits<int>::max() : it->second;
  }

  JointLimits limitsOf(const urdf::Joint& j) const {
    JointLimits lim;
    if (!j.limits) return lim;
    const urdf::JointLimits& l = *j.limits;
    if (j.type != urdf::Joint::CONTINUOUS) {
      if (!(l.lower <= l.upper))
        throw InputError(source_, jointWhere(j.name, "<limit>"),
                         "lower <= upper (got lower " + num(l.lower) + ", upper " + num(l.upper) + ")");
      lim.lower = l.lower;
      lim.upper = l.upper;
    }
    if (!(l.effort >= 0) || !(l.velocity >= 0))
      throw InputError(source_, jointWhere(j.name, "<limit>"), "effort and velocity >= 0");
    lim.effort = l.effort;
    lim.velocity = l.velocity;
    return lim;
  }

  // Moving bodies (merged fixed links included) need a positive mass and a positive-definite inertia: the
  // dynamics divide by them (ABA's D_i, Eq. 58's m_min).
  void checkMasses() const {
    for (int i = 0; i < model_.numBodies(); ++i) {
      const Body& b = model_.bodies[i];
      const std::string role = i == 0 ? "the floating base" : "moving, behind joint '" + b.jointName + "'";
      if (!(b.inertia.m > 0))
        throw InputError(source_, linkWhere(b.name, "<inertial>"),
                         "a positive mass: the link is " + role + " and has mass " + num(b.inertia.m) +
                             " kg (with the fixed links merged into it); massless moving links are not supported");
      const Mat3 Ic = b.inertia.inertiaAtCom();
      Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (Ic + Ic.transpose()));
      if (!(es.eigenvalues().minCoeff() > 0))
        throw InputError(source_, linkWhere(b.name, "<inertial>"),
                         "a positive-definite rotational inertia about the centre of mass: the link is " + role +
                             " and its smallest principal moment is " + num(es.eigenvalues().minCoeff()) + " kg m^2");
    }
  }

  std::string source_;
  std::map<std::string, int> jointOrder_, jointLine_, linkLine_;
  Model model_;
};

}  // namespace

Model loadUrdfString(const std::string& xml, const std::string& sourceName) {
  requireUtf8(xml, sourceName);  // TinyXML would report "Error reading Attributes" without a line
  std::vector<std::string> messages;
  const urdf::ModelInterfaceSharedPtr parsed = parseCaptured(xml, messages);
  const XmlScan scan = scanXml(xml);
  // urdfdom sometimes logs an error and carries on (a bad <inertial> then reads as mass 0): any error counts.
  if (!parsed || !messages.empty()) {
    std::string what = joinMessages(messages);
    if (!scan.error.empty()) what += (what.empty() ? "" : " (") + scan.error + (what.empty() ? "" : ")");
    if (what.empty()) what = "urdfdom could not parse the file";
    throw InputError(sourceName, scan.error.empty() ? "robot" : "xml", "a valid URDF: " + what);
  }
  return Builder(sourceName, scan).build(*parsed);
}

Model loadUrdf(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such file (expected a URDF model)");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "a URDF file, not a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "a readable file (could not open it)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "a readable file (read failed)");
  return loadUrdfString(ss.str(), path);
}

}  // namespace gaittune
