#include "core/output/bvh_writer.h"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/gaze/head_frame.h"
#include "core/io/number_format.h"
#include "core/kinematics/pose.h"
#include "core/util/portable_math.h"

namespace glance {

namespace {

constexpr double kEyeDiameterMetres = 0.024;
constexpr double kDegrees = 180.0 / M_PI;
const char* const kEyeNames[2] = {"lefteye", "righteye"};

// The joints in file order (depth first, children in skeleton order): a bone index, or
// bone_count + e for eye e (the head's last children).
struct Hierarchy {
  std::vector<int> order;
  std::vector<std::vector<int>> children;  // per bone, the same encoding
  std::vector<unsigned char> moves;        // per bone: position channels
};

Hierarchy make_hierarchy(const Skeleton& sk, int head) {
  const int n = sk.bone_count();
  Hierarchy h;
  h.children.resize(static_cast<std::size_t>(n));
  h.moves.assign(static_cast<std::size_t>(n), 0);
  for (int b = 1; b < n; ++b) {
    const int p = sk.parent(b);
    h.children[static_cast<std::size_t>(p)].push_back(b);
    const BoneChannels& ch = sk.channels(b);
    const bool translates =
        ch.trans_channel[0] >= 0 || ch.trans_channel[1] >= 0 || ch.trans_channel[2] >= 0;
    h.moves[static_cast<std::size_t>(b)] = translates || sk.channels(p).length_channel >= 0;
  }
  if (head >= 0)
    for (int e = 0; e < 2; ++e) h.children[static_cast<std::size_t>(head)].push_back(n + e);
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    h.order.push_back(j);
    if (j >= n) continue;
    const auto& c = h.children[static_cast<std::size_t>(j)];
    for (auto it = c.rbegin(); it != c.rend(); ++it) stack.push_back(*it);
  }
  return h;
}

void put(std::string& out, double v) {
  char buf[kShortestDoubleChars];
  out.append(buf, format_shortest(buf, v));
}

// Three numbers, each after a space unless it starts a line.
void put_vec(std::string& out, const glm::dvec3& v) {
  for (int a = 0; a < 3; ++a) {
    if (out.back() != '\n') out += ' ';
    put(out, v[a]);
  }
}

// A motion value with 9 decimals, trailing zeros dropped: far finer than the figure needs
// (1e-9 degrees, 1e-9 cm) and about half the characters and time of the shortest round-trip
// form. Values too large for the integer form take that.
void put_motion(std::string& out, double v) {
  constexpr double kScale = 1e9;
  if (out.back() != '\n') out += ' ';
  if (!(std::abs(v) < 1e9)) {
    put(out, v);
    return;
  }
  const long long q = std::llround(v * kScale);
  unsigned long long a = q < 0 ? 0ull - static_cast<unsigned long long>(q) : q;
  char buf[40];
  char* p = buf;
  if (q < 0) *p++ = '-';
  p = std::to_chars(p, buf + 24, a / 1000000000ull).ptr;
  unsigned long long fraction = a % 1000000000ull;
  if (fraction != 0) {
    int digits = 9;
    while (fraction % 10 == 0) fraction /= 10, --digits;
    *p++ = '.';
    for (int i = digits - 1; i >= 0; --i, fraction /= 10)
      p[i] = static_cast<char>('0' + fraction % 10);
    p += digits;
  }
  out.append(buf, p);
}

void put_motion_vec(std::string& out, const glm::dvec3& v) {
  for (int a = 0; a < 3; ++a) put_motion(out, v[a]);
}

void indent(std::string& out, int depth) { out.append(static_cast<std::size_t>(depth), '\t'); }

// Z, X, Y angles (radians) of R = Rz * Rx * Ry. Near X = +-90 degrees (gimbal lock) Z and Y
// turn about one axis: Y is then 0 and Z carries their sum.
glm::dvec3 euler_zxy(const glm::dmat3& m) {
  // glm is column-major: m[column][row].
  const double cx = std::sqrt(m[1][0] * m[1][0] + m[1][1] * m[1][1]);  // no over/underflow here
  const double x = pmath::atan2(m[1][2], cx);
  if (cx < 1e-12) return {pmath::atan2(m[0][1], m[0][0]), x, 0.0};
  return {pmath::atan2(-m[1][0], m[1][1]), x, pmath::atan2(-m[0][2], m[2][2])};
}

// The smallest rotation turning unit `from` onto unit `to` (about their common normal).
glm::dmat3 minimal_rotation(const glm::dvec3& from, const glm::dvec3& to) {
  glm::dvec3 axis = glm::cross(from, to);
  const double s = glm::length(axis), c = glm::dot(from, to);
  if (s < 1e-15) {
    if (c > 0.0) return glm::dmat3(1.0);
    // Opposite: half a turn about any axis perpendicular to `from`.
    axis = glm::cross(from, std::abs(from.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
  }
  axis = glm::normalize(axis);
  // For unit vectors |from x to| and from . to are the angle's sine and cosine already.
  const double norm = std::sqrt(s * s + c * c);
  const double sa = s / norm, ca = c / norm;
  const glm::dmat3 k(0.0, axis.z, -axis.y, -axis.z, 0.0, axis.x, axis.y, -axis.x, 0.0);
  return glm::dmat3(1.0) + sa * k + (1.0 - ca) * (k * k);
}

void put_rotation(std::string& out, const glm::dmat3& local) {
  put_motion_vec(out, euler_zxy(local) * kDegrees);
}

struct Writer {
  const Skeleton& sk;
  const Hierarchy& h;
  const HeadFrame* head;
  double cm;        // centimetres per ASF unit
  double eye_size;  // ASF units
  std::string& out;

  void joint(int j, int depth) {
    const int n = sk.bone_count();
    indent(out, depth);
    if (j == 0) {
      out += "ROOT ";
      out += sk.name(0);
    } else {
      out += "JOINT ";
      out += j >= n ? kEyeNames[j - n] : sk.name(j);
    }
    out += '\n';
    indent(out, depth);
    out += "{\n";
    indent(out, depth + 1);
    out += "OFFSET";
    glm::dvec3 offset(0.0);
    if (j == 0)
      offset = sk.root_position();
    else if (j >= n)
      offset = head->eye_offset[j - n];
    else
      offset = sk.bone_vector(sk.parent(j));
    put_vec(out, offset * cm);
    out += '\n';
    indent(out, depth + 1);
    const bool positions = j == 0 || (j < n && h.moves[static_cast<std::size_t>(j)]);
    out += positions ? "CHANNELS 6 Xposition Yposition Zposition" : "CHANNELS 3";
    out += " Zrotation Xrotation Yrotation\n";
    if (j < n && !h.children[static_cast<std::size_t>(j)].empty()) {
      for (int c : h.children[static_cast<std::size_t>(j)]) joint(c, depth + 1);
    } else {
      indent(out, depth + 1);
      out += "End Site\n";
      indent(out, depth + 1);
      out += "{\n";
      indent(out, depth + 2);
      out += "OFFSET";
      put_vec(out, (j >= n ? head->forward * eye_size : sk.bone_vector(j)) * cm);
      out += '\n';
      indent(out, depth + 1);
      out += "}\n";
    }
    indent(out, depth);
    out += "}\n";
  }
};

}  // namespace

std::string format_bvh(const OutputContext& context) {
  const SceneCharacter& who = context.who();
  const Skeleton& sk = who.skeleton;
  const Motion& motion = context.motion();
  const GazeTrack& track = context.gaze().track;
  const double units = context.metres_per_unit(context.character);
  const double cm = units * 100.0;
  auto head_frame = build_head_frame(sk, who.params);
  // Without a head there is no gaze to carry; the body is still written.
  const HeadFrame* head = head_frame ? &*head_frame : nullptr;
  const Hierarchy h = make_hierarchy(sk, head ? head->bone : -1);
  const int n = sk.bone_count();
  const int frames = motion.frame_count();

  std::string out;
  // Room for every frame, so that the frames append without reallocating: a rotation value
  // takes at most 15 characters with its space (sign, 3 digits, point, 9 decimals), a position
  // at most 22 (below 1e9 cm).
  std::size_t positions = 1;
  for (unsigned char m : h.moves) positions += m;
  out.reserve(4096 + static_cast<std::size_t>(frames) *
                         (h.order.size() * 3 * 15 + positions * 3 * 22 + 1));
  out += "HIERARCHY\n";
  Writer{sk, h, head, cm, kEyeDiameterMetres / units, out}.joint(0, 0);
  out += "MOTION\nFrames: ";
  out += std::to_string(frames);
  out += "\nFrame Time: ";
  put(out, 1.0 / context.scene.fps);
  out += '\n';

  Pose pose;
  pose.resize(n);
  const bool has_eyes = head && track.frame_count >= frames;
  for (int f = 0; f < frames; ++f) {
    compute_pose(sk, motion.frame(f), motion.angle_scale(), pose);
    for (int j : h.order) {
      if (j >= n) {
        glm::dmat3 local(1.0);
        if (has_eyes) {
          const glm::dvec3 gaze = who.placement.dir_to_local(track.eye_dir[j - n][f]);
          const glm::dmat3 rt = glm::transpose(pose.rotation[head->bone]);
          local = minimal_rotation(head->forward, glm::normalize(rt * gaze));
        }
        put_rotation(out, local);
        continue;
      }
      if (j == 0) {
        put_motion_vec(out, pose.start[0] * cm);
        put_rotation(out, pose.rotation[0]);
        continue;
      }
      const glm::dmat3 rpt = glm::transpose(pose.rotation[sk.parent(j)]);
      if (h.moves[static_cast<std::size_t>(j)])
        put_motion_vec(out, rpt * (pose.start[j] - pose.start[sk.parent(j)]) * cm);
      if (sk.channels(j).rot_count == 0)
        out += " 0 0 0";  // exactly: R_parent^T * R_parent would leave rounding residues
      else
        put_rotation(out, rpt * pose.rotation[j]);
    }
    out += '\n';
  }
  return out;
}

FileContent write_bvh(const OutputContext& context) {
  return FileContent::of_text(format_bvh(context));
}

}  // namespace glance
