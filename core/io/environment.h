#pragma once
// The objects a character can look at. `Environment` is the file's content: per object, either
// its keys (frame, position, radius) in frame order, or the bone that carries it. An
// `EnvironmentTrack` is the runtime form: every object sampled at every clip frame into flat
// frame-major arrays, so per-frame code reads one contiguous row per frame.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace glance {

// One listed line of an .environment file.
struct EnvironmentKey {
  int frame = 0;          // AMC frame number
  glm::dvec3 position{};  // world, ASF length units (the root translation's space)
  double radius = 0.0;    // the object's size
};

// An object carried by a bone: `attach <name> <bone> <dx> <dy> <dz> <size> [<first> <last>]`.
// It sits at the bone's end plus `offset` expressed in the bone's posed axis frame R·C.
struct EnvironmentAttachment {
  // As written: "<bone>" for a lone clip, "<character>/<bone>" in a .scene's environment.
  std::string bone;
  glm::dvec3 offset{};  // in the bone's axis frame R·C, ASF length units
  double radius = 0.0;
  bool ranged = false;  // exists only on AMC frames [first, last] (inclusive)
  int first = 0;
  int last = 0;
};

struct EnvironmentObject {
  std::string name;
  std::vector<EnvironmentKey> keys;  // keyed: sorted by frame, one per frame at most
  // Set: the object rides on a bone and has no keys.
  std::optional<EnvironmentAttachment> attachment;
  int line = 0;  // the file line that first names it (0 when made in the editor)

  bool attached() const { return attachment.has_value(); }
};

// A line that directs attention rather than placing an object:
//   look <first> <last> <name> [<who>]     fixate <name> on AMC frames first..last (inclusive)
//   ignore <first> <last> <name> [<who>]   never choose <name> on those frames
//   priority <name> <factor>               multiply <name>'s attention weight (eq. 2.1) by
//                                          factor >= 0
// <name> is an object of the file or, in a .scene, a character. In a .scene, <who> names the
// one character whose gaze a look or ignore directs (without it, every character's). Lines
// apply in file order, so where two disagree on a frame the later one wins.
enum class DirectiveKind { look, ignore, priority };

struct GazeDirective {
  DirectiveKind kind = DirectiveKind::look;
  int first = 0, last = 0;  // AMC frame numbers (look, ignore)
  std::string name;
  double factor = 1.0;  // priority
  int line = 0;         // the file line (0 when made in the editor)
  std::string who;      // look, ignore in a .scene: only this character's gaze (empty: all)
};

struct Environment {
  std::string file;  // where it was read from, for messages
  // The file's leading comment block, each line as written (with its '#'; a control byte
  // kept as '?') and '\n'-terminated; saving writes it back first.
  std::string header;
  std::vector<EnvironmentObject> objects;  // in order of first appearance in the file
  std::vector<GazeDirective> directives;   // in file order
};

// A read-only view of one frame of an EnvironmentTrack (rows of `count` objects).
struct EnvironmentFrame {
  int count = 0;
  const glm::dvec3* position = nullptr;
  const double* radius = nullptr;
  const glm::dvec3* velocity = nullptr;   // world units per second
  const std::uint8_t* present = nullptr;  // 1 when the object exists this frame
  // The directives as they apply to this frame (GazeEvaluator fills them; a track's own frames
  // carry none): each object's weight factor (nullptr: all 1; 0 removes it), 1 where an object
  // is ignored (nullptr: none), and the object a `look` fixates (-1: none).
  const double* priority = nullptr;
  const std::uint8_t* ignored = nullptr;
  int look = -1;

  // Whether attention may choose object `o` at all this frame (present, not ignored, not
  // removed by a zero priority).
  bool selectable(int o) const {
    return present[o] && !(ignored && ignored[o]) && !(priority && priority[o] == 0.0);
  }
  // The factor on object `o`'s weight.
  double weight_factor(int o) const { return priority ? priority[o] : 1.0; }
};

// Every object at every clip frame; index [frame * object_count + object].
struct EnvironmentTrack {
  int object_count = 0;
  int frame_count = 0;
  std::vector<std::string> names;
  std::vector<glm::dvec3> position;
  std::vector<double> radius;
  std::vector<glm::dvec3> velocity;
  std::vector<std::uint8_t> present;

  // The objects at clip frame `f` (0-based clip index, not the AMC number).
  EnvironmentFrame frame(int f) const {
    const size_t at = static_cast<size_t>(f) * static_cast<size_t>(object_count);
    EnvironmentFrame view;
    view.count = object_count;
    view.position = position.data() + at;
    view.radius = radius.data() + at;
    view.velocity = velocity.data() + at;
    view.present = present.data() + at;
    return view;
  }
};

}  // namespace glance
