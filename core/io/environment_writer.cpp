#include "core/io/environment_writer.h"

#include <algorithm>
#include <charconv>
#include <string_view>
#include <vector>

#include "core/io/number_format.h"

namespace glance {

namespace {

// ' ' and the shortest text that reads back as exactly `v`.
void put_number(std::string& out, double v) {
  char buf[kShortestDoubleChars];
  out.push_back(' ');
  out.append(buf, format_shortest(buf, v));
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

void put_key(std::string& out, const std::string& name, const EnvironmentKey& k) {
  put_int(out, k.frame);
  out.push_back(' ');
  out += name;
  put_number(out, k.position.x);
  put_number(out, k.position.y);
  put_number(out, k.position.z);
  put_number(out, k.radius);
  out.push_back('\n');
}

void put_attach(std::string& out, const std::string& name, const EnvironmentAttachment& a) {
  out += "attach ";
  out += name;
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

void put_directive(std::string& out, const GazeDirective& d) {
  if (d.kind == DirectiveKind::priority) {
    out += "priority ";
    out += d.name;
    put_number(out, d.factor);
    out.push_back('\n');
    return;
  }
  out += d.kind == DirectiveKind::look ? "look " : "ignore ";
  put_int(out, d.first);
  out.push_back(' ');
  put_int(out, d.last);
  out.push_back(' ');
  out += d.name;
  if (!d.who.empty()) {
    out.push_back(' ');
    out += d.who;
  }
  out.push_back('\n');
}

}  // namespace

std::string format_environment(const Environment& env) {
  std::string out;
  put_header(out, env.header);
  // Objects are numbered by their first line when read back: each object's first line (its
  // attach line or its first key) comes first, in document order, so the order survives.
  std::vector<KeyRef> keys;
  for (std::size_t o = 0; o < env.objects.size(); ++o) {
    const EnvironmentObject& obj = env.objects[o];
    if (obj.attached()) {
      put_attach(out, obj.name, *obj.attachment);
      continue;
    }
    if (obj.keys.empty()) continue;
    put_key(out, obj.name, obj.keys.front());
    for (std::size_t k = 1; k < obj.keys.size(); ++k)
      keys.push_back({obj.keys[k].frame, static_cast<int>(o), &obj.keys[k]});
  }
  // The other keys frame by frame; within a frame, objects in document order.
  std::stable_sort(keys.begin(), keys.end(),
                   [](const KeyRef& a, const KeyRef& b) { return a.frame < b.frame; });
  for (const KeyRef& k : keys) put_key(out, env.objects[k.object].name, *k.key);
  // Directives last, in their order: where two disagree the later wins.
  for (const GazeDirective& d : env.directives) put_directive(out, d);
  return out;
}

}  // namespace glance
