#include "assets/generator/demo_skeleton.h"

#include <algorithm>
#include <sstream>

#include <glm/geometric.hpp>

#include "assets/generator/number_text.h"

namespace glance::demo {
namespace {

// Limits keep the CMU meaning where the axes allow it; with zero axes the signs follow
// the right-hand rule about X (left), Y (up), Z (forward): hip flexion and elbow flexion are
// negative rx, knee flexion positive rx, left abduction positive rz, right negative.
// The head bone is CMU-sized (skull base to the eyes' level, about 9 cm) because eye placement
// is measured in head lengths; the crown lies about a centimetre above its end.
std::vector<DemoBone> make_bones() {
  const std::vector<DemoDofLimit> spine{{-25, 45}, {-30, 30}, {-25, 25}};
  return {
      {"lhipjoint", "root", {1.6, -1.3, 0.3}, 2.08, "", {}},
      {"lfemur",
       "lhipjoint",
       {-0.03, -1.0, 0.0},
       7.8,
       "rx ry rz",
       {{-120, 30}, {-60, 60}, {-25, 50}}},
      {"ltibia", "lfemur", {0.0, -1.0, -0.02}, 7.1, "rx", {{-5, 150}}},
      {"lfoot", "ltibia", {0.12, -0.4, 0.91}, 2.7, "rx rz", {{-35, 50}, {-30, 30}}},
      {"ltoes", "lfoot", {0.0, -0.05, 1.0}, 1.05, "rx", {{-60, 30}}},
      {"rhipjoint", "root", {-1.6, -1.3, 0.3}, 2.08, "", {}},
      {"rfemur",
       "rhipjoint",
       {0.03, -1.0, 0.0},
       7.8,
       "rx ry rz",
       {{-120, 30}, {-60, 60}, {-50, 25}}},
      {"rtibia", "rfemur", {0.0, -1.0, -0.02}, 7.1, "rx", {{-5, 150}}},
      {"rfoot", "rtibia", {-0.12, -0.4, 0.91}, 2.7, "rx rz", {{-35, 50}, {-30, 30}}},
      {"rtoes", "rfoot", {0.0, -0.05, 1.0}, 1.05, "rx", {{-60, 30}}},
      {"lowerback", "root", {0.0, 1.0, 0.03}, 3.0, "rx ry rz", spine},
      {"upperback", "lowerback", {0.0, 1.0, -0.02}, 3.1, "rx ry rz", spine},
      {"thorax", "upperback", {0.0, 1.0, -0.06}, 3.1, "rx ry rz", spine},
      {"lowerneck", "thorax", {0.0, 1.0, 0.15}, 1.2, "rx ry rz", {{-30, 40}, {-30, 30}, {-25, 25}}},
      {"upperneck",
       "lowerneck",
       {0.0, 1.0, 0.08},
       1.1,
       "rx ry rz",
       {{-30, 40}, {-35, 35}, {-25, 25}}},
      {"head", "upperneck", {0.0, 1.0, 0.02}, 1.65, "rx ry rz", {{-30, 40}, {-35, 35}, {-25, 25}}},
      {"lclavicle", "thorax", {1.0, -0.22, -0.06}, 3.3, "ry rz", {{-15, 15}, {-10, 30}}},
      {"lhumerus",
       "lclavicle",
       {0.1, -1.0, 0.0},
       5.3,
       "rx ry rz",
       {{-180, 60}, {-90, 90}, {-20, 170}}},
      {"lradius", "lhumerus", {0.03, -1.0, 0.06}, 4.6, "rx", {{-150, 5}}},
      {"lwrist", "lradius", {0.0, -1.0, 0.0}, 0.8, "ry", {{-90, 90}}},
      {"lhand", "lwrist", {0.0, -1.0, 0.0}, 1.3, "rx rz", {{-80, 80}, {-40, 40}}},
      {"lfingers", "lhand", {0.0, -1.0, 0.0}, 1.3, "rx", {{-90, 10}}},
      {"lthumb", "lwrist", {-0.15, -0.7, 0.7}, 0.9, "rx rz", {{-45, 45}, {-45, 45}}},
      {"rclavicle", "thorax", {-1.0, -0.22, -0.06}, 3.3, "ry rz", {{-15, 15}, {-30, 10}}},
      {"rhumerus",
       "rclavicle",
       {-0.1, -1.0, 0.0},
       5.3,
       "rx ry rz",
       {{-180, 60}, {-90, 90}, {-170, 20}}},
      {"rradius", "rhumerus", {-0.03, -1.0, 0.06}, 4.6, "rx", {{-150, 5}}},
      {"rwrist", "rradius", {0.0, -1.0, 0.0}, 0.8, "ry", {{-90, 90}}},
      {"rhand", "rwrist", {0.0, -1.0, 0.0}, 1.3, "rx rz", {{-80, 80}, {-40, 40}}},
      {"rfingers", "rhand", {0.0, -1.0, 0.0}, 1.3, "rx", {{-90, 10}}},
      {"rthumb", "rwrist", {0.15, -0.7, 0.7}, 0.9, "rx rz", {{-45, 45}, {-45, 45}}},
  };
}

// Neutral-pose end of bone `index` relative to the root.
glm::dvec3 neutral_end(int index) {
  const DemoBone& bone = demo_bones()[index];
  glm::dvec3 start(0.0);
  if (bone.parent != "root") start = neutral_end(demo_bone_index(bone.parent));
  return start + bone.length * glm::normalize(bone.direction);
}

}  // namespace

const std::vector<DemoBone>& demo_bones() {
  static const std::vector<DemoBone> bones = make_bones();
  return bones;
}

int demo_bone_index(std::string_view name) {
  const auto& bones = demo_bones();
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return static_cast<int>(i);
  return -1;
}

int demo_bone_dof_count(int index) {
  const std::string_view dofs = demo_bones()[index].dofs;
  if (dofs.empty()) return 0;
  return static_cast<int>(std::count(dofs.begin(), dofs.end(), ' ')) + 1;
}

double demo_standing_height() {
  // The lowest joint is the ball of the foot; the sole lies a little below its centre.
  constexpr double kSole = 0.35;
  double lowest = 0.0;
  for (int i = 0; i < static_cast<int>(demo_bones().size()); ++i)
    lowest = std::min(lowest, neutral_end(i).y);
  return -lowest + kSole;
}

std::string demo_asf_text() {
  std::ostringstream out;
  out << "# Glance demo skeleton, written by glance-make-demo (assets/generator): regenerate,\n"
         "# do not edit. The project's own character: CMU bone names, dofs and hierarchy,\n"
         "# our own proportions (a 1.75 m adult; one length unit is 1/0.45 inch).\n"
         ":version 1.10\n"
         ":name glance-demo\n"
         ":units\n"
         "  mass 1.0\n"
         "  length 0.45\n"
         "  angle deg\n"
         ":documentation\n"
         "  Glance demo character, standing with its arms down, Y up, facing +Z.\n"
         "  Every bone axis is 0 0 0, so each dof turns about the neutral pose's\n"
         "  X (character's left), Y (up) and Z (forward) axes.\n"
         ":root\n"
         "  order TX TY TZ RX RY RZ\n"
         "  axis XYZ\n"
         "  position 0 0 0\n"
         "  orientation 0 0 0\n"
         ":bonedata\n";
  const auto& bones = demo_bones();
  for (size_t i = 0; i < bones.size(); ++i) {
    const DemoBone& bone = bones[i];
    const glm::dvec3 d = glm::normalize(bone.direction);
    out << "  begin\n"
        << "    id " << i + 1 << "\n"
        << "    name " << bone.name << "\n"
        << "    direction " << number_text(d.x, 6) << " " << number_text(d.y, 6) << " "
        << number_text(d.z, 6) << "\n"
        << "    length " << number_text(bone.length, 6) << "\n"
        << "    axis 0 0 0 XYZ\n";
    if (!bone.dofs.empty()) {
      out << "    dof " << bone.dofs << "\n";
      for (size_t k = 0; k < bone.limits.size(); ++k)
        out << (k == 0 ? "    limits " : "           ") << "(" << number_text(bone.limits[k].lo, 1)
            << " " << number_text(bone.limits[k].hi, 1) << ")\n";
    }
    out << "  end\n";
  }
  out << ":hierarchy\n  begin\n";
  std::vector<std::string_view> parents{"root"};
  for (const DemoBone& bone : bones) parents.push_back(bone.name);
  for (std::string_view parent : parents) {
    std::string children;
    for (const DemoBone& bone : bones)
      if (bone.parent == parent) children += " " + std::string(bone.name);
    if (!children.empty()) out << "    " << parent << children << "\n";
  }
  out << "  end\n";
  return out.str();
}

}  // namespace glance::demo
