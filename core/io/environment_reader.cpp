#include "core/io/environment_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <unordered_map>

#include "core/io/file_io.h"
#include "core/io/number_parse.h"

namespace glance {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits one line (comment already cut off) into at most 8 words; returns the word count.
int split_words(std::string_view line, std::string_view (&words)[8]) {
  int n = 0;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size()) break;
    size_t j = i;
    while (j < line.size() && !is_space(line[j])) ++j;
    if (n < 8) words[n] = line.substr(i, j - i);
    ++n;
    i = j;
  }
  return n;
}

double parse_number(std::string_view w, const char* what, int line) {
  if (!w.empty() && w.front() == '+') w.remove_prefix(1);
  double v = 0.0;
  if (!parse_double(w, v))  // exact and fast; rejects nan, inf and junk
    throw ParseFailure{line, std::string("expected a finite number for ") + what + ", got '" +
                                 std::string(w) + "'"};
  return v;
}

int parse_frame(std::string_view w, int line) {
  const char* b = w.data();
  const char* e = b + w.size();
  if (b != e && *b == '+') ++b;
  long v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e)
    throw ParseFailure{line, "expected an integer frame number, got '" + std::string(w) + "'"};
  if (v < 0 || v > 100000000)
    throw ParseFailure{line, "frame number " + std::string(w) + " out of range [0, 1e8]"};
  return static_cast<int>(v);
}

struct KeyLine {
  EnvironmentKey key;
  int line = 0;
};

}  // namespace

Expected<Environment> parse_environment(std::string_view text, const std::string& file) {
  Environment env;
  env.file = file;
  std::unordered_map<std::string, int> index;  // name -> object
  std::vector<std::vector<KeyLine>> lines_of;  // per object, with source lines for messages
  auto parsed = parse_reporting(file, [&] {
    int line_no = 0;
    int last_object = -1;
    size_t pos = 0;
    while (pos < text.size()) {
      size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(pos, end - pos);
      pos = end + 1;
      ++line_no;
      if (size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      std::string_view w[8];
      const int n = split_words(line, w);
      if (n == 0) continue;
      if (n != 6)
        throw ParseFailure{line_no, "expected 6 fields '<frame> <name> <x> <y> <z> <size>', got " +
                                        std::to_string(n)};
      KeyLine k;
      k.line = line_no;
      k.key.frame = parse_frame(w[0], line_no);
      k.key.position = {parse_number(w[2], "x", line_no), parse_number(w[3], "y", line_no),
                        parse_number(w[4], "z", line_no)};
      k.key.radius = parse_number(w[5], "size", line_no);
      if (k.key.radius < 0.0)
        throw ParseFailure{line_no, "size must be >= 0, got '" + std::string(w[5]) + "'"};
      // Lines usually cycle through the same few objects: try the one after the last first.
      int object = -1;
      if (!env.objects.empty()) {
        int guess = last_object + 1 < static_cast<int>(env.objects.size()) ? last_object + 1 : 0;
        if (env.objects[guess].name == w[1]) object = guess;
      }
      if (object < 0) {
        std::string name(w[1]);
        auto [it, added] = index.emplace(name, static_cast<int>(env.objects.size()));
        if (added) {
          env.objects.push_back({name, {}});
          lines_of.emplace_back();
        }
        object = it->second;
      }
      last_object = object;
      lines_of[object].push_back(k);
    }
    for (size_t o = 0; o < env.objects.size(); ++o) {
      auto& ks = lines_of[o];
      auto by_frame = [](const KeyLine& a, const KeyLine& b) { return a.key.frame < b.key.frame; };
      if (!std::is_sorted(ks.begin(), ks.end(), by_frame))
        std::stable_sort(ks.begin(), ks.end(), by_frame);
      for (size_t i = 1; i < ks.size(); ++i)
        if (ks[i].key.frame == ks[i - 1].key.frame)
          throw ParseFailure{std::max(ks[i].line, ks[i - 1].line),
                             "object '" + env.objects[o].name + "' listed twice for frame " +
                                 std::to_string(ks[i].key.frame) + " (also on line " +
                                 std::to_string(std::min(ks[i].line, ks[i - 1].line)) + ")"};
      env.objects[o].keys.reserve(ks.size());
      for (const KeyLine& k : ks) env.objects[o].keys.push_back(k.key);
    }
  });
  if (!parsed) return parsed.error();
  return env;
}

Expected<Environment> load_environment(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  return parse_environment(*text, path);
}

}  // namespace glance
