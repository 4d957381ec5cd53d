#pragma once
// The Biovision BVH export of one character: the ASF hierarchy with the gazed motion, plus the
// two eyes as joints under the head, so that animation tools (Blender, Maya, MotionBuilder,
// game engines) import the gaze with the body.
//
// Layout. Joint X sits at bone X's start, since X rotates about its start; a leaf bone gets an
// End Site at its end. Rest axes are the ASF's world axes, so a joint's OFFSET is its parent
// bone's length * direction and every joint's world rotation is the bone's R from forward
// kinematics; its channels hold the local rotation R_parent^T * R = C * M * C^-1. Lengths are
// centimetres. The root has Xposition Yposition Zposition and every joint three rotations,
// Zrotation Xrotation Yrotation (R = Rz * Rx * Ry, in degrees) -- zeros for bones without
// dofs, so every tool reads the same channel layout. A bone whose start moves against its
// parent (its own tx/ty/tz dofs, or its parent's l dof) gets position channels too, holding
// its whole offset in the parent's frame every frame (they replace OFFSET, as Blender reads
// them). A joint with children has no End Site, as BVH has it: the head's own end is not
// written, and a leaf's l dof is not carried (its End Site keeps the rest length).
//
// Eyes: `lefteye` and `righteye`, children of the head joint, at the eye centres; each has an
// End Site one eye diameter (24 mm) along the head's forward axis, and its rotation is the
// minimal one (no roll) that turns the head's forward onto the eye's gaze.

#include "core/io/file_io.h"
#include "core/output/output_formats.h"

namespace glance {

// The BVH text of `context`'s character: its gazed motion and gaze track, in its own ASF space.
std::string format_bvh(const OutputContext& context);

// The output row's writer: format_bvh() as a file.
FileContent write_bvh(const OutputContext& context);

}  // namespace glance
