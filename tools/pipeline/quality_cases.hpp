#pragma once
// The cases of `graspsim quality`, read and evaluated (a contract, see README.md):
//   case = {"contacts":[{"position":[x,y,z], "normal":[x,y,z], "friction":0.5, "model":"point",
//           "torsional_friction":t}], "cone_edges":8, "center":[x,y,z], "torque_scale":1.0}
//        | {"wrenches":[[fx,fy,fz,tx,ty,tz], ...]}
// A document holds one case or an array of cases. Unknown keys are ignored. Every bad value is an InputError
// naming the file, the line, the case and the key. Positions in the case's own frame [m]; normals point into the
// object and are normalised here.
// Evaluation runs on `jobs` threads; results land by index, so they do not depend on the thread count.
#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pipeline/force_limited_cases.hpp"
#include "planner/quality.hpp"

namespace graspsim::pipeline {

using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;  // primitive wrenches, one per column

struct QualityCases {
  bool batch = false;  // the document was an array (print an array of results)
  std::vector<WrenchMatrix> cases;
  // Parallel to cases: the force-limited keys of a case ("max_normal_force", "test_wrenches"), if it has them.
  std::vector<std::optional<ForceLimitedCase>> force_limited;
};

// Parses and checks the cases of a document (text read from path; path names it in errors). Sequential: the
// first bad case is the one reported.
QualityCases read_quality_cases(const std::string& text, const std::string& path);

// Quality of every case, in order. jobs <= 0: every core (never more threads than one per 8 cases).
std::vector<Quality> evaluate_quality_cases(std::span<const WrenchMatrix> cases, int jobs);

}  // namespace graspsim::pipeline
