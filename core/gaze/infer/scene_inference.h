#pragma once
// Inferred gaze put into the document: every character's inferred targets become objects of
// the scene's environment (gaze1, gaze2, ... numbered over all characters in time order), with
// a `look` directive over each one's frames (in a .scene naming the character whose target it
// is, so that it directs that character's gaze alone), sampled, so that the evaluator, the
// exports and the editor see them like any object. What glance-cli augment --infer-gaze and the
// viewer's Gaze > Infer From Motion both run.

#include <vector>

#include "core/gaze/infer/inferred_gaze.h"
#include "core/scene/scene.h"
#include "core/util/error.h"

namespace glance {

// Infers the gaze of every character with a captured motion (its own parameters; snap
// candidates: the environment's objects as sampled) and adds the targets to scene.environment
// (after its objects), then resamples. Returns each character's inference (empty for one
// without motion). Fails, leaving `scene` unchanged, as infer_character_gaze() or
// add_inferred_targets() does.
Expected<std::vector<InferredGaze>> add_inferred_gaze(Scene& scene);

// Whether `name` is what add_inferred_gaze() names a target: "gaze" and a number from 1.
bool is_inferred_target_name(const std::string& name);

}  // namespace glance
