#pragma once
// The skeleton export with eye bones: the character's ASF with the eye bones of eye_bones.h
// added, and the AMC for it (the clip's AMC with each frame's eye lines appended).

#include "core/io/file_io.h"
#include "core/output/output_formats.h"

namespace glance {

// The ASF: the character's skeleton, every section as read, plus the eye bones.
FileContent write_asf_with_eyes(const OutputContext& context);

// The AMC for that ASF: the clip's AMC as write_amc writes it, byte for byte, with
// "lefteye rx ry rz" and "righteye rx ry rz" after each frame's last line (the clip's angle
// unit). Falls back to the plain AMC when the eye bones cannot be made.
FileContent write_amc_with_eyes(const OutputContext& context);

}  // namespace glance
