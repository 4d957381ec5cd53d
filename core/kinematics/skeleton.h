#pragma once
// The flat runtime skeleton: bones parents-first (bone 0 is the root), a parent index
// array, per-bone precomputed axis frames C and C^-1, and the AMC channel layout. Per-frame
// code only sees this type.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/kinematics/skeleton_desc.h"
#include "core/util/error.h"

namespace glance {

inline constexpr int kNoParent = -1;

// Where one bone's AMC values live in a frame's channel array.
struct BoneChannels {
  int first = 0;  // index of the bone's first channel in the frame
  int count = 0;  // number of dofs (0 for bones without dofs)
  // Rotation channels, in application order: channel index and axis (0 x, 1 y, 2 z).
  int rot_count = 0;
  std::array<int, 3> rot_channel{-1, -1, -1};
  std::array<std::uint8_t, 3> rot_axis{0, 0, 0};
  std::array<int, 3> trans_channel{-1, -1, -1};  // per axis x, y, z; -1 when absent
  int length_channel = -1;                       // the 'l' dof, -1 when absent
  bool moves = false;  // has a translation or length dof (its start or length varies)
};

class Skeleton {
 public:
  int bone_count() const { return static_cast<int>(name_.size()); }
  int channel_count() const { return channel_count_; }

  const std::string& name(int bone) const { return name_[bone]; }
  int parent(int bone) const { return parent_[bone]; }
  const std::vector<int>& parents() const { return parent_; }
  // Index of the bone called `name`, or -1.
  int find(std::string_view name) const;

  const glm::dvec3& direction(int bone) const { return direction_[bone]; }  // unit, world
  // length * direction: the bone's vector in the rest pose, world.
  const glm::dvec3& bone_vector(int bone) const { return bone_vector_[bone]; }
  double length(int bone) const { return length_[bone]; }
  const glm::dmat3& axis(int bone) const { return c_[bone]; }             // C
  const glm::dmat3& axis_inverse(int bone) const { return cinv_[bone]; }  // C^-1
  // length * C^-1 * direction: the bone vector in its own axis frame.
  const glm::dvec3& local_offset(int bone) const { return local_offset_[bone]; }
  // C_parent^-1 * C: the bone's axis frame in its parent's (C for the root).
  const glm::dmat3& parent_to_axis(int bone) const { return k_[bone]; }
  bool parent_to_axis_is_identity(int bone) const { return k_identity_[bone] != 0; }
  bool axis_is_identity(int bone) const { return c_identity_[bone] != 0; }
  const BoneChannels& channels(int bone) const { return channels_[bone]; }
  const std::vector<Dof>& dofs(int bone) const { return dofs_[bone]; }
  const std::vector<DofLimit>& limits(int bone) const { return limits_[bone]; }
  // The bone that owns channel `channel`, and which dof it is.
  int channel_bone(int channel) const { return channel_bone_[channel]; }
  Dof channel_dof(int channel) const { return channel_dof_[channel]; }
  // "head.rx" style label for a channel.
  std::string channel_label(int channel) const;

  const glm::dvec3& root_position() const { return root_position_; }
  AngleUnit asf_angle_unit() const { return asf_angle_unit_; }
  const SkeletonDesc& desc() const { return desc_; }
  // Number of bones on the longest root-to-leaf path, root included.
  int depth() const;
  // Bones from the root down to `bone` (inclusive), root first.
  std::vector<int> chain_to(int bone) const;

 private:
  friend Expected<Skeleton> build_skeleton(const SkeletonDesc& desc);
  // The steps of build_skeleton() once the hierarchy is valid: bone `i` of `desc` (0 the
  // root, i + 1 desc.bones[i]) appended after its parent, with its channels; then every bone's
  // axis frame in its parent's.
  void add_bone(const SkeletonDesc& desc, int i, int parent);
  void add_channels(const std::vector<Dof>& dofs);
  void add_parent_frames();

  SkeletonDesc desc_;
  std::vector<std::string> name_;
  std::vector<int> parent_;
  std::vector<glm::dvec3> direction_;
  std::vector<double> length_;
  std::vector<glm::dmat3> c_, cinv_, k_;
  std::vector<unsigned char> k_identity_, c_identity_;
  std::vector<glm::dvec3> local_offset_, bone_vector_;
  std::vector<BoneChannels> channels_;
  std::vector<std::vector<Dof>> dofs_;
  std::vector<std::vector<DofLimit>> limits_;
  std::vector<int> channel_bone_;
  std::vector<Dof> channel_dof_;
  int channel_count_ = 0;
  glm::dvec3 root_position_{0.0};
  AngleUnit asf_angle_unit_ = AngleUnit::degrees;
};

// Validates `desc` (every hierarchy name known, no duplicates, no cycles, every bone
// reachable from the root) and builds the runtime skeleton; fails with the ASF line.
Expected<Skeleton> build_skeleton(const SkeletonDesc& desc);

// C for Euler angles `angles_rad` (x, y, z) applied in `order`, first axis first.
glm::dmat3 euler_to_matrix(const glm::dvec3& angles_rad, const EulerOrder& order);
// Rotation about axis 0/1/2 by `angle` radians.
glm::dmat3 axis_rotation(int axis, double angle);

}  // namespace glance
