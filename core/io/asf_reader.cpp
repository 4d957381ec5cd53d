#include "core/io/asf_reader.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/io/file_io.h"
#include "core/io/number_parse.h"
#include "core/io/text_lines.h"

namespace glance {

namespace {

std::string quoted(std::string_view t) {
  std::string s = "'";
  s += clip_token(t);
  if (t.size() > 40) s += "...";
  s += "'";
  return s;
}

[[noreturn]] void fail(int line, std::string message) {
  throw ParseFailure{line, std::move(message)};
}

double number(std::string_view tok, int line, const char* what) {
  double v;
  if (tok.empty()) fail(line, std::string("missing ") + what + " (expected a number)");
  if (!parse_double(tok, v))
    fail(line, std::string("bad ") + what + " " + quoted(tok) + " (expected a finite number)");
  return v;
}

glm::dvec3 vec3(std::string_view& rest, int line, const char* what) {
  glm::dvec3 v;
  for (int i = 0; i < 3; ++i) v[i] = number(next_token(rest), line, what);
  return v;
}

void expect_end(std::string_view rest, int line, const char* after) {
  std::string_view extra = next_token(rest);
  if (!extra.empty()) fail(line, "unexpected " + quoted(extra) + " after " + after);
}

EulerOrder parse_order(std::string_view tok, int line) {
  EulerOrder o;
  if (tok.size() != 3)
    fail(line, "bad axis order " + quoted(tok) + " (expected XYZ, XZY, YXZ, YZX, ZXY or ZYX)");
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    char c = static_cast<char>(tok[i] | 0x20);
    int a = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
    if (a < 0 || seen[a])
      fail(line, "bad axis order " + quoted(tok) + " (expected XYZ, XZY, YXZ, YZX, ZXY or ZYX)");
    seen[a] = true;
    o.axis[i] = a;
  }
  return o;
}

Dof dof(std::string_view tok, int line) {
  auto d = parse_dof(tok);
  if (!d) fail(line, "unknown dof " + quoted(tok) + " (expected rx ry rz tx ty tz l)");
  return *d;
}

// A limit bound: a number, or inf / -inf.
double bound(std::string_view tok, int line) {
  if (tok == "inf" || tok == "+inf" || tok == "INF" || tok == "Inf")
    return std::numeric_limits<double>::infinity();
  if (tok == "-inf" || tok == "-INF" || tok == "-Inf")
    return -std::numeric_limits<double>::infinity();
  double v;
  if (!parse_double(tok, v))
    fail(line, "bad limit " + quoted(tok) + " (expected a number, inf or -inf)");
  return v;
}

enum class Section { none, units, documentation, root, bonedata, hierarchy, skip };

class AsfParser {
 public:
  AsfParser(std::string_view text, const std::string& file) : text_(text), reader_(text) {
    desc_.file = file;
  }

  SkeletonDesc run() {
    if (int ln = binary_data_line(text_); ln > 0) fail(ln, "binary data (expected ASF text)");
    std::string_view raw;
    bool any = false;
    while (reader_.next(raw)) {
      int ln = reader_.line_number();
      current_raw_ = raw;
      std::string_view line = strip_comment(raw);
      if (line.find('\0') != std::string_view::npos) fail(ln, "binary data (expected ASF text)");
      if (is_blank(line)) continue;
      std::string_view rest = line;
      std::string_view first = next_token(rest);
      if (first[0] == ':') {
        any = true;
        keyword(first, rest, ln);
        continue;
      }
      if (!any)
        fail(ln, "unexpected " + quoted(first) +
                     " (expected an ASF keyword such as :version or :bonedata)");
      body(first, rest, ln);
    }
    int last = reader_.line_number();
    if (!any) fail(last, "empty file (expected an ASF skeleton)");
    if (in_bone_) fail(last, "file ends inside bone '" + bone_.name + "' (expected 'end')");
    if (section_ == Section::hierarchy && hierarchy_open_)
      fail(last, "file ends inside :hierarchy (expected 'end')");
    if (!seen_root_) fail(last, "no :root section");
    if (!seen_bonedata_) fail(last, "no :bonedata section");
    if (!seen_hierarchy_) fail(last, "no :hierarchy section");
    return std::move(desc_);
  }

 private:
  void keyword(std::string_view kw, std::string_view rest, int ln) {
    if (in_bone_)
      fail(ln, "unexpected " + quoted(kw) + " inside bone '" + bone_.name + "' (expected 'end')");
    if (kw == ":version") {
      desc_.version = std::string(next_token(rest));
      section_ = Section::none;
    } else if (kw == ":name") {
      desc_.name = std::string(next_token(rest));
      section_ = Section::none;
    } else if (kw == ":units") {
      section_ = Section::units;
      // Some files put the pairs on the keyword's own line.
      while (true) {
        std::string_view k = next_token(rest);
        if (k.empty()) break;
        unit(k, next_token(rest), ln);
      }
    } else if (kw == ":documentation") {
      section_ = Section::documentation;
      std::string_view r = rest;
      while (!r.empty() && is_space(r.front())) r.remove_prefix(1);
      if (!r.empty()) desc_.documentation.append(r).append("\n");
    } else if (kw == ":root") {
      section_ = Section::root;
      seen_root_ = true;
    } else if (kw == ":bonedata") {
      section_ = Section::bonedata;
      seen_bonedata_ = true;
    } else if (kw == ":hierarchy") {
      section_ = Section::hierarchy;
      seen_hierarchy_ = true;
    } else if (kw == ":skin") {
      section_ = Section::skip;
    } else {
      fail(ln, "unknown keyword " + quoted(kw) +
                   " (expected :version :name :units :documentation :root :bonedata :hierarchy)");
    }
  }

  void unit(std::string_view key, std::string_view value, int ln) {
    if (value.empty()) fail(ln, "unit " + quoted(key) + " has no value");
    double v;
    bool numeric = parse_double(value, v);
    if (key == "mass") {
      if (numeric)
        desc_.units.mass = v;
      else
        desc_.units.mass_word = std::string(value);
    } else if (key == "length") {
      if (numeric) {
        if (v <= 0) fail(ln, "length unit must be positive");
        desc_.units.length = v;
      } else {
        desc_.units.length_word = std::string(value);
      }
    } else if (key == "angle") {
      if (value == "deg" || value == "degree" || value == "degrees")
        desc_.units.angle = AngleUnit::degrees;
      else if (value == "rad" || value == "radian" || value == "radians")
        desc_.units.angle = AngleUnit::radians;
      else
        fail(ln, "bad angle unit " + quoted(value) + " (expected deg or rad)");
    } else {
      fail(ln, "unknown unit " + quoted(key) + " (expected mass, length or angle)");
    }
  }

  void body(std::string_view first, std::string_view rest, int ln) {
    switch (section_) {
      case Section::units:
        unit(first, next_token(rest), ln);
        expect_end(rest, ln, "unit value");
        return;
      case Section::documentation: {
        std::string_view r = reader_line();
        desc_.documentation.append(r).append("\n");
        return;
      }
      case Section::root:
        root_line(first, rest, ln);
        return;
      case Section::bonedata:
        bone_line(first, rest, ln);
        return;
      case Section::hierarchy:
        hierarchy_line(first, rest, ln);
        return;
      case Section::skip:
        return;
      case Section::none:
        fail(ln, "unexpected " + quoted(first) + " (expected an ASF keyword)");
    }
  }

  std::string_view reader_line() {
    std::string_view l = strip_comment(current_raw_);
    while (!l.empty() && is_space(l.front())) l.remove_prefix(1);
    while (!l.empty() && is_space(l.back())) l.remove_suffix(1);
    return l;
  }

  void root_line(std::string_view key, std::string_view rest, int ln) {
    RootDesc& r = desc_.root;
    if (key == "order") {
      r.order.clear();
      for (std::string_view t = next_token(rest); !t.empty(); t = next_token(rest))
        r.order.push_back(dof(t, ln));
      if (r.order.size() > 6) fail(ln, "root order lists more than 6 dofs");
    } else if (key == "axis") {
      r.axis_order = parse_order(next_token(rest), ln);
      expect_end(rest, ln, "root axis");
    } else if (key == "position") {
      r.position = vec3(rest, ln, "root position");
      expect_end(rest, ln, "root position");
    } else if (key == "orientation") {
      r.orientation = vec3(rest, ln, "root orientation");
      expect_end(rest, ln, "root orientation");
    } else {
      fail(ln, "unknown root field " + quoted(key) +
                   " (expected order, axis, position or orientation)");
    }
  }

  void bone_line(std::string_view key, std::string_view rest, int ln) {
    if (!in_bone_) {
      if (key != "begin") fail(ln, "unexpected " + quoted(key) + " in :bonedata (expected begin)");
      in_bone_ = true;
      bone_ = BoneDesc{};
      bone_.line = ln;
      pending_limits_ = 0;
      return;
    }
    if (pending_limits_ > 0 && (key.front() == '(' || !limit_text_.empty())) {
      limit_tokens(key, rest, ln);
      return;
    }
    if (pending_limits_ > 0)
      fail(ln, "bone '" + bone_.name + "': expected " + std::to_string(pending_limits_) +
                   " more limit(s) '(lo hi)'");
    if (key == "end") {
      finish_bone(ln);
    } else if (key == "id") {
      const std::string_view tok = next_token(rest);
      const double v = number(tok, ln, "bone id");
      // Within int, with room for the ids the eye-bone export adds after the largest.
      if (!(std::abs(v) <= 1e9)) fail(ln, "bone id " + quoted(tok) + " out of range [-1e9, 1e9]");
      bone_.id = static_cast<int>(v);
    } else if (key == "name") {
      std::string_view n = next_token(rest);
      if (n.empty()) fail(ln, "bone name missing");
      bone_.name = std::string(n);
      expect_end(rest, ln, "bone name");
    } else if (key == "direction") {
      bone_.direction = vec3(rest, ln, "direction");
      expect_end(rest, ln, "direction");
      saw_direction_ = true;
    } else if (key == "length") {
      bone_.length = number(next_token(rest), ln, "length");
      if (bone_.length < 0) fail(ln, "negative bone length");
      expect_end(rest, ln, "length");
    } else if (key == "axis") {
      bone_.axis = vec3(rest, ln, "axis angle");
      std::string_view o = next_token(rest);
      if (o.empty()) fail(ln, "axis needs an order after its three angles (e.g. XYZ)");
      bone_.axis_order = parse_order(o, ln);
      expect_end(rest, ln, "axis order");
    } else if (key == "dof") {
      bone_.dofs.clear();
      for (std::string_view t = next_token(rest); !t.empty(); t = next_token(rest)) {
        Dof d = dof(t, ln);
        for (Dof e : bone_.dofs)
          if (e == d) fail(ln, "dof " + quoted(t) + " listed twice");
        bone_.dofs.push_back(d);
      }
      if (bone_.dofs.empty()) fail(ln, "dof line lists no dof (expected rx ry rz tx ty tz l)");
    } else if (key == "limits") {
      if (bone_.dofs.empty()) fail(ln, "limits before dof");
      bone_.limits.clear();
      limit_text_.clear();
      pending_limits_ = static_cast<int>(bone_.dofs.size());
      limit_tokens(next_token(rest), rest, ln);
    } else if (key == "bodymass" || key == "cofmass") {
      number(next_token(rest), ln, key == "bodymass" ? "bodymass" : "cofmass");
    } else {
      fail(ln, "unknown bone field " + quoted(key) +
                   " (expected id name direction length axis dof limits end)");
    }
  }

  // Reads "(lo hi)" pairs, however they are spaced and wherever lines break them.
  void limit_tokens(std::string_view tok, std::string_view rest, int ln) {
    if (!limit_text_.empty()) limit_text_.push_back(' ');
    limit_text_.append(tok);
    for (std::string_view t = next_token(rest); !t.empty(); t = next_token(rest))
      limit_text_.append(" ").append(t);
    std::string_view s = limit_text_;
    while (true) {
      while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
      if (s.empty()) break;
      if (pending_limits_ == 0) fail(ln, "more limits than dofs");
      if (s.front() != '(') fail(ln, "bad limits " + quoted(s) + " (expected '(lo hi)')");
      std::size_t close = s.find(')');
      if (close == std::string_view::npos) break;  // continues on the next line
      std::string_view inner = s.substr(1, close - 1);
      std::string_view lo = next_token(inner), hi = next_token(inner);
      if (hi.empty() || !next_token(inner).empty()) fail(ln, "bad limit (expected '(lo hi)')");
      DofLimit lim{bound(lo, ln), bound(hi, ln)};
      if (lim.lo > lim.hi) fail(ln, "limit low bound above high bound");
      bone_.limits.push_back(lim);
      --pending_limits_;
      s.remove_prefix(close + 1);
    }
    limit_text_ = std::string(s);
    if (limit_text_.size() > 200) fail(ln, "limit without ')' (expected '(lo hi)')");
  }

  void finish_bone(int ln) {
    if (!limit_text_.empty()) fail(ln, "limit without ')' (expected '(lo hi)')");
    if (bone_.name.empty()) fail(ln, "bone without a name");
    if (!saw_direction_) fail(ln, "bone '" + bone_.name + "' has no direction");
    double n = glm::length(bone_.direction);
    if (n > 0)
      bone_.direction /= n;
    else if (bone_.length > 0)
      fail(ln, "bone '" + bone_.name + "' has a zero direction");
    for (const BoneDesc& b : desc_.bones)
      if (b.name == bone_.name) fail(bone_.line, "duplicate bone name '" + bone_.name + "'");
    if (bone_.name == "root") fail(bone_.line, "a bone may not be called 'root'");
    desc_.bones.push_back(std::move(bone_));
    in_bone_ = false;
    saw_direction_ = false;
  }

  void hierarchy_line(std::string_view first, std::string_view rest, int ln) {
    if (!hierarchy_open_) {
      if (first != "begin") fail(ln, "expected begin after :hierarchy");
      hierarchy_open_ = true;
      return;
    }
    if (first == "end") {
      hierarchy_open_ = false;
      section_ = Section::none;
      return;
    }
    std::string_view child = next_token(rest);
    if (child.empty()) fail(ln, "hierarchy line names a parent without children");
    for (; !child.empty(); child = next_token(rest))
      desc_.hierarchy.push_back({std::string(first), std::string(child), ln});
  }

  std::string_view text_;
  LineReader reader_;
  std::string_view current_raw_;
  SkeletonDesc desc_;
  Section section_ = Section::none;
  BoneDesc bone_;
  bool in_bone_ = false, saw_direction_ = false, hierarchy_open_ = false;
  bool seen_root_ = false, seen_bonedata_ = false, seen_hierarchy_ = false;
  int pending_limits_ = 0;
  std::string limit_text_;  // a limit pair cut by a line break
};

}  // namespace

Expected<SkeletonDesc> parse_asf(std::string_view text, const std::string& file) {
  return parse_reporting(file, [&] { return AsfParser(text, file).run(); });
}

Expected<Skeleton> load_asf(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  auto desc = parse_asf(*text, path);
  if (!desc) return desc.error();
  return build_skeleton(*desc);
}

}  // namespace glance
