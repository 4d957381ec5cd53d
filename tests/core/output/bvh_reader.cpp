#include "tests/core/output/bvh_reader.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

namespace glance::test {

int Bvh::find(const std::string& name) const {
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return static_cast<int>(j);
  return -1;
}

namespace {

struct Reader {
  std::istringstream in;
  Bvh bvh;

  std::string word() {
    std::string w;
    in >> w;
    return w;
  }
  void expect(const std::string& w) { EXPECT_EQ(word(), w); }
  double number() {
    const std::string w = word();
    std::size_t used = 0;
    const double v = std::stod(w, &used);
    EXPECT_EQ(used, w.size()) << w;
    return v;
  }
  glm::dvec3 vec() {
    const double x = number(), y = number();
    return {x, y, number()};
  }

  void joint(int parent) {
    BvhJoint j;
    j.name = word();
    j.parent = parent;
    expect("{");
    expect("OFFSET");
    j.offset = vec();
    expect("CHANNELS");
    const int n = std::stoi(word());
    for (int c = 0; c < n; ++c) j.channels.push_back(word());
    j.first_channel = bvh.channel_count;
    bvh.channel_count += n;
    const int me = static_cast<int>(bvh.joints.size());
    bvh.joints.push_back(j);
    for (std::string w = word(); w != "}"; w = word()) {
      if (w == "JOINT") {
        joint(me);
      } else if (w == "End") {
        expect("Site");
        expect("{");
        expect("OFFSET");
        bvh.joints[static_cast<std::size_t>(me)].has_end = true;
        bvh.joints[static_cast<std::size_t>(me)].end_offset = vec();
        expect("}");
      } else {
        ADD_FAILURE() << "unexpected '" << w << "' in joint " << j.name;
        return;
      }
    }
  }
};

glm::dmat3 rotation(int axis, double degrees) {
  const double a = degrees * M_PI / 180.0, s = std::sin(a), c = std::cos(a);
  glm::dmat3 m(1.0);  // column-major: m[column][row]
  const int i = (axis + 1) % 3, k = (axis + 2) % 3;
  m[i][i] = c;
  m[k][k] = c;
  m[i][k] = s;
  m[k][i] = -s;
  return m;
}

}  // namespace

Bvh parse_bvh(const std::string& text) {
  Reader r{std::istringstream(text), {}};
  r.expect("HIERARCHY");
  r.expect("ROOT");
  r.joint(-1);
  r.expect("MOTION");
  r.expect("Frames:");
  r.bvh.frames = std::stoi(r.word());
  r.expect("Frame");
  r.expect("Time:");
  r.bvh.frame_time = r.number();
  const std::size_t n = static_cast<std::size_t>(r.bvh.frames) * r.bvh.channel_count;
  r.bvh.values.reserve(n);
  for (std::size_t i = 0; i < n; ++i) r.bvh.values.push_back(r.number());
  EXPECT_EQ(r.word(), "") << "values after the last frame";
  return r.bvh;
}

void bvh_pose(const Bvh& bvh, int f, BvhPose& pose) {
  const std::size_t n = bvh.joints.size();
  pose.position.assign(n, glm::dvec3(0.0));
  pose.end.assign(n, glm::dvec3(0.0));
  pose.rotation.assign(n, glm::dmat3(1.0));
  const double* v = bvh.values.data() + static_cast<std::size_t>(f) * bvh.channel_count;
  for (std::size_t j = 0; j < n; ++j) {
    const BvhJoint& joint = bvh.joints[j];
    glm::dvec3 t = joint.offset;
    glm::dmat3 local(1.0);
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const std::string& ch = joint.channels[c];
      const double x = v[joint.first_channel + static_cast<int>(c)];
      const int axis = ch[0] - 'X';
      if (ch.substr(1) == "position")
        t[axis] = x;
      else
        local = local * rotation(axis, x);
    }
    if (joint.parent < 0) {
      pose.position[j] = t;
      pose.rotation[j] = local;
    } else {
      const auto p = static_cast<std::size_t>(joint.parent);
      pose.position[j] = pose.position[p] + pose.rotation[p] * t;
      pose.rotation[j] = pose.rotation[p] * local;
    }
    pose.end[j] = pose.position[j] + pose.rotation[j] * joint.end_offset;
  }
}

}  // namespace glance::test
