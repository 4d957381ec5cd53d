#include "core/output/glb_builder.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace glance {

namespace {

void append_int(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_float(std::string& out, float v) {
  // min/max must equal the stored floats: their shortest float form reads back to them.
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::isfinite(v) ? v : 0.0f);
  out.append(buf, r.ptr);
}

void append_u32(std::string& out, std::uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);  // glTF is little-endian, as every machine Glance builds for
  out.append(b, 4);
}

void pad(std::string& s, char with) {
  while (s.size() % 4 != 0) s.push_back(with);
}

void append_array(std::string& out, const char* key, const std::string& items) {
  if (items.empty()) return;
  out += ",\"";
  out += key;
  out += "\":[";
  out += items;
  out += ']';
}

}  // namespace

void append_json_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::isfinite(v) ? v : 0.0);
  out.append(buf, r.ptr);
}

void append_json_string(std::string& out, std::string_view s) {
  out += '"';
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", ch);
      out += buf;
    } else {
      out += ch;
    }
  }
  out += '"';
}

GlbBuilder::GlbBuilder(std::size_t bin_reserve) { bin_.reserve(bin_reserve); }

int GlbBuilder::add(std::string& array, int& count, std::string_view json) {
  if (count > 0) array += ',';
  array += json;
  return count++;
}

int GlbBuilder::reserve_view(std::size_t bytes, int target) {
  const std::size_t offset = bin_.size();
  bin_.resize(offset + bytes, '\0');
  pad(bin_, '\0');
  std::string v = "{\"buffer\":0,\"byteOffset\":";
  append_int(v, static_cast<long long>(offset));
  v += ",\"byteLength\":";
  append_int(v, static_cast<long long>(bytes));
  if (target != kNoTarget) {
    v += ",\"target\":";
    append_int(v, target);
  }
  v += '}';
  add(views_, view_count_, v);
  view_offset_.push_back(offset);
  return view_count_ - 1;
}

int GlbBuilder::add_view(const void* data, std::size_t bytes, int target) {
  const int view = reserve_view(bytes, target);
  if (bytes > 0) std::memcpy(view_data(view), data, bytes);
  return view;
}

int GlbBuilder::add_accessor(int view, int component_type, int count, const char* type,
                             int components, const float* min, const float* max) {
  std::string a = "{\"bufferView\":";
  append_int(a, view);
  a += ",\"componentType\":";
  append_int(a, component_type);
  a += ",\"count\":";
  append_int(a, count);
  a += ",\"type\":\"";
  a += type;
  a += '"';
  for (const auto& [key, values] : {std::pair{"min", min}, std::pair{"max", max}}) {
    if (!values) continue;
    a += ",\"";
    a += key;
    a += "\":[";
    for (int i = 0; i < components; ++i) {
      if (i) a += ',';
      append_float(a, values[i]);
    }
    a += ']';
  }
  a += '}';
  add(accessors_, accessor_count_, a);
  return accessor_count_ - 1;
}

int GlbBuilder::add_floats(const float* data, int count, const char* type, int components,
                           int target, bool bounds) {
  const int view =
      add_view(data, static_cast<std::size_t>(count) * components * sizeof(float), target);
  if (!bounds || count == 0) return add_accessor(view, kFloat, count, type, components);
  float lo[16], hi[16];
  for (int i = 0; i < components; ++i) lo[i] = hi[i] = data[i];
  for (int e = 1; e < count; ++e)
    for (int i = 0; i < components; ++i) {
      const float x = data[static_cast<std::size_t>(e) * components + i];
      lo[i] = x < lo[i] ? x : lo[i];
      hi[i] = x > hi[i] ? x : hi[i];
    }
  return add_accessor(view, kFloat, count, type, components, lo, hi);
}

void GlbBuilder::add_scene_root(int node) {
  if (root_count_++ > 0) roots_ += ',';
  append_int(roots_, node);
}

void GlbBuilder::add_channel(int node, const char* path, int input, int output,
                             const char* interpolation) {
  std::string s = "{\"input\":";
  append_int(s, input);
  s += ",\"output\":";
  append_int(s, output);
  s += ",\"interpolation\":\"";
  s += interpolation;
  s += "\"}";
  add(samplers_, sampler_count_, s);
  std::string c = "{\"sampler\":";
  append_int(c, sampler_count_ - 1);
  c += ",\"target\":{\"node\":";
  append_int(c, node);
  c += ",\"path\":\"";
  c += path;
  c += "\"}}";
  int channel = sampler_count_ - 1;  // one channel per sampler
  add(channels_, channel, c);
}

FileContent GlbBuilder::finish(std::string_view animation_name) {
  // Fixed key order (asset, scene, scenes, nodes, ...), so the file is easy to read back.
  std::string json = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"Glance\"}";
  json += ",\"scene\":0,\"scenes\":[{\"nodes\":[";
  json += roots_;
  json += "]}]";
  append_array(json, "nodes", nodes_);
  append_array(json, "meshes", meshes_);
  append_array(json, "skins", skins_);
  append_array(json, "materials", materials_);
  append_array(json, "accessors", accessors_);
  append_array(json, "bufferViews", views_);
  if (!bin_.empty()) {
    json += ",\"buffers\":[{\"byteLength\":";
    append_int(json, static_cast<long long>(bin_.size()));
    json += "}]";
  }
  if (!channels_.empty()) {
    json += ",\"animations\":[{\"name\":";
    append_json_string(json, animation_name);
    json += ",\"samplers\":[";
    json += samplers_;
    json += "],\"channels\":[";
    json += channels_;
    json += "]}]";
  }
  json += '}';
  pad(json, ' ');

  // The buffer stays where it is; header, JSON chunk and the BIN chunk's header follow it.
  const std::size_t bin_size = bin_.size();
  const std::size_t total = 12 + 8 + json.size() + (bin_.empty() ? 0 : 8 + bin_size);
  FileContent content;
  content.storage = std::make_unique<std::string>(std::move(bin_));
  std::string& glb = *content.storage;
  glb.reserve(bin_size + 12 + 8 + json.size() + 8);
  append_u32(glb, 0x46546C67u);  // "glTF"
  append_u32(glb, 2u);
  append_u32(glb, static_cast<std::uint32_t>(total));
  append_u32(glb, static_cast<std::uint32_t>(json.size()));
  append_u32(glb, 0x4E4F534Au);  // "JSON"
  glb += json;
  if (bin_size > 0) {
    append_u32(glb, static_cast<std::uint32_t>(bin_size));
    append_u32(glb, 0x004E4942u);  // "BIN\0"
  }
  const std::string_view all(glb);
  content.pieces = {all.substr(bin_size), all.substr(0, bin_size)};
  bin_.clear();
  return content;
}

}  // namespace glance
