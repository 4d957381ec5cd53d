#include "tests/core/output/glb_reader.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace glance::test {

namespace {

class Parser {
 public:
  Parser(std::string_view t, std::string& error) : t_(t), error_(error) {}

  Json value() {
    skip();
    Json j;
    if (at_ >= t_.size()) return fail("unexpected end");
    const char c = t_[at_];
    if (c == '{') {
      j.kind = Json::Kind::object;
      ++at_;
      skip();
      if (peek('}')) return j;
      do {
        skip();
        Json key = value();
        if (key.kind != Json::Kind::string) return fail("object key");
        skip();
        if (!peek(':')) return fail("':'");
        j.members[key.text] = value();
        skip();
      } while (peek(','));
      if (!peek('}')) return fail("'}'");
    } else if (c == '[') {
      j.kind = Json::Kind::array;
      ++at_;
      skip();
      if (peek(']')) return j;
      do j.items.push_back(value());
      while (skip(), peek(','));
      if (!peek(']')) return fail("']'");
    } else if (c == '"') {
      j.kind = Json::Kind::string;
      ++at_;
      while (at_ < t_.size() && t_[at_] != '"') {
        if (t_[at_] == '\\') ++at_;  // the writer escapes only quotes and backslashes here
        j.text += t_[at_++];
      }
      if (!peek('"')) return fail("end of string");
    } else if (t_.substr(at_, 4) == "true" || t_.substr(at_, 5) == "false") {
      j.kind = Json::Kind::boolean;
      j.number = c == 't';
      at_ += c == 't' ? 4 : 5;
    } else if (t_.substr(at_, 4) == "null") {
      at_ += 4;
    } else {
      j.kind = Json::Kind::number;
      const std::string rest(t_.substr(at_, 40));
      char* end = nullptr;
      j.number = std::strtod(rest.c_str(), &end);
      if (end == rest.c_str()) return fail("a value");
      at_ += static_cast<std::size_t>(end - rest.c_str());
    }
    return j;
  }

  bool at_end() {
    skip();
    return at_ == t_.size();
  }

 private:
  void skip() {
    while (at_ < t_.size() &&
           (t_[at_] == ' ' || t_[at_] == '\n' || t_[at_] == '\t' || t_[at_] == '\r'))
      ++at_;
  }
  bool peek(char c) {
    if (at_ < t_.size() && t_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  Json fail(const char* what) {
    if (error_.empty())
      error_ = std::string("JSON: expected ") + what + " at " + std::to_string(at_);
    at_ = t_.size();
    return {};
  }

  std::string_view t_;
  std::string& error_;
  std::size_t at_ = 0;
};

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

int components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT4") return 16;
  return 0;
}

glm::dvec3 vec3_of(const Json& j, glm::dvec3 fallback) {
  if (j.kind != Json::Kind::array) return fallback;
  return {j[0].number, j[1].number, j[2].number};
}

glm::dquat quat_of(const Json& j) {
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  q.w = 1.0;
  q.x = q.y = q.z = 0.0;
  if (j.kind != Json::Kind::array) return q;
  q.x = j[0].number;
  q.y = j[1].number;
  q.z = j[2].number;
  q.w = j[3].number;
  return q;
}

}  // namespace

const Json& Json::operator[](const std::string& key) const {
  static const Json null;
  const auto it = members.find(key);
  return it == members.end() ? null : it->second;
}

Json parse_json(std::string_view text, std::string& error) {
  Parser p(text, error);
  Json j = p.value();
  if (error.empty() && !p.at_end()) error = "JSON: trailing text";
  return error.empty() ? j : Json{};
}

Glb read_glb(const std::string& b) {
  Glb glb;
  if (b.size() < 20 || u32(b, 0) != 0x46546C67u) return glb.error = "not a GLB", glb;
  if (u32(b, 4) != 2) return glb.error = "not version 2", glb;
  if (u32(b, 8) != b.size()) return glb.error = "header length is not the file's", glb;
  const std::size_t json_length = u32(b, 12);
  if (u32(b, 16) != 0x4E4F534Au || 20 + json_length > b.size())
    return glb.error = "no JSON chunk", glb;
  glb.json_chunk_length = json_length;
  glb.json = parse_json(std::string_view(b).substr(20, json_length), glb.error);
  const std::size_t bin_at = 20 + json_length;
  if (bin_at < b.size()) {
    if (bin_at + 8 > b.size() || u32(b, bin_at + 4) != 0x004E4942u)
      return glb.error = "bad BIN chunk", glb;
    const std::size_t bin_length = u32(b, bin_at);
    if (bin_at + 8 + bin_length != b.size()) return glb.error = "BIN chunk length", glb;
    glb.bin = b.substr(bin_at + 8, bin_length);
  }
  return glb;
}

std::vector<float> accessor_floats(const Glb& glb, int accessor) {
  const Json& a = glb.json["accessors"][static_cast<std::size_t>(accessor)];
  const Json& v = glb.json["bufferViews"][static_cast<std::size_t>(a["bufferView"].integer())];
  const int n = components(a["type"].text) * a["count"].integer();
  std::vector<float> out(static_cast<std::size_t>(n));
  const std::size_t at = static_cast<std::size_t>(v["byteOffset"].number + a["byteOffset"].number);
  if (a["componentType"].integer() != 5126 || at + out.size() * 4 > glb.bin.size()) return {};
  std::memcpy(out.data(), glb.bin.data() + at, out.size() * 4);
  return out;
}

GltfPose::GltfPose(const Glb& glb) : glb_(glb) {
  const Json& nodes = glb.json["nodes"];
  parent_.assign(nodes.size(), -1);
  world_.assign(nodes.size(), glm::dmat4(1.0));
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (const Json& c : nodes[i]["children"].items)
      parent_[static_cast<std::size_t>(c.integer())] = static_cast<int>(i);
  for (const Json& anim : glb.json["animations"].items)
    for (const Json& ch : anim["channels"].items) {
      const Json& s = anim["samplers"][static_cast<std::size_t>(ch["sampler"].integer())];
      const std::string path = ch["target"]["path"].text;
      channels_.push_back({ch["target"]["node"].integer(), path,
                           accessor_floats(glb, s["output"].integer()),
                           path == "rotation" ? 4 : 3});
    }
}

void GltfPose::set_key(int key) {
  const Json& nodes = glb_.json["nodes"];
  const std::size_t n = nodes.size();
  std::vector<glm::dvec3> t(n), s(n);
  std::vector<glm::dquat> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = vec3_of(nodes[i]["translation"], glm::dvec3(0.0));
    s[i] = vec3_of(nodes[i]["scale"], glm::dvec3(1.0));
    r[i] = quat_of(nodes[i]["rotation"]);
  }
  for (const Channel& c : channels_) {
    if (key < 0) break;
    const int keys = static_cast<int>(c.values.size()) / c.width;
    const std::size_t at = static_cast<std::size_t>(std::min(key, keys - 1) * c.width);
    const auto node = static_cast<std::size_t>(c.node);
    const float* v = c.values.data() + at;
    if (c.path == "translation") t[node] = {v[0], v[1], v[2]};
    if (c.path == "scale") s[node] = {v[0], v[1], v[2]};
    if (c.path == "rotation") {
      r[node].x = v[0];
      r[node].y = v[1];
      r[node].z = v[2];
      r[node].w = v[3];
    }
  }
  std::vector<char> done(n, 0);
  std::function<void(std::size_t)> eval = [&](std::size_t i) {
    if (done[i]) return;
    glm::dmat4 local = glm::mat4_cast(glm::normalize(r[i]));
    local[0] *= s[i].x;
    local[1] *= s[i].y;
    local[2] *= s[i].z;
    local[3] = glm::dvec4(t[i], 1.0);
    const int p = parent_[i];
    if (p >= 0) eval(static_cast<std::size_t>(p));
    world_[i] = p >= 0 ? world_[static_cast<std::size_t>(p)] * local : local;
    done[i] = 1;
  };
  for (std::size_t i = 0; i < n; ++i) eval(i);
}

int GltfPose::find(std::string_view name) const {
  const Json& nodes = glb_.json["nodes"];
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i]["name"].text == name) return static_cast<int>(i);
  return -1;
}

}  // namespace glance::test
