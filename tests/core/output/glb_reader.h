#pragma once
// A small reader of the .glb files Glance writes, independent of the writer: the container,
// the JSON (a tiny parser), float accessors, and the node hierarchy evaluated at a key of the
// animation, so tests can compare what a viewer would show with Glance's own kinematics.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

namespace glance::test {

struct Json {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  double number = 0.0;
  std::string text;
  std::vector<Json> items;              // array
  std::map<std::string, Json> members;  // object

  bool has(const std::string& key) const { return members.count(key) != 0; }
  const Json& operator[](const std::string& key) const;  // a null Json when missing
  const Json& operator[](std::size_t i) const { return items.at(i); }
  std::size_t size() const { return items.size(); }
  int integer() const { return static_cast<int>(number); }
};

// Parses `text`; sets `error` (and returns null) on malformed input.
Json parse_json(std::string_view text, std::string& error);

struct Glb {
  Json json;
  std::string bin;
  std::string error;  // empty when the file read back
  std::size_t json_chunk_length = 0;
};

// Reads a .glb: header (magic, version 2, total length), JSON chunk, optional BIN chunk.
Glb read_glb(const std::string& bytes);

// Every value of float accessor `accessor` (element after element).
std::vector<float> accessor_floats(const Glb& glb, int accessor);

// Node `node`'s world matrix with every animated channel at key `key` (the last key of a
// shorter sampler; the nodes' own TRS alone for a key < 0), the rest of its TRS from the node.
class GltfPose {
 public:
  explicit GltfPose(const Glb& glb);
  void set_key(int key);
  const glm::dmat4& world(int node) const { return world_[static_cast<std::size_t>(node)]; }
  int parent(int node) const { return parent_[static_cast<std::size_t>(node)]; }
  int find(std::string_view name) const;  // the first node called `name`, or -1

 private:
  struct Channel {
    int node;
    std::string path;
    std::vector<float> values;
    int width;
  };
  const Glb& glb_;
  std::vector<int> parent_;
  std::vector<Channel> channels_;
  std::vector<glm::dmat4> world_;
};

}  // namespace glance::test
