#include "assets/generator/demo_environment.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <sstream>

#include "assets/generator/number_text.h"

namespace glance::demo {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Frames 1, 1 + step, ... and always `last`: sparse keys that the reader interpolates.
std::vector<int> key_frames(int first, int last, int step) {
  std::vector<int> frames;
  for (int f = first; f < last; f += step) frames.push_back(f);
  frames.push_back(last);
  return frames;
}

// A sphere rolling on the ground (centre one radius up) from `a` to `b` over frames
// [first, last], bowing sideways by `bow` units at the middle of its path.
void roll(std::vector<ObjectKey>& keys, std::string_view name, double size, int first, int last,
          glm::dvec3 a, glm::dvec3 b, double bow) {
  const glm::dvec3 along = b - a;
  const glm::dvec3 side = glm::dvec3(-along.z, 0.0, along.x) / std::hypot(along.x, along.z);
  for (int f : key_frames(first, last, 8)) {
    const double s = static_cast<double>(f - first) / (last - first);
    glm::dvec3 p = a + s * along + bow * std::sin(std::numbers::pi * s) * side;
    p.y = size;
    keys.push_back({f, name, p, size});
  }
}

// What a key line holds, for the files' headers.
constexpr const char* kKeyFormat = "frame name x y z size (world ASF units; size is the radius)";

// `comment`'s lines, then each of `formats`, as '#' lines.
std::string header_text(std::string_view comment, std::initializer_list<std::string_view> formats) {
  std::string out;
  std::istringstream lines{std::string(comment)};
  for (std::string line; std::getline(lines, line);) out += "# " + line + "\n";
  for (std::string_view f : formats) out.append("# ").append(f).append("\n");
  return out;
}

}  // namespace

Environment stick_ball_environment(const Skeleton& skeleton, int frame_count,
                                   std::string_view comment) {
  Environment env;
  env.header = header_text(comment, {"attach name bone dx dy dz size (from the bone's end, in its "
                                     "axis frame R*C, ASF units)",
                                     kKeyFormat});
  // R·C·offset = R·direction·kStickLength: the stick continues the hand, whatever its axis.
  const int hand = skeleton.find("rhand");
  EnvironmentAttachment stick;
  stick.bone = "rhand";
  stick.offset = kStickLength * (skeleton.axis_inverse(hand) * skeleton.direction(hand));
  stick.radius = 1.2;
  EnvironmentObject ball;
  ball.name = "ball";
  ball.attachment = stick;
  env.objects.push_back(std::move(ball));
  // Two still things in the room: a lamp high on the right, a pot on the floor to the left.
  auto still = [&](const char* name, const glm::dvec3& p, double r) {
    EnvironmentObject o;
    o.name = name;
    o.keys = {{1, p, r}, {frame_count, p, r}};
    env.objects.push_back(std::move(o));
  };
  still("lamp", {-26.0, 34.0, 42.0}, 3.0);
  still("pot", {20.0, 2.5, 32.0}, 2.5);
  return env;
}

std::vector<ObjectKey> bee_keys(const glm::dvec3& head, int frame_count) {
  std::vector<ObjectKey> keys;
  for (int f : key_frames(1, frame_count, 4)) {
    const double u = static_cast<double>(f - 1) / (frame_count - 1);
    const double w = kTwoPi * u;
    // One turn around the head per clip, lingering in front (the azimuth moves slowly near
    // zero and fast near pi) and zig-zagging while it is in front.
    const double front = 0.5 * (1.0 + std::cos(w));
    const double azimuth = w - 0.8 * std::sin(w) + 0.3 * front * std::sin(5.0 * w);
    const double radius = 16.0 + 5.0 * std::sin(3.0 * w + 0.5);
    const double height = -2.0 + 4.0 * std::sin(2.0 * w) + 1.5 * std::sin(7.0 * w);
    const glm::dvec3 p =
        head + glm::dvec3(radius * std::sin(azimuth), height, radius * std::cos(azimuth));
    keys.push_back({f, "bee", p, 0.3});
  }
  return keys;
}

std::vector<ObjectKey> rolling_sphere_keys(int frame_count) {
  std::vector<ObjectKey> keys;
  roll(keys, "sphere1", 4.0, 1, 500, {-170.0, 0.0, 45.0}, {170.0, 0.0, 45.0}, 6.0);
  roll(keys, "sphere2", 6.0, 120, frame_count, {180.0, 0.0, 85.0}, {-180.0, 0.0, 75.0}, -8.0);
  // This one rolls up towards the row, stops in front of it and stays.
  roll(keys, "sphere3", 3.5, 200, 560, {-30.0, 0.0, 220.0}, {10.0, 0.0, 22.0}, 10.0);
  keys.push_back({frame_count, "sphere3", {10.0, 3.5, 22.0}, 3.5});
  roll(keys, "sphere4", 2.5, 360, frame_count, {160.0, 0.0, 18.0}, {-160.0, 0.0, 28.0}, 4.0);
  return keys;
}

std::vector<ObjectKey> street_keys(int frame_count) {
  std::vector<ObjectKey> keys;
  // 900 units (51 m) in the clip, 150 units/s (30 km/h) on average, 40% slower at the
  // crossing: x(u) = 900 (u + 0.4 sin(2 pi u) / (2 pi)) - 450.
  for (int f : key_frames(1, frame_count, 6)) {
    const double u = static_cast<double>(f - 1) / (frame_count - 1);
    const double x = 900.0 * (u + 0.4 * std::sin(kTwoPi * u) / kTwoPi) - 450.0;
    keys.push_back({f, "car", {x, 20.0, -28.0}, 20.0});
  }
  return keys;
}

std::string environment_text(std::string_view comment, std::vector<ObjectKey> keys) {
  std::stable_sort(keys.begin(), keys.end(),
                   [](const ObjectKey& a, const ObjectKey& b) { return a.frame < b.frame; });
  std::ostringstream out;
  out << header_text(comment, {kKeyFormat});
  for (const ObjectKey& k : keys)
    out << k.frame << " " << k.name << " " << number_text(k.position.x, 4) << " "
        << number_text(k.position.y, 4) << " " << number_text(k.position.z, 4) << " "
        << number_text(k.size, 4) << "\n";
  return out.str();
}

}  // namespace glance::demo
