#pragma once
// Writes AMC motion. Unchanged values keep the characters they were read with, so a clip
// read and written without change is byte-identical to its source.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/file_io.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"
#include "core/util/error.h"

namespace glance {

std::string format_amc(const Motion& motion, const Skeleton& skeleton);

// Lines a caller adds to every frame, after the frame's last line: appends frame `frame`'s
// extra lines to `out`, each ended by `eol` (the clip's own line ending). Called once per frame
// in order; must not allocate per frame beyond `out`'s growth.
using AmcFrameLines = std::function<void(int frame, std::string_view eol, std::string& out)>;

// The same text as pieces: runs of the motion's source (views into it) and stretches of
// `generated` (changed and added lines). Valid while both live and neither changes. With
// `extra`, every frame ends with the lines it appends (lines of bones the skeleton lacks,
// such as added eye bones); everything else is as without it.
void format_amc_pieces(const Motion& motion, const Skeleton& skeleton, std::string& generated,
                       std::vector<std::string_view>& pieces, const AmcFrameLines& extra = {});

// format_amc()'s text as a file content, straight from the pieces (the unchanged source is
// never copied in memory), made a few thousand frames at a time as it is written (a long
// clip's rewritten lines are never all in memory); valid while `motion` and `skeleton` live
// and do not change. `extra` as for format_amc_pieces() (it is called while the content is
// written, so whatever it refers to must live as long); `reserve_per_frame` bytes of generated
// text a frame are reserved up front.
//
// With `ready`, each stretch of frames is made once ready() says they are final, and the
// stretches are a few hundred frames, so that writing follows a gaze run closely.
FileContent amc_file_content(const Motion& motion, const Skeleton& skeleton,
                             const AmcFrameLines& extra = {}, std::size_t reserve_per_frame = 0,
                             FramesReady ready = {});

// Writes format_amc()'s text to `path` atomically, straight from the pieces. Fails like
// write_file_atomic().
Expected<void> write_amc_file(const std::string& path, const Motion& motion,
                              const Skeleton& skeleton);

}  // namespace glance
