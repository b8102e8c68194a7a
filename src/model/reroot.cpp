// Re-rooting (paper Sec. 4.3); the frame algebra is explained in include/gaittune/model/reroot.hpp.
#include "gaittune/model/reroot.hpp"

#include <algorithm>
#include <functional>

#include "gaittune/common/error.hpp"

namespace gaittune {

RerootedModel reroot(const Model& model, const std::string& newRootLink) {
  return reroot(model, model.bodyIndex(newRootLink));
}

namespace {

// The tree hung from body k, in old indices: each body's new parent and the constant frame change Y_b = newX_old.
struct NewTree {
  std::vector<bool> onPath;  // on the path from the old root to k (k included): their joints reverse
  std::vector<int> parent;   // -1 for k
  std::vector<Transform> Y;  // newX_old per body
};

NewTree hangFrom(const Model& model, int k) {
  const auto& B = model.bodies;
  const int nb = model.numBodies();
  NewTree t;
  // pathChild[b]: for b on the path from the old root to k (k excluded), its child on that path; -1 elsewhere.
  std::vector<int> pathChild(nb, -1);
  t.onPath.assign(nb, false);
  for (int c = k; c != -1; c = B[c].parent) {
    t.onPath[c] = true;
    if (B[c].parent != -1) pathChild[B[c].parent] = c;
  }
  t.parent.assign(nb, -1);
  t.Y.assign(nb, Transform::identity());
  for (int b = 0; b < nb; ++b) {
    if (b == k) continue;
    if (t.onPath[b]) {
      t.parent[b] = pathChild[b];
      t.Y[b] = B[pathChild[b]].Xtree;  // the new frame is the old joint frame J_c, rigidly attached to b
    } else {
      t.parent[b] = B[b].parent;
    }
  }
  // The new root is free to keep any frame: keep the one of its own link, so that re-rooting back restores
  // the original base frame exactly.
  for (const Frame& f : model.frames)
    if (f.body == k && f.name == B[k].name) t.Y[k] = f.X_body;
  return t;
}

// Children in the new tree, ordered by the first frame in their new subtree. Frames come in URDF link preorder
// (children by declaration order), so this reproduces the loader's numbering for any root and makes re-rooting
// reversible; the reversed old parent, which carries the old root's link frame, comes first. Bodies without frames
// in their subtree sort after, in old preorder. Fills out.oldToNew and out.newToOld.
void numberBodies(const Model& model, int k, const NewTree& t, RerootedModel& out) {
  const int nb = model.numBodies();
  std::vector<std::vector<int>> children(nb);
  for (int b = 0; b < nb; ++b)
    if (t.parent[b] != -1) children[t.parent[b]].push_back(b);
  std::vector<long> key(nb);
  for (int b = 0; b < nb; ++b) key[b] = static_cast<long>(model.frames.size()) + b;
  for (int f = static_cast<int>(model.frames.size()) - 1; f >= 0; --f) key[model.frames[f].body] = f;
  std::function<long(int)> subtreeKey = [&](int b) {
    long kmin = key[b];
    for (int c : children[b]) kmin = std::min(kmin, subtreeKey(c));
    key[b] = kmin;
    return kmin;
  };
  subtreeKey(k);
  for (auto& ch : children) std::sort(ch.begin(), ch.end(), [&](int a, int b) { return key[a] < key[b]; });
  out.oldToNew.assign(nb, -1);
  std::function<void(int)> dfs = [&](int b) {
    out.oldToNew[b] = static_cast<int>(out.newToOld.size());
    out.newToOld.push_back(b);
    for (int c : children[b]) dfs(c);
  };
  dfs(k);
}

// The joint of old body b (not the new root) to its new parent p: its own, or the reversed joint of p.
void setJoint(const Model& model, const NewTree& t, int b, Body& nbdy) {
  const Body& old = model.bodies[b];
  const int p = t.parent[b];
  if (!t.onPath[b]) {
    // Same joint; the parent's frame may have moved: bX_pnew = bX_pold * poldX_pnew.
    nbdy.jointName = old.jointName;
    nbdy.jointType = old.jointType;
    nbdy.axis = old.axis;
    nbdy.limits = old.limits;
    nbdy.reversed = old.reversed;
    nbdy.Xtree = old.Xtree * t.Y[p].inverse();
    return;
  }
  // Reversed joint of old body c = p (old tree b -> c). Old: cX_b = XJ(a, q) Xtree_c, so
  //   bX_c = Xtree_c^-1 XJ(a, -q) = Y_b^-1 XJ(-a, q).
  // With b's new frame J_c (Y_b = Xtree_c): newbX_c = XJ(-a, q), and from c's new frame
  //   newbX_cnew = XJ(-a, q) * coldX_cnew = XJ(-a, q) * Y_c^-1, i.e. Xtree' = Y_c^-1, axis' = -a, q' = q.
  // Torque: the joint's generalized force is dual to its rate. Old: tau acts as +tau*a on c and, by
  // reaction, -tau*a on b. New: tau' acts along Phi' = -a on the new child b (i.e. -tau'*a on b) and
  // +tau'*a on c. So tau' = tau is the same physical torque, and its power tau*qd is unchanged.
  const Body& c = model.bodies[p];
  nbdy.jointName = c.jointName;
  nbdy.jointType = c.jointType;
  nbdy.axis = -c.axis;
  nbdy.limits = c.limits;  // q' = q: same range
  nbdy.reversed = !c.reversed;
  nbdy.Xtree = t.Y[p].inverse();
}

}  // namespace

RerootedModel reroot(const Model& model, int k) {
  const int nb = model.numBodies();
  if (k < 0 || k >= nb)
    throw InputError(model.sourceFile, "re-root body",
                     "a body index in [0, " + std::to_string(nb) + ") (got " + std::to_string(k) + ")");
  const NewTree t = hangFrom(model, k);
  RerootedModel out;
  numberBodies(model, k, t, out);

  Model& m = out.model;
  m.name = model.name;
  m.sourceFile = model.sourceFile;
  m.gravity = model.gravity;
  m.bodies.resize(nb);
  out.newFromOld.resize(nb);
  for (int i = 0; i < nb; ++i) {
    const int b = out.newToOld[i];
    const Body& old = model.bodies[b];
    Body& nbdy = m.bodies[i];
    nbdy.name = old.name;
    // Inertia about the new frame's origin, in new coordinates: Y^-1 = oldX_new (RBDA Eq. 2.66).
    nbdy.inertia = old.inertia.transformedToParent(t.Y[b].inverse());
    out.newFromOld[i] = t.Y[b];
    // Collision shapes ride on the body like frames: shapeX_bnew = shapeX_bold * boldX_bnew.
    nbdy.collisions = old.collisions;
    for (Collision& c : nbdy.collisions) c.X_body = c.X_body * t.Y[b].inverse();
    if (b == k) {
      nbdy.parent = -1;
      nbdy.jointType = JointType::Floating;
      nbdy.jointName.clear();
      nbdy.Xtree = Transform::identity();
      continue;
    }
    nbdy.parent = out.oldToNew[t.parent[b]];
    setJoint(model, t, b, nbdy);
  }
  // Frames keep their order: frame f on old body b, fX_bnew = fX_bold * boldX_bnew.
  m.frames = model.frames;
  for (Frame& f : m.frames) {
    const int b = f.body;
    f.body = out.oldToNew[b];
    f.X_body = f.X_body * t.Y[b].inverse();
  }
  m.finalize();
  return out;
}

}  // namespace gaittune
