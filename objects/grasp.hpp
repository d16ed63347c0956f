#pragma once
// The grasp vocabulary every layer shares: grasp types, hand parts, contact models and the contact itself.
//
// It lives here, in the lowest library, because the planner produces contacts, the robot's grasp pose solver
// reaches them and the simulator reports the ones it made: each layer sees objects/ and none sees another, so
// this is the one place a name can be defined once without an arrow pointing upward.
//
// Contact conventions (a contract: tests outside the project rely on them):
// - normal n points INTO the object (the direction the finger pushes) and is unit length;
// - positions and normals are in the object frame O [m] unless a name says otherwise (p_W, n_W).
// The friction cone and wrench conventions built on this are in planner/contact.hpp.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

namespace graspsim {

// The paper's grasp types (section 3.1, Fig. 4).
enum class GraspType { pinch, spherical, thumb_supported_pinch, palm_supported_pinch };

inline constexpr GraspType kAllGraspTypes[] = {GraspType::pinch, GraspType::spherical,
                                               GraspType::thumb_supported_pinch, GraspType::palm_supported_pinch};

// "pinch", "spherical", "thumb_supported_pinch", "palm_supported_pinch".
std::string_view to_string(GraspType type);
// Parses the names above; hyphens may stand for underscores ("thumb-supported-pinch"). nullopt otherwise.
std::optional<GraspType> grasp_type_from_string(std::string_view name);
// "pinch, spherical, thumb_supported_pinch, palm_supported_pinch": for error messages.
std::string known_grasp_types();

// The parts of a three-fingered hand that touch an object: the thumb, the two fingers side by side (F1, F2)
// and the palm. `none` for a contact no hand part is named for (e.g. a case given to `graspsim quality`).
enum class HandPart { none, thumb, finger1, finger2, palm };

inline constexpr HandPart kHandFingers[] = {HandPart::thumb, HandPart::finger1, HandPart::finger2};

// "", "thumb", "F1", "F2", "palm".
std::string_view to_string(HandPart part);
// Parses "thumb", "F1", "F2", "palm"; nullopt otherwise (the empty string included).
std::optional<HandPart> hand_part_from_string(std::string_view name);

enum class ContactModel { frictionless, point, soft };

// "frictionless", "point", "soft".
std::string_view to_string(ContactModel model);
std::optional<ContactModel> contact_model_from_string(std::string_view name);

// The Coulomb friction coefficient assumed when neither the object nor the user gives one.
inline constexpr double kDefaultFriction = 0.5;

struct Contact {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // p_OC, object frame [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit, pointing into the object, object frame
  double friction = kDefaultFriction;                  // Coulomb mu >= 0
  ContactModel model = ContactModel::point;
  double torsional_friction = 0.0;  // soft finger: max torque about n per unit normal force [m] (>= 0)
  HandPart part = HandPart::none;   // hand part making the contact
};

}  // namespace graspsim
