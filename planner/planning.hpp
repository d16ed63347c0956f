#pragma once
// The planning loop of paper section 3.2, steps 1-6:
//  1. the virtual primitive of the object (ObjectModel::virtual_primitive: the primitive itself, or the fit of a
//     mesh);
//  2. a preformed grasp from the taxonomy, its parameters sampled in their ranges (planner/preformed_grasp.hpp);
//  3. rays from the finger-prints to the real surface: by default towards the object origin (the virtual
//     primitive's origin, paper step 3), optionally towards the axis point at the print's own depth; the first
//     hit of each ray, with the surface normal there, is a contact (a ray that misses makes the sample invalid,
//     and so does, for a hand from the top, a finger contact deeper below the edge above it than the fingertips
//     reach: planner/edge_reach.hpp, HandGeometry::edge_reach);
//  4. force closure and J of the contacts (planner/quality.hpp);
//  5. not force closure, or J below min_J: re-sample by perturbing the previous parameters (small Gaussian steps
//     in angle, depth, ...), as in paper Figs. 5 and 10; after an accepted grasp, a fresh uniform sample;
//  6. after N trials of one grasp type, the next type of the taxonomy.
// The loop ends when K grasps are accepted (and, if asked, enough not-force-closure samples kept) or every type
// has had its N trials; if not-force-closure samples are still short, probe samples follow (PlanOptions). Accepted grasps come back ranked
// (better_quality: force closure, unbounded J, then J descending); rejected samples (valid contacts, but not
// force closure or below min_J) are kept, in sampling order, for physics to test both sides of the prediction.
//
// Wrench settings of every grasp: center = the virtual primitive's origin (the point the rays aim at; for
// primitives the object origin, for a cone on the axis at half height); torque_scale = the virtual primitive's
// largest distance from that origin (box: |half extents|, sphere: r, cylinder: sqrt(r^2 + (h/2)^2), cone:
// sqrt(R^2 + (h/2)^2)), so that J does not change when the object is scaled.
//
// Deterministic: one generator, passed in, makes every random choice; the same object, options and generator
// state give bit-identical grasps. Wall-clock times are measured and reported, never used to decide.
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "objects/object_model.hpp"
#include "planner/contact.hpp"
#include "planner/preformed_grasp.hpp"
#include "planner/quality.hpp"
#include "planner/taxonomy.hpp"

namespace graspsim {

enum class RayTarget {
  origin,  // towards the virtual primitive's origin (default, paper step 3)
  axis,    // towards the axis point at the finger-print's depth (cap prints: along the axis)
};
std::string_view to_string(RayTarget target);
std::optional<RayTarget> ray_target_from_string(std::string_view name);

struct GraspParameter {
  std::string name;  // as in ParameterRange: "angle" [rad], "depth" [m], "spacing" [m], "wrap" [rad], ...
  double value = 0.0;
};

struct GraspCandidate {
  GraspType type = GraspType::pinch;
  std::vector<GraspParameter> params;
  std::vector<Contact> contacts;  // thumb, F1, F2, then any palm contacts; object frame
  WrenchSettings settings;        // cone edges, center, torque_scale used for its quality
  int trials = 0;                 // samples drawn to find it (1 + perturbations since the previous fresh sample)
};

struct PlannedGrasp {
  GraspCandidate candidate;
  Quality quality;
};

enum class RejectReason { not_force_closure, below_threshold };
std::string_view to_string(RejectReason reason);

struct RejectedSample {
  GraspCandidate candidate;
  Quality quality;  // without epsilon
  RejectReason reason;
};

// What happened to one grasp type.
struct TypeReport {
  GraspType type = GraspType::pinch;
  std::string skipped;  // non-empty: the pattern does not fit the object (why); no trials were made
  int trials = 0;       // samples drawn
  int invalid = 0;      // samples whose prints fell off the virtual primitive or whose rays missed the object
  int rejected = 0;     // valid samples not force closure or below min_J
  int accepted = 0;     // grasps accepted
  std::vector<std::pair<std::string, int>> invalid_reasons;  // reason -> count, in order of first occurrence
};

struct PlanOptions {
  std::vector<GraspType> types;  // grasp types to try in order; empty: the taxonomy's list for the primitive kind
  int trials = 50;               // N: samples per grasp type (>= 1)
  int grasps = 5;                // K: accepted grasps to collect (>= 1)
  double min_J = 0.1;            // J threshold of step 5 (an unbounded J always passes)
  std::optional<double> friction;  // mu of every contact; default: surface_friction(object)
  int cone_edges = 8;            // friction cone edges (>= 3)
  ContactModel contact_model = ContactModel::point;
  double torsional_friction = 0.0;  // soft contacts only [m]
  RayTarget rays = RayTarget::origin;
  bool compute_epsilon = true;   // Ferrari-Canny epsilon of the accepted grasps
  int max_rejected = 1000;       // rejected samples kept (the rest only counted)
  // Physics checks both sides of the prediction: keep sampling (within each type's N trials) until this many
  // not-force-closure samples are kept as well; grasps accepted beyond K meanwhile are dropped.
  int rejected_wanted = 0;
  // When the patterns' own samples leave rejected_wanted unmet (on exact cylinders, cones and spheres every
  // preform closes), probe samples: a pattern's prints with one finger's (the thumb's, F1's, F2's in turn) turned
  // round the primitive's axis (turn_finger_print), so that the fingers no longer oppose: every other probe by
  // the least turn that breaks force closure (tried in steps of 5 degrees up to 150) and a margin of 10-25
  // degrees past it, its fingers still nearly facing their contacts; the others by 30-150 degrees, which reach
  // past a neighbouring finger where the least turn runs into it. Up to N per type; kept only when not force
  // closure, with the extra parameter "<finger>_displacement" [rad].
  bool probe_rejected = true;
  HandGeometry hand;
};

// One finger's print turned by `angle` [rad] about the virtual primitive's axis (through its origin) and moved out
// beyond the primitive, so that a ray shot from it finds the surface wherever the turn put it (a box's other
// face): the probe samples' displacement. false when `part` has no print or its print lies on the axis.
bool turn_finger_print(std::vector<FingerPrint>& prints, const Primitive& vp, HandPart part, double angle);

// Checks the options; throws InputError("", ...) on a value out of range (negative friction, K < 1, ...).
void validate(const PlanOptions& options);

struct PlanTiming {
  double total_s = 0.0;                // the whole loop, after loading and fitting
  std::optional<double> first_grasp_s; // until the first accepted grasp
};

struct PlanResult {
  PrimitiveFit virtual_primitive;
  WrenchSettings settings;
  double friction = kDefaultFriction;
  std::vector<GraspType> types;           // the types to try, in order (reports: the ones tried)
  std::vector<PlannedGrasp> grasps;       // accepted, best first
  std::vector<RejectedSample> rejected;   // in sampling order, at most max_rejected
  int rejected_total = 0;                 // samples of the planning loop rejected, kept or not (not the probes)
  int rejected_not_force_closure = 0;     // of the kept ones (probes included), those not force closure
  int probes = 0;                         // probe samples kept in `rejected` (PlanOptions::probe_rejected)
  std::vector<TypeReport> reports;        // one per type tried
  int samples = 0;
  int invalid_samples = 0;
  PlanTiming timing;

  bool found() const { return !grasps.empty(); }
};

// The wrench settings the planner uses for a virtual primitive (center, torque_scale as described above).
WrenchSettings planning_wrench_settings(const Primitive& virtual_primitive, int cone_edges);
// The virtual primitive's largest distance from its origin [m].
double characteristic_size(const Primitive& primitive);

// Step 3: one ray per finger-print to the object's real surface. The ray starts a little outside the print and
// ends at its target; a contact is the first hit, with normal = minus the outward surface normal. nullopt (and
// why) when a ray misses or hits a back face.
std::optional<std::vector<Contact>> shoot_finger_prints(const ObjectModel& object, const Primitive& virtual_primitive,
                                                        std::span<const FingerPrint> prints, RayTarget target,
                                                        const Contact& contact_template, std::string* why = nullptr);

// Steps 1-6. The generator is advanced; pass the same seed for the same plan.
PlanResult plan_grasps(const ObjectModel& object, const Taxonomy& taxonomy, const PlanOptions& options,
                       std::mt19937_64& rng);

}  // namespace graspsim
