#include "core/gaze/natural/neck_chain.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/gaze/dof_rotation.h"
#include "core/gaze/thesis_model.h"
#include "core/util/portable_math.h"

namespace glance {

namespace {

std::string lower(const std::string& name) {
  std::string n(name);
  for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return n;
}

bool is_neck(const std::string& name) { return lower(name).find("neck") != std::string::npos; }

bool is_torso(const std::string& name) {
  const std::string n = lower(name);
  for (const char* word : {"thorax", "chest", "spine", "back"})
    if (n.find(word) != std::string::npos) return true;
  return false;
}

// The limit range of bone b's rotation dofs in stored AMC units (+-inf when none).
void rotation_limits(const Skeleton& s, int b, double angle_scale, double lo[3], double hi[3]) {
  const double to_rad = s.asf_angle_unit() == AngleUnit::degrees ? M_PI / 180.0 : 1.0;
  const double inf = std::numeric_limits<double>::infinity();
  const BoneChannels& bc = s.channels(b);
  const auto& limits = s.limits(b);
  for (int r = 0; r < 3; ++r) {
    lo[r] = -inf;
    hi[r] = inf;
    if (r >= bc.rot_count) continue;
    const int dof = bc.rot_channel[r] - bc.first;
    if (dof < 0 || dof >= static_cast<int>(limits.size())) continue;
    lo[r] = limits[dof].lo * to_rad / angle_scale;
    hi[r] = limits[dof].hi * to_rad / angle_scale;
  }
}

// How a joint's change d eases as it uses up the room r to its limit on that side (both >= 0):
// the integral of a slope that is 1 until within `margin` of the room, then falls smoothly
// (smoothstep) to 0 at it. Continuous in value and slope in d and r, so a joint nearing its
// limit slows down instead of stopping dead (a dead stop would jolt the head by the share the
// joint can no longer take); it ends half a margin short of the limit.
// `held`, when given, gets how far the change is held back there: 1 - its slope (0 before the
// margin, 1 at the end of it), continuous in d and r.
double eased_change(double d, double room, double margin, double* held = nullptr) {
  const double m = std::min(margin, room);
  const double knee = room - m;
  if (d <= knee) return d;
  if (!(m > 0.0)) {
    if (held) *held = 1.0;
    return knee;
  }
  const double t = std::min((d - knee) / m, 1.0);
  if (held) *held = t * t * (3.0 - 2.0 * t);
  return knee + m * (t - t * t * t + 0.5 * t * t * t * t);  // of 1 - 3t^2 + 2t^3
}

// Writes joint b's channels for its axis frame `turned` under its parent's `parent_frame`:
// M = parent_frame^T turned, as write_bone_rotation() does, but for three distinct axes (CMU's
// joints) only the five entries of M that its Euler angles take (each the dot product glm's
// product computes, in the same order: the same bits). `old` holds the channels' values.
void write_joint_rotation(const Skeleton& s, int b, const glm::dmat3& parent_frame,
                          const glm::dmat3& turned, const double old[3], double angle_scale,
                          double* channels) {
  const BoneChannels& bc = s.channels(b);
  if (has_distinct_euler_axes(bc)) {
    // M(r, c) = column r of parent_frame . column c of turned.
    auto m = [&](int r, int c) {
      return parent_frame[r][0] * turned[c][0] + parent_frame[r][1] * turned[c][1] +
             parent_frame[r][2] * turned[c][2];
    };
    const int i = bc.rot_axis[0], j = bc.rot_axis[1], k = bc.rot_axis[2];
    const double from[3] = {old[0] * angle_scale, old[1] * angle_scale, old[2] * angle_scale};
    double x[3];
    if (nearest_euler_angles(i, j, {m(k, i), m(k, j), m(k, k), m(j, i), m(i, i)}, from, x)) {
      for (int r = 0; r < 3; ++r) channels[bc.rot_channel[r]] = x[r] / angle_scale;
      return;
    }
  }
  write_bone_rotation(s, b, glm::transpose(parent_frame) * turned, angle_scale, channels);
}

// Turns joint b by `d`, a rotation in its own frame: its world rotation R_b (its pose on
// entry) becomes R_b d. Writes its channels and re-poses it. With `room` (per rotation dof, the
// room down and up to its ASF limits, in stored units), each channel's change is eased by it
// (eased_change); true when that took some of the turn.
bool turn_joint(const Skeleton& s, int b, const glm::dmat3& d, const JointRoom* room,
                double angle_scale, const std::vector<int>& single, double* channels, Pose& pose,
                double* held = nullptr) {
  // R' = R_parent' C M' C^-1, so M' = C^-1 R_parent'^T R' C = (R_parent' C)^T (R d C), with
  // R C the bone's axis frame W (R d C = W C^T d C) and R_parent' C = W_parent' (C_parent^-1 C)
  // (the parent already re-posed).
  const bool identity_axis = s.axis_is_identity(b);
  const glm::dmat3 turned_frame = identity_axis
                                      ? pose.frame[b] * d
                                      : pose.frame[b] * (glm::transpose(s.axis(b)) * d * s.axis(b));
  const int p = s.parent(b);
  const glm::dmat3 parent_frame = p < 0 ? s.axis(b)  // R_parent = I
                                  : s.parent_to_axis_is_identity(b)
                                      ? pose.frame[p]
                                      : pose.frame[p] * s.parent_to_axis(b);
  const BoneChannels& bc = s.channels(b);
  double old[3] = {0, 0, 0};
  for (int r = 0; r < bc.rot_count; ++r) old[r] = channels[bc.rot_channel[r]];
  write_joint_rotation(s, b, parent_frame, turned_frame, old, angle_scale, channels);
  bool clamped = false;
  if (room) {
    const double margin = kSoftLimitMargin * (M_PI / 180.0) / angle_scale;
    for (int r = 0; r < bc.rot_count; ++r) {
      double& v = channels[bc.rot_channel[r]];
      const double d = v - old[r];
      double h = 0.0;
      const double e = d >= 0.0 ? eased_change(d, room->up[r], margin, &h)
                                : -eased_change(-d, room->down[r], margin, &h);
      if (held) *held = std::max(*held, h);
      if (std::abs(e - d) > 1e-9 * (1.0 + std::abs(v))) clamped = true;
      v = old[r] + e;
    }
  }
  if (clamped || bc.moves || p < 0) {
    compute_chain_pose(s, single, channels, angle_scale, pose);
  } else {
    // The channels give the target rotation (to rounding): pose it without re-evaluating them.
    // With the identity axis (CMU's neck and torso) the rotation is the axis frame, bit for bit.
    pose.rotation[b] = identity_axis ? turned_frame : pose.rotation[b] * d;
    pose.frame[b] = turned_frame;
    pose.start[b] = pose.end[p];  // p >= 0 here
    pose.end[b] = pose.start[b] + pose.rotation[b] * s.bone_vector(b);
  }
  return clamped;
}

// The room of joint j (its bone b, limits lo/hi) from the captured channels: the distance of
// each captured value to its limits (0 when at or past one); with `smooth`, the room follows
// that distance with gain `gain` per call (the captured values' frame-to-frame jitter would
// otherwise pass into the added turn near a limit).
const JointRoom* joint_room(const Skeleton& s, int b, const double lo[3], const double hi[3],
                            const double* channels, NeckRoom* smooth, int j, double gain,
                            JointRoom& scratch) {
  const BoneChannels& bc = s.channels(b);
  JointRoom& kept = smooth ? smooth->joint[j] : scratch;
  const bool follow = smooth && smooth->started;
  for (int r = 0; r < 3; ++r) {
    const double v = r < bc.rot_count ? channels[bc.rot_channel[r]] : 0.0;
    const double down = std::max(v - lo[r], 0.0), up = std::max(hi[r] - v, 0.0);
    // A room without a limit (or after a non-finite value) is taken as it is, not followed.
    if (follow && std::isfinite(kept.down[r]) && std::isfinite(down))
      kept.down[r] += (down - kept.down[r]) * gain;
    else
      kept.down[r] = down;
    if (follow && std::isfinite(kept.up[r]) && std::isfinite(up))
      kept.up[r] += (up - kept.up[r]) * gain;
    else
      kept.up[r] = up;
  }
  return &kept;
}

}  // namespace

NeckChain find_neck_chain(const Skeleton& s, const HeadFrame& head, const NaturalParams& p,
                          double angle_scale) {
  NeckChain c;
  int upper = -1, lower = -1;
  const int p1 = s.parent(head.bone);
  if (p1 > 0 && is_neck(s.name(p1)) && s.channels(p1).rot_count > 0) {
    upper = p1;
    const int p2 = s.parent(p1);
    if (p2 > 0 && is_neck(s.name(p2)) && s.channels(p2).rot_count > 0) lower = p2;
  }
  if (lower < 0 && upper >= 0) std::swap(lower, upper);  // one neck joint: call it the lower
  // The torso: up to two rotating parents above the neck (or the head) named like a torso.
  int torso[2] = {-1, -1};
  {
    int below = lower >= 0 ? lower : head.bone;
    int found = 0;
    int t[2] = {-1, -1};
    for (int b = s.parent(below);
         b > 0 && found < 2 && is_torso(s.name(b)) && s.channels(b).rot_count > 0; b = s.parent(b))
      t[found++] = b;  // nearest first: thorax, then upperback
    if (found == 2) torso[0] = t[1], torso[1] = t[0];
    if (found == 1) torso[1] = t[0];  // a lone torso joint takes the thorax's place
  }
  {
    double tw[2] = {p.weight_upperback, p.weight_thorax};
    if (torso[0] < 0) tw[1] += tw[0], tw[0] = 0.0;
    const double total = tw[0] + tw[1];
    double acc = 0.0;
    for (int j = 0; j < 2; ++j) {
      if (torso[j] < 0) continue;
      acc += total > 0.0 ? tw[j] / total : 0.0;
      c.torso_bone[c.torso_count] = torso[j];
      c.torso_share[c.torso_count] = acc;
      c.torso_single[c.torso_count] = {torso[j]};
      rotation_limits(s, torso[j], angle_scale, c.torso_lo[c.torso_count],
                      c.torso_hi[c.torso_count]);
      ++c.torso_count;
    }
    if (c.torso_count > 0) c.torso_share[c.torso_count - 1] = 1.0;
  }
  double w[3] = {p.weight_lowerneck, p.weight_upperneck, p.weight_head};
  int bones[3] = {lower, upper, head.bone};
  if (s.channels(head.bone).rot_count == 0) bones[2] = -1;
  // A missing joint's weight goes to the next joint down (the head last, or back up).
  for (int j = 0; j < 2; ++j)
    if (bones[j] < 0) w[j + 1] += w[j], w[j] = 0.0;
  if (bones[2] < 0)
    for (int j = 1; j >= 0; --j)
      if (bones[j] >= 0) {
        w[j] += w[2];
        w[2] = 0.0;
        break;
      }
  double total = 0.0;
  for (int j = 0; j < 3; ++j)
    if (bones[j] >= 0) total += w[j];
  double acc = 0.0;
  for (int j = 0; j < 3; ++j) {
    if (bones[j] < 0) continue;
    acc += total > 0.0 ? w[j] / total : 0.0;
    c.bone[c.count] = bones[j];
    c.share[c.count] = acc;
    c.single[c.count] = {bones[j]};
    ++c.count;
  }
  if (c.count > 0) c.share[c.count - 1] = 1.0;
  // Bones between the last joint and the head (a head without rotation dofs), to re-pose.
  const int last = c.count > 0 ? c.bone[c.count - 1] : head.bone;
  bool below = false;
  for (int b : head.chain) {
    if (below) c.rest_of_chain.push_back(b);
    if (b == last) below = true;
  }
  for (int j = 0; j < c.count; ++j) rotation_limits(s, c.bone[j], angle_scale, c.lo[j], c.hi[j]);
  c.basis_is_identity = glm::dmat3(head.left, head.up, head.forward) == glm::dmat3(1.0);
  return c;
}

TorsoReach torso_reach(const Skeleton& s, const HeadFrame& head, const NeckChain& c, bool limits,
                       double angle_scale) {
  TorsoReach out;
  if (c.torso_count == 0) return out;
  const double joint_max = kTorsoJointMax * M_PI / 180.0;
  for (int side = 0; side < 2; ++side) out.yaw[side] = out.pitch[side] = 1e300;
  double below = 0.0;
  for (int j = 0; j < c.torso_count; ++j) {
    const double part = c.torso_share[j] - below;  // of the torso's turn, this joint's own
    below = c.torso_share[j];
    if (!(part > 0.0)) continue;
    const int b = c.torso_bone[j];
    const BoneChannels& bc = s.channels(b);
    // The rotation dof whose axis (at rest, in the world) lies nearest `dir`, and its sign.
    auto carrier = [&](const glm::dvec3& dir, double& sign) {
      int best = -1;
      double most = 0.7;  // a dof further from the direction than ~45 degrees carries none
      for (int r = 0; r < bc.rot_count; ++r) {
        const double d = glm::dot(s.axis(b)[bc.rot_axis[r]], dir);
        if (std::abs(d) > most) most = std::abs(d), best = r, sign = d > 0.0 ? 1.0 : -1.0;
      }
      return best;
    };
    // The room of dof r toward its value growing (up) or falling, radians from neutral.
    auto room = [&](int r, bool up) {
      double m = joint_max;
      if (limits && r >= 0) {
        const double edge = (up ? c.torso_hi[j][r] : -c.torso_lo[j][r]) * angle_scale;
        m = std::min(m, std::max(edge, 0.0));
      }
      return m / part;
    };
    double sy = 1.0, sp = 1.0;
    const int ry = carrier(head.up, sy), rp = carrier(head.left, sp);
    for (int side = 0; side < 2; ++side) {
      const double dir = side == 0 ? 1.0 : -1.0;
      // A yaw about up turns the dof by sign * yaw; a pitch is a turn about left by -pitch.
      out.yaw[side] = std::min(out.yaw[side], room(ry, sy * dir > 0.0));
      out.pitch[side] = std::min(out.pitch[side], room(rp, -sp * dir > 0.0));
    }
  }
  return out;
}

bool apply_neck_turn(const Skeleton& s, const HeadFrame& head, const NeckChain& c, double yaw,
                     double pitch, bool limits, double angle_scale, double* channels, Pose& pose) {
  return apply_body_turn(s, head, c, 0.0, 0.0, yaw, pitch, limits, angle_scale, channels, pose);
}

void NeckRoom::reset(double dt) {
  started = false;
  gain = 1.0 - pmath::exp(-dt / kRoomTime);
  axes_gain = 1.0 - pmath::exp(-dt / kAxesTime);
  held_gain = 1.0 - pmath::exp(-dt / kHeldTime);
  head_held[0] = head_held[1] = 0.0;
}

namespace {

// The axis frame (x, y, x cross y) of the followed axes `f`: x the left axis normalised, y the
// up axis made orthogonal to it (Gram-Schmidt).
glm::dmat3 followed_frame(const NeckRoom::Axes& f) {
  const glm::dvec3 x = f.left * (1.0 / std::sqrt(glm::dot(f.left, f.left)));
  glm::dvec3 y = f.up - x * glm::dot(x, f.up);
  y *= 1.0 / std::sqrt(glm::dot(y, y));
  return glm::dmat3(x, y, glm::cross(x, y));
}

}  // namespace

bool apply_body_turn(const Skeleton& s, const HeadFrame& head, const NeckChain& c, double torso_yaw,
                     double torso_pitch, double yaw, double pitch, bool limits, double angle_scale,
                     double* channels, Pose& pose, NeckRoom* room) {
  JointRoom scratch;
  auto room_of = [&](int b, const double* lo, const double* hi, int j) -> const JointRoom* {
    if (!limits) return nullptr;
    return joint_room(s, b, lo, hi, channels, room, j, room ? room->gain : 1.0, scratch);
  };
  // Each joint's turn in its own frame: the turn Q about the head's axes B (its (left, up,
  // forward) columns) as seen from the joint, F Q F^T with F those axes in the joint's frame.
  const glm::dmat3 basis(head.left, head.up, head.forward);
  auto turn_in_basis = [&](double y, double p) {
    return c.basis_is_identity ? turn_in_head_axes(y, p) : head_turn_in(basis, y, p);
  };
  bool clamped = false;
  const bool torso = c.torso_count > 0 && (torso_yaw != 0.0 || torso_pitch != 0.0);
  if (torso) {
    for (int j = 0; j < c.torso_count; ++j) {
      const double sh = c.torso_share[j];
      // A torso joint twists about its own axes (the head's directions carried by the joint's
      // captured rotation, F = B), so that what it adds, seen from the joint, is the turn
      // itself: about the head's axes, the captured neck's and head's motion above it would
      // swing it (a fast head, a one-frame glitch in the capture) and jolt the torso.
      const glm::dmat3 d = turn_in_basis(sh * torso_yaw, sh * torso_pitch);
      const JointRoom* jr = room_of(c.torso_bone[j], c.torso_lo[j], c.torso_hi[j], j);
      clamped |=
          turn_joint(s, c.torso_bone[j], d, jr, angle_scale, c.torso_single[j], channels, pose);
    }
  } else {
    torso_yaw = torso_pitch = 0.0;
  }
  const double ny = yaw - torso_yaw, np = pitch - torso_pitch;
  // The head's captured left and up axes in the world.
  const glm::dmat3& a_head = pose.rotation[head.bone];
  const glm::dvec3 head_left = a_head * head.left, head_up = a_head * head.up;
  for (int j = 0; j < c.count; ++j) {
    const double sh = c.share[j];
    const double ty = torso_yaw + sh * ny, tp = torso_pitch + sh * np;
    // Joint j's world rotation: the whole turn down to it, applied to its captured rotation
    // (the parents' turns reach it through the pose, so the same world target is kept), about
    // the head's axes. The head itself (F = B) ends at A Q. A joint below it sees the head's
    // captured axes through the captured neck between them (F = A_j^T A B); over a clip it
    // takes them followed over time (NeckRoom::axes_stage): what it adds, seen from it, is the
    // turn conjugated by those axes, which the capture's frame-to-frame jitter of the neck and
    // its one-frame glitches would otherwise swing (a 1 degree step under a 60 degree turn
    // jolts the joint by about 30,000 deg/s^2). The head's own channels take the difference;
    // but as far as its limits hold it back, that difference -- the jitter -- would reach the
    // head itself, so by as much the joints below take the head's captured axes of the frame
    // instead (NeckRoom::head_held).
    glm::dmat3 d;
    if (j + 1 == c.count) {
      d = turn_in_basis(ty, tp);
    } else {
      const glm::dmat3 to_joint = glm::transpose(pose.rotation[c.bone[j]]);
      const NeckRoom::Axes now{to_joint * head_left, to_joint * head_up};
      if (!room) {
        d = head_turn_in(followed_frame(now), ty, tp);
      } else {
        NeckRoom::Axes* stage = room->axes_stage[j];
        if (room->started) {
          const double g = room->axes_gain;
          stage[0].left += (now.left - stage[0].left) * g;
          stage[0].up += (now.up - stage[0].up) * g;
          stage[1].left += (stage[0].left - stage[1].left) * g;
          stage[1].up += (stage[0].up - stage[1].up) * g;
        } else {
          stage[0] = stage[1] = now;
        }
        const double w = room->head_held[1];
        d = head_turn_in(followed_frame({stage[1].left + (now.left - stage[1].left) * w,
                                         stage[1].up + (now.up - stage[1].up) * w}),
                         ty, tp);
      }
    }
    const JointRoom* jr = room_of(c.bone[j], c.lo[j], c.hi[j], 2 + j);
    double held = 0.0;
    clamped |= turn_joint(s, c.bone[j], d, jr, angle_scale, c.single[j], channels, pose, &held);
    if (room && j + 1 == c.count) {
      const double g = room->held_gain;
      room->head_held[0] += (held - room->head_held[0]) * g;
      room->head_held[1] += (room->head_held[0] - room->head_held[1]) * g;
    }
  }
  if (room) room->started = true;
  if (!c.rest_of_chain.empty()) compute_chain_pose(s, c.rest_of_chain, channels, angle_scale, pose);
  return clamped;
}

}  // namespace glance
