// A Poincare return map x_{k+1} = P(x_k) of a periodic motion (one stride), as the fixed-point and Floquet
// analyses see it: a fixed-size vector of named coordinates, a typical scale per coordinate, and P itself.
//
// Legend: x a point on the Poincare section (the section condition and the cyclic coordinates already removed),
// P the stride map, s the coordinate scales (a meaningful change of each coordinate; residuals are divided by s and
// finite-difference steps are multiples of s).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace gaittune::cycle {

struct StrideStep {
  bool ok = false;      // false: no next section crossing (a fall, a missed event, a changed mode)
  Eigen::VectorXd x;    // P(x) when ok
  double duration = 0;  // s, time from section to section
  std::string message;  // why not ok
};

class StrideMap {
 public:
  virtual ~StrideMap() = default;
  virtual int dimension() const = 0;
  virtual std::vector<std::string> names() const = 0;
  virtual Eigen::VectorXd scale() const = 0;
  // Deterministic: the same x always gives the same result.
  virtual StrideStep apply(const Eigen::VectorXd& x) const = 0;
  // True when apply may run on several threads at once (the Jacobian's columns then go to the current TBB arena).
  virtual bool concurrentApply() const { return false; }
};

}  // namespace gaittune::cycle
