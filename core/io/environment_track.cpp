#include "core/io/environment_track.h"

#include <cassert>
#include <limits>

namespace glance {

EnvironmentTrack empty_environment_track(int frame_count) {
  EnvironmentTrack t;
  t.frame_count = frame_count;
  return t;
}

EnvironmentTrack sample_environment(const Environment& env, const std::vector<int>& frame_numbers,
                                    double fps) {
  EnvironmentTrack t;
  const int nf = static_cast<int>(frame_numbers.size());
  const int no = static_cast<int>(env.objects.size());
  t.object_count = no;
  t.frame_count = nf;
  const size_t cells = static_cast<size_t>(nf) * static_cast<size_t>(no);
  t.position.assign(cells, glm::dvec3(0.0));
  t.radius.assign(cells, 0.0);
  t.velocity.assign(cells, glm::dvec3(0.0));
  t.present.assign(cells, 0);
  t.names.reserve(env.objects.size());
  for (int o = 0; o < no; ++o) {
    t.names.push_back(env.objects[o].name);
    sample_environment_object(env, o, frame_numbers, fps, t);
  }
  return t;
}

void sample_environment_object(const Environment& env, int o, const std::vector<int>& frame_numbers,
                               double fps, EnvironmentTrack& t) {
  const int nf = t.frame_count;
  const int no = t.object_count;
  assert(o >= 0 && o < no && no == static_cast<int>(env.objects.size()));
  assert(nf == static_cast<int>(frame_numbers.size()));
  for (int f = 0; f < nf; ++f) {
    const size_t at = static_cast<size_t>(f) * no + o;
    t.position[at] = glm::dvec3(0.0);
    t.radius[at] = 0.0;
    t.velocity[at] = glm::dvec3(0.0);
    t.present[at] = 0;
  }
  const EnvironmentObject& obj = env.objects[o];
  const auto& keys = obj.keys;
  if (obj.attached() || keys.empty()) return;
  if (keys.size() == 1) {
    // Listed once: a static object, there on every frame, at rest.
    for (int f = 0; f < nf; ++f) {
      const size_t at = static_cast<size_t>(f) * no + o;
      t.position[at] = keys[0].position;
      t.radius[at] = keys[0].radius;
      t.present[at] = 1;
    }
    return;
  }
  // Clip frame numbers normally ascend: walk the keys with a cursor, and search again only
  // when a number goes backwards.
  size_t k = 0;
  int last = std::numeric_limits<int>::min();
  for (int f = 0; f < nf; ++f) {
    const int num = frame_numbers[f];
    if (num < keys.front().frame || num > keys.back().frame) continue;
    if (num < last) k = 0;
    last = num;
    while (keys[k].frame < num) ++k;  // first key at or after `num`; exists as num <= last key
    const size_t at = static_cast<size_t>(f) * no + o;
    if (keys[k].frame == num) {
      t.position[at] = keys[k].position;
      t.radius[at] = keys[k].radius;
    } else {
      const EnvironmentKey& b = keys[k];
      const EnvironmentKey& a = keys[k - 1];
      const double s = double(num - a.frame) / double(b.frame - a.frame);
      t.position[at] = a.position + s * (b.position - a.position);
      t.radius[at] = a.radius + s * (b.radius - a.radius);
    }
    t.present[at] = 1;
  }
  fill_object_velocity(t, o, frame_numbers, fps);
}

void fill_object_velocity(EnvironmentTrack& t, int o, const std::vector<int>& frame_numbers,
                          double fps) {
  const int nf = t.frame_count;
  const int no = t.object_count;
  assert(o >= 0 && o < no && nf == static_cast<int>(frame_numbers.size()));
  for (int f = 0; f < nf; ++f) {
    const size_t at = static_cast<size_t>(f) * no + o;
    t.velocity[at] = glm::dvec3(0.0);
    if (!t.present[at]) continue;
    const bool prev = f > 0 && t.present[at - no];
    const bool next = f + 1 < nf && t.present[at + no];
    const int f0 = prev ? f - 1 : f;
    const int f1 = next ? f + 1 : f;
    const int dn = frame_numbers[f1] - frame_numbers[f0];
    if (f0 == f1 || dn == 0) continue;
    const glm::dvec3 dp =
        t.position[static_cast<size_t>(f1) * no + o] - t.position[static_cast<size_t>(f0) * no + o];
    t.velocity[at] = dp * (fps / double(dn));
  }
}

}  // namespace glance
