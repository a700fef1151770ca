#pragma once
// Reading Box2D 2.4.1's contacts for the box2d engine (box2d_engine.cpp): what a fixture's user data
// says it is, and the force, normal and point of each contact, in SI units. Seen only by the adapter.
#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

#include "physics/engine.hpp"

namespace crushbox::box2d_contacts {

// pile edges: bit 54 (55) of the user data set when vertex 1 (2) is shared with a tip face
constexpr int tip_end_shift = 54;

// a fixture's user data: kind, face and index in one integer (pile edges add their tip ends' bits)
std::uintptr_t encode(BodyRef ref);
BodyRef decode(std::uintptr_t bits);

// The face of a pile that a contact touches: a disc on the end of a pile edge (a corner) pushes on
// the corner, and a corner shared with a tip face counts as tip.
Face pile_face(b2Contact* c, b2Fixture* pile_fixture, Face face);

// One contact with the regular solve's impulses (never the TOI reports), `unit` m per Box2D length,
// over a step of `time_step` s: false when it carried no force; two discs: also their overlap / the
// smaller radius.
bool read_contact(b2Contact* c, double unit, double time_step, ContactForce& f, double& overlap_fraction);

// Two-sided edges do not know their neighbours: a disc on a pile corner touches the vertex of both
// edges that meet there and Box2D solves two contacts at one point. The disc has one contact there
// (coordination and P1 of the breakage rule): merged, forces added. `scratch` is reused.
void merge_corner_contacts(std::vector<ContactForce>& list, double unit, std::vector<std::size_t>& scratch);

// a contact's two bodies, pile faces as pile_face says
void contact_bodies(b2Contact* c, BodyRef& a, BodyRef& b);
// a touching contact's unit normal from a to b: two discs, the line of their centres
Eigen::Vector2d contact_normal(b2Contact* c, const BodyRef& a, const BodyRef& b);

} // namespace crushbox::box2d_contacts
