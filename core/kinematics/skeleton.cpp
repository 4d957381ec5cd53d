#include "core/kinematics/skeleton.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace glance {

glm::dmat3 axis_rotation(int axis, double angle) {
  double c = std::cos(angle), s = std::sin(angle);
  glm::dmat3 m(1.0);  // glm is column-major: m[col][row]
  int a = (axis + 1) % 3, b = (axis + 2) % 3;
  m[a][a] = c;
  m[a][b] = s;
  m[b][a] = -s;
  m[b][b] = c;
  return m;
}

glm::dmat3 euler_to_matrix(const glm::dvec3& angles_rad, const EulerOrder& order) {
  glm::dmat3 m(1.0);
  for (int i = 0; i < 3; ++i) {
    int axis = order.axis[i];
    m = axis_rotation(axis, angles_rad[axis]) * m;  // the first axis is applied first
  }
  return m;
}

int Skeleton::find(std::string_view n) const {
  for (int i = 0; i < bone_count(); ++i)
    if (name_[i] == n) return i;
  return -1;
}

std::string Skeleton::channel_label(int channel) const {
  return name_[channel_bone_[channel]] + "." + std::string(dof_name(channel_dof_[channel]));
}

int Skeleton::depth() const {
  std::vector<int> d(name_.size(), 1);
  int best = name_.empty() ? 0 : 1;
  for (int i = 1; i < bone_count(); ++i) {
    d[i] = d[parent_[i]] + 1;
    best = std::max(best, d[i]);
  }
  return best;
}

std::vector<int> Skeleton::chain_to(int bone) const {
  std::vector<int> chain;
  for (int b = bone; b != kNoParent; b = parent_[b]) chain.push_back(b);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

Expected<Skeleton> build_skeleton(const SkeletonDesc& desc) {
  const double to_rad = desc.units.angle == AngleUnit::degrees ? std::numbers::pi / 180.0 : 1.0;
  std::unordered_map<std::string, int> index;  // desc bone index + 1; root = 0
  index["root"] = 0;
  for (size_t i = 0; i < desc.bones.size(); ++i)
    index[desc.bones[i].name] = static_cast<int>(i) + 1;

  const int n = static_cast<int>(desc.bones.size()) + 1;
  std::vector<int> parent_of(n, -2);
  std::vector<std::vector<int>> children(n);
  for (const HierarchyLink& link : desc.hierarchy) {
    auto p = index.find(link.parent);
    if (p == index.end())
      return Error{desc.file, link.line, "unknown bone '" + link.parent + "' in :hierarchy"};
    auto c = index.find(link.child);
    if (c == index.end())
      return Error{desc.file, link.line, "unknown bone '" + link.child + "' in :hierarchy"};
    if (c->second == 0) return Error{desc.file, link.line, "the root cannot be a child"};
    if (parent_of[c->second] != -2)
      return Error{desc.file, link.line, "bone '" + link.child + "' has two parents in :hierarchy"};
    if (p->second == c->second)
      return Error{desc.file, link.line, "bone '" + link.child + "' is its own parent"};
    parent_of[c->second] = p->second;
    children[p->second].push_back(c->second);
  }
  // Depth-first from the root: parents first, children in the order the hierarchy lists them.
  std::vector<int> order;
  std::vector<int> new_index(n, -1);
  std::vector<int> stack{0};
  while (!stack.empty()) {
    int b = stack.back();
    stack.pop_back();
    new_index[b] = static_cast<int>(order.size());
    order.push_back(b);
    for (auto it = children[b].rbegin(); it != children[b].rend(); ++it) stack.push_back(*it);
  }
  for (int i = 1; i < n; ++i) {
    if (new_index[i] >= 0) continue;
    const BoneDesc& b = desc.bones[i - 1];
    // Either never attached, or attached inside a loop that never reaches the root.
    int line = b.line;
    for (const HierarchyLink& link : desc.hierarchy)
      if (link.child == b.name) line = link.line;
    if (parent_of[i] == -2)
      return Error{desc.file, line, "bone '" + b.name + "' is not attached in :hierarchy"};
    return Error{desc.file, line, "cycle in :hierarchy through bone '" + b.name + "'"};
  }

  Skeleton s;
  s.desc_ = desc;
  s.asf_angle_unit_ = desc.units.angle;
  s.root_position_ = desc.root.position;
  for (int k = 0; k < n; ++k) {
    int i = order[k];
    int parent = i == 0 ? kNoParent : new_index[parent_of[i]];
    glm::dmat3 c;
    std::vector<Dof> dofs;
    std::vector<DofLimit> limits;
    if (i == 0) {
      s.name_.push_back("root");
      s.direction_.push_back(glm::dvec3(0.0));
      s.length_.push_back(0.0);
      c = euler_to_matrix(desc.root.orientation * to_rad, desc.root.axis_order);
      dofs = desc.root.order;
    } else {
      const BoneDesc& b = desc.bones[i - 1];
      s.name_.push_back(b.name);
      s.direction_.push_back(b.direction);
      s.length_.push_back(b.length);
      c = euler_to_matrix(b.axis * to_rad, b.axis_order);
      dofs = b.dofs;
      limits = b.limits;
    }
    s.parent_.push_back(parent);
    s.c_.push_back(c);
    s.cinv_.push_back(glm::transpose(c));
    s.local_offset_.push_back(glm::transpose(c) * (s.direction_.back() * s.length_.back()));
    s.bone_vector_.push_back(s.direction_.back() * s.length_.back());

    BoneChannels ch;
    ch.first = s.channel_count_;
    ch.count = static_cast<int>(dofs.size());
    for (int d = 0; d < ch.count; ++d) {
      int channel = ch.first + d;
      Dof dof = dofs[d];
      if (is_rotation(dof)) {
        ch.rot_channel[ch.rot_count] = channel;
        ch.rot_axis[ch.rot_count] = static_cast<std::uint8_t>(dof_axis(dof));
        ++ch.rot_count;
      } else if (is_translation(dof)) {
        ch.trans_channel[dof_axis(dof)] = channel;
      } else {
        ch.length_channel = channel;
      }
      s.channel_bone_.push_back(k);
      s.channel_dof_.push_back(dof);
    }
    ch.moves = ch.length_channel >= 0 || ch.trans_channel[0] >= 0 || ch.trans_channel[1] >= 0 ||
               ch.trans_channel[2] >= 0;
    s.channel_count_ += ch.count;
    s.channels_.push_back(ch);
    s.dofs_.push_back(std::move(dofs));
    s.limits_.push_back(std::move(limits));
  }
  // C_parent^-1 * C of two equal axes is the identity up to rounding (1e-17); skipping the
  // product then changes results by less than 1e-12 of a bone length.
  auto is_identity = [](const glm::dmat3& m) {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        if (std::fabs(m[c][r] - (c == r ? 1.0 : 0.0)) > 1e-13) return false;
    return true;
  };
  for (int b = 0; b < n; ++b) {
    glm::dmat3 k = s.parent_[b] == kNoParent ? s.c_[b] : s.cinv_[s.parent_[b]] * s.c_[b];
    s.k_.push_back(k);
    s.k_identity_.push_back(is_identity(k) ? 1 : 0);
    s.c_identity_.push_back(is_identity(s.c_[b]) ? 1 : 0);
  }
  return s;
}

}  // namespace glance
