#include "core/io/scene_reader.h"

#include <filesystem>
#include <map>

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

}  // namespace

Expected<SceneDesc> parse_scene(std::string_view text, const std::string& file) {
  SceneDesc desc;
  desc.file = file;
  std::map<std::string, int, std::less<>> defined_on;  // name -> line
  LineReader lines(text);
  auto parsed = parse_reporting(file, [&] {
    if (int ln = binary_data_line(text); ln > 0)
      throw ParseFailure{ln, "binary data (expected scene text)"};
    for (std::string_view line; lines.next(line);)
      parse_line(line, lines.line_number(), file, desc, defined_on);
  });
  if (!parsed) return parsed.error();
  if (desc.characters.empty())
    return Error{file, 0,
                 "no character lines (expected 'character <name> <asf> <amc> <x> <y> "
                 "<z> <heading_deg>')"};
  return desc;
}

}  // namespace glance
