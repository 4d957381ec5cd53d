#pragma once
// Reads .scene files. Plain text; '#' starts a comment; blank lines are ignored; fields are
// separated by spaces or tabs (so paths cannot hold them); one statement per line:
//   character <name> <asf> <amc> <x> <y> <z> <heading_deg>
//   environment <path>
// Paths are relative to the scene file's folder (absolute paths stay as they are). The offset
// x y z is in world ASF units and the heading in degrees about +Y (scene_placement.h). A scene
// has at least one character and at most one environment line.

#include <string>
#include <string_view>
#include <vector>

#include "core/scene/scene_placement.h"
#include "core/util/error.h"

namespace glance {

// One `character` line, parsed but not loaded.
struct SceneCharacterLine {
  std::string name;
  std::string asf_path, amc_path;  // resolved against the scene file's folder
  ScenePlacement placement;
  int line = 0;
};

// A parsed scene file: what it names, nothing loaded yet.
struct SceneDesc {
  std::string file;
  std::vector<SceneCharacterLine> characters;
  std::string environment_path;  // resolved; empty when there is no environment line
  int environment_line = 0;
};

// Parses scene text; `file` names it in errors and gives the folder paths are resolved against.
// Fails with file:line on an unknown keyword, a wrong field count, a non-numeric or non-finite
// number, a character name that is not a plain file name (letters, digits, '_', '-', '.', not
// starting with '.'), a name used twice, or a second environment line; with file alone when
// there is no character line.
Expected<SceneDesc> parse_scene(std::string_view text, const std::string& file);

}  // namespace glance
