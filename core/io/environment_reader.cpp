#include "core/io/environment_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/io/file_io.h"
#include "core/io/number_parse.h"
#include "core/io/text_lines.h"

namespace glance {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The most words a line can have (an attach line with its range).
constexpr int kMaxWords = 9;

// Splits one line (comment already cut off) into at most kMaxWords words; returns the word count.
int split_words(std::string_view line, std::string_view (&words)[kMaxWords]) {
  int n = 0;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size()) break;
    size_t j = i;
    while (j < line.size() && !is_space(line[j])) ++j;
    if (n < kMaxWords) words[n] = line.substr(i, j - i);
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

// parse_number() of a key line's word: its plain decimal read in place (the usual case), else
// the general way with its message.
double key_number(std::string_view w, const char* what, int line) {
  const char* p = w.data();
  const char* const end = p + w.size();
  double v;
  if (parse_plain_double(p, end, v) && p == end) return v;
  return parse_number(w, what, line);
}

double parse_size(std::string_view w, int line) {
  const double v = key_number(w, "size", line);
  if (v < 0.0) throw ParseFailure{line, "size must be >= 0, got '" + std::string(w) + "'"};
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

// A name or bone as written; refused when it holds a control byte (binary_data_line() samples
// only the first 4 KiB, and writing the environment back may move a later name into them).
std::string_view plain_word(std::string_view w, const char* what, int line) {
  for (const char c : w)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      throw ParseFailure{line,
                         std::string(what) + " '" + std::string(w) + "' holds a control byte"};
  return w;
}

void check_range(int first, int last, int line) {
  if (first > last)
    throw ParseFailure{line, "first frame " + std::to_string(first) + " is after last frame " +
                                 std::to_string(last)};
}

// `look|ignore <first> <last> <name> [<who>]` or `priority <name> <factor>`; w[0] is the
// keyword.
GazeDirective parse_directive(const std::string_view (&w)[kMaxWords], int n, int line) {
  GazeDirective d;
  d.line = line;
  if (w[0] == "priority") {
    if (n != 3)
      throw ParseFailure{line,
                         "expected 3 fields 'priority <name> <factor>', got " + std::to_string(n)};
    d.kind = DirectiveKind::priority;
    d.name = std::string(plain_word(w[1], "name", line));
    d.factor = parse_number(w[2], "factor", line);
    if (d.factor < 0.0)
      throw ParseFailure{line, "factor must be >= 0, got '" + std::string(w[2]) + "'"};
    return d;
  }
  d.kind = w[0] == "look" ? DirectiveKind::look : DirectiveKind::ignore;
  if (n != 4 && n != 5)
    throw ParseFailure{line, "expected 4 or 5 fields '" + std::string(w[0]) +
                                 " <first> <last> <name> [<character>]', got " + std::to_string(n)};
  d.first = parse_frame(w[1], line);
  d.last = parse_frame(w[2], line);
  check_range(d.first, d.last, line);
  d.name = std::string(plain_word(w[3], "name", line));
  if (n == 5) d.who = std::string(plain_word(w[4], "character", line));
  return d;
}

// `attach <name> <bone> <dx> <dy> <dz> <size> [<first> <last>]`, its word count already known
// to be 7 or 9.
EnvironmentAttachment parse_attachment(const std::string_view (&w)[kMaxWords], int n, int line) {
  EnvironmentAttachment a;
  a.bone = std::string(plain_word(w[2], "bone", line));
  a.offset = {parse_number(w[3], "dx", line), parse_number(w[4], "dy", line),
              parse_number(w[5], "dz", line)};
  a.radius = parse_size(w[6], line);
  if (n == 9) {
    a.ranged = true;
    a.first = parse_frame(w[7], line);
    a.last = parse_frame(w[8], line);
    check_range(a.first, a.last, line);
  }
  return a;
}

// The leading comment block: '#' lines and the blank lines between them, before any data line.
class HeaderBlock {
 public:
  // Takes `line` (without its line ending) while the block lasts; false once a data line ends it.
  bool take(std::string_view line) {
    if (done_) return false;
    // Kept without the CRs that end it: written back with '\n', a kept one would read as
    // part of the line ending and be lost.
    while (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t\r\v\f") == std::string_view::npos) {
      if (!header_.empty()) blanks_.append(line).push_back('\n');
      return true;
    }
    if (line[line.find_first_not_of(" \t\r\v\f")] != '#') {
      done_ = true;
      return false;
    }
    header_ += blanks_;
    blanks_.clear();
    // A control byte in a comment is kept as '?': written back, the file could otherwise read
    // as binary data (binary_data_line) once the writer has made it shorter.
    for (char c : line) {
      const unsigned char u = static_cast<unsigned char>(c);
      const bool control =
          (u < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f') || u == 0x7f;
      header_.push_back(control ? '?' : c);
    }
    header_.push_back('\n');
    return true;
  }
  std::string& text() { return header_; }
  bool done() const { return done_; }

 private:
  std::string header_, blanks_;
  bool done_ = false;
};

}  // namespace

Expected<Environment> parse_environment(std::string_view text, const std::string& file) {
  Environment env;
  env.file = file;
  std::unordered_map<std::string, int> index;  // name -> object
  std::vector<std::vector<KeyLine>> lines_of;  // per object, with source lines for messages
  std::vector<int> attach_line;                // per object: its attach line, 0 when keyed
  HeaderBlock header;
  auto parsed = parse_reporting(file, [&] {
    if (int ln = binary_data_line(text); ln > 0)
      throw ParseFailure{ln, "binary data (expected environment text)"};
    int line_no = 0;
    int last_object = -1;
    size_t pos = 0;
    // The object called `name`, added (first named on `line_no`) when new.
    auto object_named = [&](std::string_view name) {
      plain_word(name, "object name", line_no);
      auto [it, added] = index.emplace(std::string(name), static_cast<int>(env.objects.size()));
      if (added) {
        EnvironmentObject o;
        o.name = it->first;
        o.line = line_no;
        env.objects.push_back(std::move(o));
        lines_of.emplace_back();
        attach_line.push_back(0);
      }
      return it->second;
    };
    // The usual key line, `<frame> <name> <x> <y> <z> <size>` of the object after the last
    // one's (lines usually cycle through the same objects), single spaces or tabs between
    // plain numbers and nothing after them, read straight from the text; false, with nothing
    // taken, for any other line, which the general way below reads with its messages.
    auto usual_key_line = [&]() -> bool {
      const char* const limit = text.data() + text.size();
      const char* q = text.data() + pos;
      int frame = 0;
      const char* const digits = q;
      while (q != limit && static_cast<unsigned>(*q - '0') < 10u && q - digits < 9)
        frame = frame * 10 + (*q++ - '0');
      if (q == digits || q == limit || *q != ' ' || frame > 100000000) return false;
      const int object =
          last_object + 1 < static_cast<int>(env.objects.size()) ? last_object + 1 : 0;
      const std::string& name = env.objects[static_cast<size_t>(object)].name;
      ++q;
      if (static_cast<size_t>(limit - q) <= name.size() ||
          std::memcmp(q, name.data(), name.size()) != 0 || q[name.size()] != ' ')
        return false;
      q += name.size();
      double v[4];
      for (double& value : v) {
        if (q == limit || (*q != ' ' && *q != '\t')) return false;
        ++q;
        while (q != limit && (*q == ' ' || *q == '\t')) ++q;
        if (q == limit || !parse_plain_double_in_text(q, limit, value)) return false;
      }
      while (q != limit && (*q == ' ' || *q == '\t' || *q == '\r')) ++q;
      if (q == limit || *q != '\n' || v[3] < 0.0 || attach_line[static_cast<size_t>(object)] > 0)
        return false;
      KeyLine k;
      k.line = ++line_no;
      k.key.frame = frame;
      k.key.position = {v[0], v[1], v[2]};
      k.key.radius = v[3];
      last_object = object;
      lines_of[static_cast<size_t>(object)].push_back(k);
      pos = static_cast<size_t>(q - text.data()) + 1;
      return true;
    };
    while (pos < text.size()) {
      if (header.done() && !env.objects.empty() && usual_key_line()) continue;
      size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(pos, end - pos);
      pos = end + 1;
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (header.take(line)) continue;
      if (size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      std::string_view w[kMaxWords];
      const int n = split_words(line, w);
      if (n == 0) continue;
      if (w[0] == "look" || w[0] == "ignore" || w[0] == "priority") {
        env.directives.push_back(parse_directive(w, n, line_no));
        continue;
      }
      if (w[0] == "attach") {
        if (n != 7 && n != 9)
          throw ParseFailure{line_no,
                             "expected 7 fields 'attach <name> <bone> <dx> <dy> <dz> <size>' or 9 "
                             "fields 'attach <name> <bone> <dx> <dy> <dz> <size> <first> "
                             "<last>', got " +
                                 std::to_string(n)};
        EnvironmentAttachment a = parse_attachment(w, n, line_no);
        const int object = object_named(w[1]);
        EnvironmentObject& o = env.objects[object];
        if (attach_line[object] > 0)
          throw ParseFailure{line_no, "object '" + o.name + "' attached twice (also on line " +
                                          std::to_string(attach_line[object]) + ")"};
        if (!lines_of[object].empty())
          throw ParseFailure{line_no, "object '" + o.name + "' is keyed (line " +
                                          std::to_string(lines_of[object].front().line) +
                                          "), so it cannot also be attached"};
        o.attachment = std::move(a);
        attach_line[object] = line_no;
        continue;
      }
      if (n != 6)
        throw ParseFailure{line_no, "expected 6 fields '<frame> <name> <x> <y> <z> <size>', got " +
                                        std::to_string(n)};
      KeyLine k;
      k.line = line_no;
      k.key.frame = parse_frame(w[0], line_no);
      k.key.position = {key_number(w[2], "x", line_no), key_number(w[3], "y", line_no),
                        key_number(w[4], "z", line_no)};
      k.key.radius = parse_size(w[5], line_no);
      // Lines usually cycle through the same few objects: try the one after the last first.
      int object = -1;
      if (!env.objects.empty()) {
        int guess = last_object + 1 < static_cast<int>(env.objects.size()) ? last_object + 1 : 0;
        if (env.objects[guess].name == w[1]) object = guess;
      }
      if (object < 0) object = object_named(w[1]);
      if (attach_line[object] > 0)
        throw ParseFailure{line_no, "object '" + env.objects[object].name + "' is attached (line " +
                                        std::to_string(attach_line[object]) +
                                        "), so it cannot also have keys"};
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
  env.header = std::move(header.text());
  return env;
}

Expected<Environment> load_environment(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  return parse_environment(*text, path);
}

}  // namespace glance
