#pragma once
// Assembles a glTF 2.0 binary (.glb): the JSON arrays (nodes, meshes, accessors, ...) as text
// and one binary buffer, every block of it starting on a 4-byte boundary. The glTF writer
// (gltf_writer.h) decides what goes in; this only knows the container and its bookkeeping.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/file_io.h"

namespace glance {

// Appends `v` in its shortest form that reads back exactly (non-finite values as 0).
void append_json_number(std::string& out, double v);
// Appends `s` as a JSON string, quoted and escaped.
void append_json_string(std::string& out, std::string_view s);

class GlbBuilder {
 public:
  // glTF's component types and buffer view targets.
  static constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
  static constexpr int kNoTarget = 0, kArrayBuffer = 34962, kElementArrayBuffer = 34963;

  explicit GlbBuilder(std::size_t bin_reserve = 0);

  // Copies `bytes` bytes into the buffer (padded to 4) as a new buffer view; its index.
  int add_view(const void* data, std::size_t bytes, int target);
  // A new zeroed buffer view of `bytes` bytes, to be filled in place through view_data(); its
  // index.
  int reserve_view(std::size_t bytes, int target);
  // The bytes of view `view`; valid until the next view is added.
  char* view_data(int view) { return bin_.data() + view_offset_[static_cast<std::size_t>(view)]; }
  // An accessor of `count` elements of `type` ("SCALAR", "VEC3", ...) with `components` values
  // of `component_type` each, over view `view`; `min`/`max` (of `components` values each) are
  // written when given. Its index.
  int add_accessor(int view, int component_type, int count, const char* type, int components,
                   const float* min = nullptr, const float* max = nullptr);
  // A float accessor over its own new view, with its min and max when `bounds` is set.
  int add_floats(const float* data, int count, const char* type, int components, int target,
                 bool bounds);

  // Appends one JSON object (its text, braces included) to an array; its index there.
  int add_node(std::string_view json) { return add(nodes_, node_count_, json); }
  int add_mesh(std::string_view json) { return add(meshes_, mesh_count_, json); }
  int add_skin(std::string_view json) { return add(skins_, skin_count_, json); }
  int add_material(std::string_view json) { return add(materials_, material_count_, json); }
  void add_scene_root(int node);
  // A sampler (input, output accessors, "LINEAR" or "STEP") and its channel on `node`'s
  // `path` ("translation", "rotation", "scale") of the one animation.
  void add_channel(int node, const char* path, int input, int output, const char* interpolation);

  int node_count() const { return node_count_; }

  // The whole .glb file: header, JSON chunk (generator "Glance", glTF 2.0), BIN chunk. The
  // buffer moves into the content (header and JSON are stored after it, written first), so
  // the binary data is never copied again.
  FileContent finish(std::string_view animation_name);

 private:
  static int add(std::string& array, int& count, std::string_view json);

  std::string bin_;
  std::vector<std::size_t> view_offset_;
  std::string nodes_, meshes_, skins_, materials_, accessors_, views_, samplers_, channels_, roots_;
  int node_count_ = 0, mesh_count_ = 0, skin_count_ = 0, material_count_ = 0;
  int accessor_count_ = 0, view_count_ = 0, sampler_count_ = 0, root_count_ = 0;
};

}  // namespace glance
