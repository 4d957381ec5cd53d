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

struct Environment {
  std::string file;  // where it was read from, for messages
  // The file's leading comment block, each line as written (with its '#'; a control byte
  // kept as '?') and '\n'-terminated; saving writes it back first.
  std::string header;
  std::vector<EnvironmentObject> objects;  // in order of first appearance in the file
};

// A read-only view of one frame of an EnvironmentTrack (rows of `count` objects).
struct EnvironmentFrame {
  int count = 0;
  const glm::dvec3* position = nullptr;
  const double* radius = nullptr;
  const glm::dvec3* velocity = nullptr;   // world units per second
  const std::uint8_t* present = nullptr;  // 1 when the object exists this frame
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
    return {object_count, position.data() + at, radius.data() + at, velocity.data() + at,
            present.data() + at};
  }
};

}  // namespace glance
