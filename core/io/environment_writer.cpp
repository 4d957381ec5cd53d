#include "core/io/environment_writer.h"

#include <algorithm>
#include <charconv>
#include <string_view>
#include <vector>

namespace glance {

namespace {

// ' ' and the shortest text that reads back as exactly `v`.
void put_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.push_back(' ');
  out.append(buf, r.ptr);
}

void put_int(std::string& out, int v) {
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// The header as kept, each line '\n'-terminated; a line that is neither blank nor a comment
// (text set by a caller, not read from a file) becomes one, so that it never reads as data.
void put_header(std::string& out, std::string_view header) {
  while (!header.empty()) {
    const std::size_t nl = header.find('\n');
    const std::string_view line = header.substr(0, nl);
    const std::size_t first = line.find_first_not_of(" \t\r\v\f");
    if (first != std::string_view::npos && line[first] != '#') out += "# ";
    out.append(line).push_back('\n');
    header = nl == std::string_view::npos ? std::string_view() : header.substr(nl + 1);
  }
}

struct KeyRef {
  int frame;
  int object;
  const EnvironmentKey* key;
};

}  // namespace

std::string format_environment(const Environment& env) {
  std::string out;
  put_header(out, env.header);
  std::vector<KeyRef> keys;
  for (std::size_t o = 0; o < env.objects.size(); ++o) {
    const EnvironmentObject& obj = env.objects[o];
    if (!obj.attached()) {
      for (const EnvironmentKey& k : obj.keys) keys.push_back({k.frame, static_cast<int>(o), &k});
      continue;
    }
    const EnvironmentAttachment& a = *obj.attachment;
    out += "attach ";
    out += obj.name;
    out.push_back(' ');
    out += a.bone;
    put_number(out, a.offset.x);
    put_number(out, a.offset.y);
    put_number(out, a.offset.z);
    put_number(out, a.radius);
    if (a.ranged) {
      out.push_back(' ');
      put_int(out, a.first);
      out.push_back(' ');
      put_int(out, a.last);
    }
    out.push_back('\n');
  }
  // Frame by frame; within a frame, objects in document order (each object's keys ascend).
  std::stable_sort(keys.begin(), keys.end(),
                   [](const KeyRef& a, const KeyRef& b) { return a.frame < b.frame; });
  for (const KeyRef& k : keys) {
    put_int(out, k.frame);
    out.push_back(' ');
    out += env.objects[k.object].name;
    put_number(out, k.key->position.x);
    put_number(out, k.key->position.y);
    put_number(out, k.key->position.z);
    put_number(out, k.key->radius);
    out.push_back('\n');
  }
  return out;
}

}  // namespace glance
