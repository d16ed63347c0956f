#include "objects/grasp.hpp"

#include <algorithm>

namespace graspsim {

std::string_view to_string(GraspType type) {
  switch (type) {
    case GraspType::pinch: return "pinch";
    case GraspType::spherical: return "spherical";
    case GraspType::thumb_supported_pinch: return "thumb_supported_pinch";
    case GraspType::palm_supported_pinch: return "palm_supported_pinch";
  }
  return "unknown";
}

std::optional<GraspType> grasp_type_from_string(std::string_view name) {
  std::string normal(name);
  std::replace(normal.begin(), normal.end(), '-', '_');
  for (GraspType type : kAllGraspTypes)
    if (to_string(type) == normal) return type;
  return std::nullopt;
}

std::string known_grasp_types() {
  std::string list;
  for (GraspType type : kAllGraspTypes) list.append(list.empty() ? "" : ", ").append(to_string(type));
  return list;
}

std::string_view to_string(HandPart part) {
  switch (part) {
    case HandPart::none: return "";
    case HandPart::thumb: return "thumb";
    case HandPart::finger1: return "F1";
    case HandPart::finger2: return "F2";
    case HandPart::palm: return "palm";
  }
  return "unknown";
}

std::optional<HandPart> hand_part_from_string(std::string_view name) {
  for (HandPart part : {HandPart::thumb, HandPart::finger1, HandPart::finger2, HandPart::palm})
    if (to_string(part) == name) return part;
  return std::nullopt;
}

std::string_view to_string(ContactModel model) {
  switch (model) {
    case ContactModel::frictionless: return "frictionless";
    case ContactModel::point: return "point";
    case ContactModel::soft: return "soft";
  }
  return "unknown";
}

std::optional<ContactModel> contact_model_from_string(std::string_view name) {
  for (ContactModel model : {ContactModel::frictionless, ContactModel::point, ContactModel::soft})
    if (to_string(model) == name) return model;
  return std::nullopt;
}

}  // namespace graspsim
