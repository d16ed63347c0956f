#pragma once
// How deep below the object's top edge the fingers of a hand from the top (pinch, spherical, thumb-supported
// pinch) place their contacts, on the real surface (HandGeometry::straight_half_width and edge_reach).
//
// A finger that reaches a side contact on a face farther than straight_half_width from the virtual primitive's
// axis (by an overhang e) passes over the object's top on its way down. Its links run from the knuckle,
// edge_reach_at(hand, e) above the contact, up to where the straight fingers stand, above the highest surface
// there; the surface inward of the contact (sampled at 6 offsets from 2 mm, at most e / 2, to e) must stay below
// that line. On a flat top this is: the contact lies at most edge_reach_at(hand, e) below the edge; on a rising
// one (a vase's shoulder) deeper contacts may pass. A rim that leans out over the contact (a tapered cup's) counts
// too: 2 and 4 mm outward of the contact, the surface stays within that reach above it. Contacts on faces less
// than 0.5 mm beyond the straight fingers, and on caps (normals within 60 degrees of the axis), always pass.
//
// Frames: the object frame O (contacts, the virtual primitive's pose; its axis points to the top). Units: m.
#include <span>
#include <string>

#include "objects/object_model.hpp"
#include "planner/contact.hpp"
#include "planner/preformed_grasp.hpp"

namespace graspsim {

// The deepest below the virtual primitive's top (down to max_depth, in 2 mm steps) at which side contacts in two
// opposite directions (of 12 about the axis) are both within the fingertips' reach (beyond_edge_reach): every
// pattern from the top opposes fingers across the object, so deeper samples need not be drawn. +infinity when the
// hand sets no limit.
double deepest_reachable_depth(const ObjectModel& object, const Primitive& virtual_primitive,
                               const HandGeometry& hand, double max_depth);

// Why a contact lies beyond the fingertips' reach past the edge above it; empty when every one is within it.
std::string beyond_edge_reach(const ObjectModel& object, const Primitive& virtual_primitive,
                              std::span<const Contact> contacts, const HandGeometry& hand);

}  // namespace graspsim
