// The browser report of a tuning folder (outputs/<problem>/): one self-contained report.html that works offline
// from file:// — a 3D animation of the replayed trot drawn from the URDF's collision shapes (boxes, spheres,
// cylinders, capsules; meshes as the boxes model/urdf_collision.hpp makes of them), the feet, the ground or
// terrain, ground-reaction-force arrows, foot trails and the commanded speed, with play/pause/scrub/speed
// controls; and interactive plots: the tuning's convergence, the tuned parameters against their bounds, the
// best's Fig. 9 (roll/pitch tracking) and Fig. 11 (stance GRFs) panels, and the limit cycle's multipliers on the
// unit circle when a cycle analysis (cycle/cycle.json) is in the folder.
//
// The animation is computed here, not in the page: the replay's trajectory.csv stores the base pose and the joint
// angles at the control rate; forward kinematics of the model (dynamics/kinematics.hpp) gives every body's world
// pose, sampled at `fps` and embedded as JSON with the shapes. The page interpolates between samples.
//
// three.js is Debian's libjs-three (r111: three.min.js and examples/js/controls/OrbitControls.js), read from
// threeJsDir() and inlined at generation time; nothing is fetched when the page is viewed.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace gaittune::report {

// three.js is not installed where the report looks for it: a runtime failure (exit 1), not bad input.
class MissingThreeJs : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReportOptions {
  std::string dir;        // the tuning folder: best.yaml, convergence.csv, best_replay*/, cycle/ (optional)
  std::string replayDir;  // the replay to animate; "": dir's best_replay*/ of stage 0
  std::string out;        // the HTML file; "": <replayDir given ? replayDir : dir>/report.html
  double fps = 30;        // animation samples per simulated second
  std::string threeDir;   // "": threeJsDir()
};

struct ReportResult {
  std::string path;  // the file written
  std::size_t bytes = 0;
  int frames = 0;                  // animation samples
  double duration = 0;             // s of the replay animated
  std::vector<std::string> notes;  // what is missing from the report and why (no cycle analysis, ...)
};

// Where three.js is read from: $GAITTUNE_THREEJS_DIR if set, else the compiled-in default (CMake's
// GAITTUNE_THREEJS_DIR, /usr/share/javascript/three).
std::string threeJsDir();

// Writes the report. InputError when the folder is not a tuning folder or its files are malformed; MissingThreeJs
// (naming the package to install) when three.js cannot be read.
ReportResult writeReport(const ReportOptions& options);

}  // namespace gaittune::report
