#include "core/io/asf_writer.h"

#include <charconv>
#include <cmath>
#include <string_view>

namespace glance {

namespace {

void number(std::string& out, double v) {
  if (std::isinf(v)) {
    out.append(v > 0 ? "inf" : "-inf");
    return;
  }
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void vec3(std::string& out, const glm::dvec3& v) {
  for (int i = 0; i < 3; ++i) {
    out.push_back(' ');
    number(out, v[i]);
  }
}

void order(std::string& out, const EulerOrder& o) {
  for (int a : o.axis) out.push_back("XYZ"[a]);
}

void dofs(std::string& out, const std::vector<Dof>& list, bool upper) {
  for (Dof d : list) {
    out.push_back(' ');
    for (char c : dof_name(d)) out.push_back(upper ? static_cast<char>(c - 'a' + 'A') : c);
  }
}

void units(std::string& out, const AsfUnits& u) {
  out.append(":units\n  mass ");
  if (u.mass_word.empty())
    number(out, u.mass);
  else
    out.append(u.mass_word);
  out.append("\n  length ");
  if (u.length_word.empty())
    number(out, u.length);
  else
    out.append(u.length_word);
  out.append(u.angle == AngleUnit::degrees ? "\n  angle deg\n" : "\n  angle rad\n");
}

void documentation(std::string& out, std::string_view doc) {
  out.append(":documentation\n");
  while (!doc.empty()) {
    const std::size_t n = doc.find('\n');
    std::string_view line = doc.substr(0, n);
    out.append("  ").append(line).append("\n");
    doc.remove_prefix(n == std::string_view::npos ? doc.size() : n + 1);
  }
}

void root(std::string& out, const RootDesc& r) {
  out.append(":root\n  order");
  dofs(out, r.order, true);
  out.append("\n  axis ");
  order(out, r.axis_order);
  out.append("\n  position");
  vec3(out, r.position);
  out.append("\n  orientation");
  vec3(out, r.orientation);
  out.append("\n");
}

void bone(std::string& out, const BoneDesc& b) {
  out.append("  begin\n     id ").append(std::to_string(b.id));
  out.append("\n     name ").append(b.name);
  out.append("\n     direction");
  vec3(out, b.direction);
  out.append("\n     length ");
  number(out, b.length);
  out.append("\n     axis");
  vec3(out, b.axis);
  out.push_back(' ');
  order(out, b.axis_order);
  out.append("\n");
  if (!b.dofs.empty()) {
    out.append("    dof");
    dofs(out, b.dofs, false);
    out.append("\n");
  }
  for (std::size_t i = 0; i < b.limits.size(); ++i) {
    out.append(i == 0 ? "    limits (" : "           (");
    number(out, b.limits[i].lo);
    out.push_back(' ');
    number(out, b.limits[i].hi);
    out.append(")\n");
  }
  out.append("  end\n");
}

// Consecutive links of one parent share a line, as the files Glance reads write them.
void hierarchy(std::string& out, const std::vector<HierarchyLink>& links) {
  out.append(":hierarchy\n  begin\n");
  for (std::size_t i = 0; i < links.size(); ++i) {
    const bool same = i > 0 && links[i - 1].parent == links[i].parent;
    if (!same) out.append(i == 0 ? "    " : "\n    ").append(links[i].parent);
    out.append(" ").append(links[i].child);
  }
  out.append(links.empty() ? "  end\n" : "\n  end\n");
}

}  // namespace

std::string format_asf(const SkeletonDesc& d) {
  std::string out;
  out.reserve(256 + 256 * d.bones.size() + d.documentation.size());
  out.append("# written by Glance\n");
  if (!d.version.empty()) out.append(":version ").append(d.version).append("\n");
  if (!d.name.empty()) out.append(":name ").append(d.name).append("\n");
  units(out, d.units);
  if (!d.documentation.empty()) documentation(out, d.documentation);
  root(out, d.root);
  out.append(":bonedata\n");
  for (const BoneDesc& b : d.bones) bone(out, b);
  hierarchy(out, d.hierarchy);
  return out;
}

}  // namespace glance
