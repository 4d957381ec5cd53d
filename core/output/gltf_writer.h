#pragma once
// glTF 2.0 binary (.glb) export: a character as a skinned figure that plays its gazed clip in
// any glTF viewer. A node per ASF bone (named as in the ASF, at the bone's start, rotated by
// its local rotation R_parent^T * R) plus `lefteye` and `righteye` under the head (at the eye
// centres, local +Z = gaze); a capsule per bone and two eyeballs with irises, each vertex
// skinned to one joint; one animation sampling every joint at every frame (LINEAR). Metres,
// the ASF's own axes (CMU is Y-up, as glTF is).

#include "core/io/file_io.h"
#include "core/output/output_formats.h"

namespace glance {

// The character `context.character`, in its own ASF space.
FileContent gltf_character_content(const OutputContext& context);

// The whole scene: every character under a node of its placement, and the environment's
// objects as spheres that move (and shrink to nothing on frames where they do not exist).
FileContent gltf_scene_content(const OutputContext& context);

}  // namespace glance
