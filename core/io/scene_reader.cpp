#include "core/io/scene_reader.h"

#include <filesystem>
#include <map>
#include <utility>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/file_io.h"
#include "core/io/number_parse.h"
#include "core/io/text_lines.h"

namespace glance {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxWords = 9;  // one more than the longest statement, to count extra words

// The words of `line` (comment already cut); returns how many there are (may exceed kMaxWords).
int split_words(std::string_view line, std::string_view (&words)[kMaxWords]) {
  int n = 0;
  for (std::string_view tok = next_token(line); !tok.empty(); tok = next_token(line)) {
    if (n < kMaxWords) words[n] = tok;
    ++n;
  }
  return n;
}

std::string resolve(const std::string& scene_file, std::string_view path) {
  const fs::path p{std::string(path)};
  if (p.is_absolute()) return p.string();
  const fs::path dir = fs::path(scene_file).parent_path();
  return (dir / p).lexically_normal().string();
}

bool plain_name(std::string_view name) {
  if (name.empty() || name[0] == '.') return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
          c == '-' || c == '.'))
      return false;
  return true;
}

double number(std::string_view word, const char* what, const std::string& who, int line) {
  double v = 0.0;
  if (!parse_double(word, v))
    throw ParseFailure{line, "character '" + who + "': expected a finite number for " + what +
                                 ", got '" + std::string(clip_token(word)) + "'"};
  return v;
}

void parse_line(std::string_view line, int line_no, const std::string& file, SceneDesc& desc,
                std::map<std::string, int, std::less<>>& defined_on) {
  std::string_view w[kMaxWords];
  const int n = split_words(strip_comment(line), w);
  if (n == 0) return;
  if (w[0] == "character") {
    if (n != 8)
      throw ParseFailure{line_no,
                         "character: expected 7 fields (<name> <asf> <amc> <x> <y> <z> "
                         "<heading_deg>), got " +
                             std::to_string(n - 1)};
    const std::string name(w[1]);
    if (!plain_name(name))
      throw ParseFailure{line_no, "character name '" + std::string(clip_token(name)) +
                                      "' may hold only letters, digits, '_', '-' and '.', and "
                                      "may not start with '.'"};
    if (auto it = defined_on.find(name); it != defined_on.end())
      throw ParseFailure{line_no, "character '" + name + "' is already defined on line " +
                                      std::to_string(it->second)};
    const glm::dvec3 offset(number(w[4], "x", name, line_no), number(w[5], "y", name, line_no),
                            number(w[6], "z", name, line_no));
    const double heading = number(w[7], "heading_deg", name, line_no);
    defined_on.emplace(name, line_no);
    desc.characters.push_back(
        {name, resolve(file, w[2]), resolve(file, w[3]), make_placement(offset, heading), line_no});
    return;
  }
  if (w[0] == "environment") {
    if (n != 2)
      throw ParseFailure{line_no,
                         "environment: expected 1 field (<path>), got " + std::to_string(n - 1)};
    if (desc.environment_line != 0)
      throw ParseFailure{line_no, "a second environment line (the first is on line " +
                                      std::to_string(desc.environment_line) + ")"};
    desc.environment_path = resolve(file, w[1]);
    desc.environment_line = line_no;
    return;
  }
  throw ParseFailure{line_no, "unknown keyword '" + std::string(clip_token(w[0])) +
                                  "' (expected 'character' or 'environment')"};
}

// "<what> file '<path>' not found" when `path` is not a readable regular file, else "".
std::string missing(const char* what, const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return "";
  return std::string(what) + " file '" + path + "' " +
         (fs::exists(path, ec) ? "is not a regular file" : "not found");
}

}  // namespace

Expected<SceneDesc> parse_scene(std::string_view text, const std::string& file) {
  SceneDesc desc;
  desc.file = file;
  std::map<std::string, int, std::less<>> defined_on;  // name -> line
  LineReader lines(text);
  try {
    for (std::string_view line; lines.next(line);)
      parse_line(line, lines.line_number(), file, desc, defined_on);
  } catch (const ParseFailure& f) {
    return Error{file, f.line, f.message};
  }
  if (desc.characters.empty())
    return Error{file, 0,
                 "no character lines (expected 'character <name> <asf> <amc> <x> <y> "
                 "<z> <heading_deg>')"};
  return desc;
}

Expected<Scene> load_scene(const SceneDesc& desc) {
  Scene scene;
  scene.file = desc.file;
  // Characters often share an ASF and a clip: each file is read once and copied.
  std::map<std::string, int> skeleton_of;  // asf path -> first character with it
  std::map<std::pair<std::string, std::string>, int> motion_of;  // (asf, amc) -> character
  scene.characters.reserve(desc.characters.size());
  for (const SceneCharacterLine& line : desc.characters) {
    auto fail = [&](const std::string& message) {
      return Error{desc.file, line.line, "character '" + line.name + "': " + message};
    };
    SceneCharacter c;
    c.name = line.name;
    c.asf_path = line.asf_path;
    c.amc_path = line.amc_path;
    c.line = line.line;
    c.placement = line.placement;
    if (auto it = skeleton_of.find(line.asf_path); it != skeleton_of.end()) {
      c.skeleton = scene.characters[it->second].skeleton;
    } else {
      if (std::string m = missing("ASF", line.asf_path); !m.empty()) return fail(m);
      auto s = load_asf(line.asf_path);
      if (!s) return fail(s.error().str());
      c.skeleton = std::move(*s);
      skeleton_of.emplace(line.asf_path, static_cast<int>(scene.characters.size()));
    }
    const auto key = std::make_pair(line.asf_path, line.amc_path);
    if (auto it = motion_of.find(key); it != motion_of.end()) {
      c.motion = scene.characters[it->second].motion;
    } else {
      if (std::string m = missing("AMC", line.amc_path); !m.empty()) return fail(m);
      auto m = load_amc(line.amc_path, c.skeleton);
      if (!m) return fail(m.error().str());
      c.motion = std::move(*m);
      motion_of.emplace(key, static_cast<int>(scene.characters.size()));
    }
    scene.characters.push_back(std::move(c));
  }
  if (!desc.environment_path.empty()) {
    auto fail = [&](const std::string& message) {
      return Error{desc.file, desc.environment_line, message};
    };
    if (std::string m = missing("environment", desc.environment_path); !m.empty()) return fail(m);
    auto env = load_environment(desc.environment_path);
    if (!env) return fail("environment: " + env.error().str());
    for (const EnvironmentObject& o : env->objects) {
      const int c = scene.find(o.name);
      if (c >= 0)
        return Error{desc.file, scene.characters[c].line,
                     "character '" + o.name + "' has the name of an object of " +
                         desc.environment_path + " (character targets are named after characters)"};
    }
    scene.environment_path = desc.environment_path;
    scene.environment = std::move(*env);
  }
  return scene;
}

Expected<Scene> load_scene_file(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  auto desc = parse_scene(*text, path);
  if (!desc) return desc.error();
  return load_scene(*desc);
}

}  // namespace glance
