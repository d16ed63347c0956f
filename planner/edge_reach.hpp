#pragma once
// How deep below the object's top edge the fingers of a hand from the top (pinch, spherical, thumb-supported
// pinch) place their contacts, on the real surface (HandGeometry::straight_half_width and edge_reach).
//
// A finger that reaches a side contact on a face farther than straight_half_width from the virtual primitive's
// axis passes over the object's top on its way down: its knuckle and proximal phalanx stay above the surface just
// inward of the contact, so the contact lies at most edge_reach below the highest point of the surface there.
// "Just inward" is every offset up to the face's distance beyond straight_half_width (where the straight fingers
// stand). Contacts on nearer faces, and on caps (normals within 60 degrees of the axis), always pass.
//
// Frames: the object frame O (contacts, the virtual primitive's pose; its axis points to the top). Units: m.
#include <span>
#include <string>

#include "objects/object_model.hpp"
#include "planner/contact.hpp"
#include "planner/preformed_grasp.hpp"

namespace graspsim {

// How far below the virtual primitive's top the edge lies that fingers pass over on their way to its side faces:
// in each of 12 directions about the axis, the highest surface just inward of the face (as for a contact at the
// top), the deepest of those. About 0 when the object is the primitive; a bottle's shoulder below its neck; 0 when
// every face is nearer than straight_half_width (or the hand has none).
double rim_depth(const ObjectModel& object, const Primitive& virtual_primitive, const HandGeometry& hand);

// Why a contact lies beyond the fingertips' reach past the edge above it; empty when every one is within it.
std::string beyond_edge_reach(const ObjectModel& object, const Primitive& virtual_primitive,
                              std::span<const Contact> contacts, const HandGeometry& hand);

}  // namespace graspsim
