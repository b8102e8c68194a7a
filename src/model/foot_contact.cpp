#include "gaittune/model/foot_contact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gaittune/model/robot_description.hpp"

namespace gaittune {

namespace {

// A contact sphere one collider offers, in body coordinates.
struct Candidate {
  Vec3 centre = Vec3::Zero();
  double radius = 0;
};

const char* kKinds[] = {"sphere", "capsule end", "cylinder end", "mesh box end"};

// The shank tilt from the vertical up to which a trimmed collider stays above its foot's sole.
constexpr double kMaxTilt = M_PI / 3;

// The collider's contact sphere of kind k (0 sphere, 1 capsule, 2 cylinder, 3 box read from a mesh), if it is one.
bool candidateOf(const Collision& c, int kind, Candidate& out) {
  const Vec3 p = c.X_body.translation();
  const Mat3 R = c.X_body.rotation();  // body <- shape
  switch (kind) {
    case 0:
      if (c.shape != Collision::Shape::Sphere) return false;
      out = {p, c.radius};
      return true;
    case 1:
    case 2: {
      if (c.shape != (kind == 1 ? Collision::Shape::Capsule : Collision::Shape::Cylinder)) return false;
      // the end farther from the knee (the body origin)
      const Vec3 z = R.col(2);
      const Vec3 end = (p + 0.5 * c.length * z).norm() >= (p - 0.5 * c.length * z).norm()
                           ? Vec3(p + 0.5 * c.length * z)
                           : Vec3(p - 0.5 * c.length * z);
      const Vec3 inward = (p - end).normalized();
      // a capsule's cap is its sphere; a cylinder's end holds the sphere of its radius touching the end face
      const double inset = kind == 1 ? 0.0 : std::min(c.radius, 0.5 * c.length);
      out = {end + inset * inward, c.radius};
      return true;
    }
    case 3: {
      if (c.shape != Collision::Shape::Box || c.guessed || p.norm() < 1e-6) return false;
      const Vec3 d = p.normalized();
      int k = 0;
      for (int i = 1; i < 3; ++i)
        if (std::abs(R.col(i).dot(d)) > std::abs(R.col(k).dot(d))) k = i;
      const Vec3 a = R.col(k) * (R.col(k).dot(d) > 0 ? 1.0 : -1.0);
      const Vec3 h = 0.5 * c.size;
      double r = 1e300;
      for (int i = 0; i < 3; ++i)
        if (i != k) r = std::min(r, h[i]);
      r = std::min(r, h[k]);
      out = {p + (h[k] - r) * a, r};
      return true;
    }
  }
  return false;
}

std::string shapeName(const Collision& c) {
  switch (c.shape) {
    case Collision::Shape::Box:
      return c.guessed ? "box standing in for a missing mesh" : "box";
    case Collision::Shape::Sphere:
      return "sphere";
    case Collision::Shape::Cylinder:
      return "cylinder";
    case Collision::Shape::Capsule:
      return "capsule";
  }
  return "shape";
}

}  // namespace

std::vector<int> findLegEnds(const Model& model) {
  std::vector<int> named = findFootFrames(model);
  if (!named.empty()) return named;
  std::vector<int> out;
  for (int i = 1; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    if (b.depth != 4 || b.jointType != JointType::Revolute || b.subtreeSize != 1) continue;
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f)
      if (model.frames[f].body == i && model.frames[f].name == b.name) out.push_back(f);
  }
  return out;
}

FootSphere footSphere(const Model& model, int frame) {
  FootSphere s;
  s.frame = frame;
  const Frame& f = model.frames[frame];
  const Body& body = model.bodies[f.body];
  const Vec3 pFrame = f.position();
  // A frame away from the knee marks the foot: the geometry nearest it. A last link's own frame sits on the knee
  // axis: the geometry farthest from it ends the leg.
  const bool marked = pFrame.norm() > 1e-9;
  for (int kind = 0; kind < 4; ++kind) {
    bool found = false;
    Candidate best;
    double bestScore = -1e300;
    for (const Collision& c : body.collisions) {
      Candidate cand;
      if (!candidateOf(c, kind, cand)) continue;
      const double score = marked ? -(cand.centre - pFrame).norm() : cand.centre.norm();
      if (score > bestScore) bestScore = score, best = cand, found = true;
    }
    if (!found) continue;
    // A foot frame accepts a sphere near it, and other geometry only where its end reaches the frame: a shank's
    // cylinder that stops short of a foot whose mesh is missing is not the foot.
    const double reach = kind == 0 ? std::max(3 * best.radius, 0.05) : best.radius + 0.005;
    if (marked && -bestScore > reach) continue;
    s.centre = f.X_body.E * (best.centre - pFrame);
    s.radius = best.radius;
    s.from = kKinds[kind];
    return s;
  }
  return s;
}

int addContactFrame(Model& model, int frame, const Vec3& centre) {
  if (centre.norm() < 1e-12) return frame;
  const Frame f = model.frames[frame];
  const Vec3 pBody = f.X_body.r + f.X_body.E.transpose() * centre;
  std::string name = f.name + "_contact";
  for (;;) {
    int same = -1;
    for (int g = 0; g < static_cast<int>(model.frames.size()); ++g)
      if (model.frames[g].name == name) same = g;
    if (same < 0) break;
    const Frame& g = model.frames[same];
    if (g.body == f.body && (g.position() - pBody).norm() < 1e-12) return same;
    name += "_";  // a URDF link of that name elsewhere: another name
  }
  Transform X;
  X.E = f.X_body.E;
  X.r = pBody;
  model.frames.push_back(Frame{name, f.body, X});
  return static_cast<int>(model.frames.size()) - 1;
}

namespace {

// How far a collider reaches along d (its support) and how far its points lie from the shank's axis (the line
// through the knee along d), in body coordinates.
void extent(const Collision& col, const Vec3& d, double& reach, double& lateral) {
  const Vec3 p = col.X_body.translation();
  const Mat3 R = col.X_body.rotation();
  auto off = [&](const Vec3& x) { return (x - d * d.dot(x)).norm(); };
  if (col.shape == Collision::Shape::Box) {
    reach = -1e300, lateral = 0;
    for (int i = 0; i < 8; ++i) {
      const Vec3 s((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
      const Vec3 x = p + R * col.size.cwiseProduct(s);
      reach = std::max(reach, x.dot(d));
      lateral = std::max(lateral, off(x));
    }
    return;
  }
  const double a = std::abs(R.col(2).dot(d)), across = std::sqrt(std::max(0.0, 1 - a * a));
  const double half = col.shape == Collision::Shape::Sphere ? 0.0 : 0.5 * col.length;
  const double rimAlong = col.shape == Collision::Shape::Cylinder ? col.radius * across : col.radius;
  reach = p.dot(d) + half * a + rimAlong;
  lateral = off(p) + half * across + col.radius;
}

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v * 1000);
  return buf;
}

}  // namespace

std::vector<std::string> trimCollidersAtFeet(Model& model, const std::vector<int>& contactFrames, double r) {
  std::vector<std::string> lines;
  for (int cf : contactFrames) {
    Body& body = model.bodies[model.frames[cf].body];
    const Vec3 c = model.frames[cf].position();
    if (c.norm() < 1e-6) continue;
    const Vec3 d = c.normalized();
    std::vector<Collision> kept;
    for (Collision col : body.collisions) {
      const Vec3 p = col.X_body.translation();
      const Mat3 R = col.X_body.rotation();
      if (col.shape == Collision::Shape::Sphere && (p - c).norm() < 1e-9) {
        kept.push_back(col);
        continue;
      }
      double reach = 0, lateral = 0;
      extent(col, d, reach, lateral);
      // A point `lateral` off the axis on a plane `back` behind the centre stays above the sole while the shank
      // tilts up to kMaxTilt from the vertical: lateral sin(tilt) <= r + back cos(tilt).
      const double back = std::max(0.0, (lateral * std::sin(kMaxTilt) - r) / std::cos(kMaxTilt));
      const double limit = c.norm() - back, eps = 1e-9;
      const std::string what = "link '" + body.name + "' (with its fixed links): " + shapeName(col);
      if (reach <= limit + eps) {
        kept.push_back(col);
        continue;
      }
      int k = 2;  // the axis to shorten along: the box's axis nearest d, a cylinder's or capsule's own
      if (col.shape == Collision::Shape::Box)
        for (int i = 0; i < 2; ++i)
          if (std::abs(R.col(i).dot(d)) > std::abs(R.col(k).dot(d))) k = i;
      const double a = std::abs(R.col(k).dot(d));
      const double cut = (reach - limit) / std::max(a, 1e-12);
      double& len = col.shape == Collision::Shape::Box ? col.size[k] : col.length;
      if (col.shape == Collision::Shape::Sphere || a < 0.5 || cut >= len - 1e-6) {
        lines.push_back(what + " reaching " + mm(reach - limit) + " mm past the foot sphere dropped");
        continue;
      }
      len -= cut;
      col.X_body.r = p - 0.5 * cut * R.col(k) * (R.col(k).dot(d) > 0 ? 1.0 : -1.0);
      lines.push_back(what + " shortened by " + mm(cut) + " mm so that only the foot sphere reaches the ground");
      kept.push_back(col);
    }
    body.collisions = kept;
  }
  return lines;
}

}  // namespace gaittune
