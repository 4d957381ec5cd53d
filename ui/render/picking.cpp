#include "ui/render/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace glance::render {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The t of a line (not only t >= 0) inside a convex solid: from lo to hi, or empty.
struct Span {
  double lo = kInf;
  double hi = -kInf;

  bool empty() const { return !(lo <= hi); }
};

Span intersect(Span s, Span t) { return {std::max(s.lo, t.lo), std::min(s.hi, t.hi)}; }

// The smallest span holding both. For pieces of one convex solid whose spans overlap or touch
// (the line meets the solid in one span), that is the line's span through the whole solid.
Span merge(Span s, Span t) {
  if (s.empty()) return t;
  if (t.empty()) return s;
  return {std::min(s.lo, t.lo), std::max(s.hi, t.hi)};
}

// The t with |u + t v| <= r. The discriminant comes from the line's closest approach rather than
// b^2 - ac: for a small joint far from the eye those two terms agree in nearly every digit, and
// their difference would lose the hit's depth (or the hit itself) to cancellation.
Span within_radius(glm::dvec3 u, glm::dvec3 v, double r) {
  const double a = glm::dot(v, v);
  if (a == 0.0) return glm::dot(u, u) <= r * r ? Span{-kInf, kInf} : Span{};
  const double b = glm::dot(u, v);
  const glm::dvec3 closest = u - (b / a) * v;
  const double quarter_disc = a * (r * r - glm::dot(closest, closest));
  if (quarter_disc < 0.0) return {};
  const double half_width = std::sqrt(quarter_disc);
  return {(-b - half_width) / a, (-b + half_width) / a};
}

// The first t >= 0 on the solid's surface along the ray: where it enters, or where it leaves when
// it starts inside.
std::optional<double> first_hit(Span s) {
  if (s.empty() || s.hi < 0.0) return std::nullopt;
  return s.lo >= 0.0 ? s.lo : s.hi;
}

bool usable(const Ray& ray, double radius) {
  return glm::dot(ray.dir, ray.dir) > 0.0 && radius >= 0.0;
}

// t >= 0 where the ray meets the plane; none when parallel, behind the origin or normal is zero.
std::optional<double> plane_t(const Ray& ray, glm::dvec3 point, glm::dvec3 normal) {
  const double facing = glm::dot(ray.dir, normal);
  if (facing == 0.0) return std::nullopt;
  const double t = glm::dot(point - ray.origin, normal) / facing;
  if (!(t >= 0.0) || !std::isfinite(t)) return std::nullopt;
  return t;
}

}  // namespace

std::optional<double> ray_sphere(const Ray& ray, glm::dvec3 centre, double radius) {
  if (!usable(ray, radius)) return std::nullopt;
  return first_hit(within_radius(ray.origin - centre, ray.dir, radius));
}

std::optional<double> ray_capsule(const Ray& ray, glm::dvec3 a, glm::dvec3 b, double radius) {
  if (!usable(ray, radius)) return std::nullopt;
  // The capsule is the union of its two end spheres and the cylinder between them; it is convex,
  // so the line's span through it is the hull of the three pieces' spans.
  Span span = merge(within_radius(ray.origin - a, ray.dir, radius),
                    within_radius(ray.origin - b, ray.dir, radius));
  const glm::dvec3 axis = b - a;
  const double length2 = glm::dot(axis, axis);
  if (length2 > 0.0) {
    // Along the line, the position along the axis (0 at a, 1 at b) is s0 + t s1, and the offset
    // from the axis is w0 + t w1.
    const glm::dvec3 from_a = ray.origin - a;
    const double s0 = glm::dot(from_a, axis) / length2;
    const double s1 = glm::dot(ray.dir, axis) / length2;
    Span between;
    if (s1 == 0.0) {
      between = (s0 >= 0.0 && s0 <= 1.0) ? Span{-kInf, kInf} : Span{};
    } else {
      const double at_a = -s0 / s1;
      const double at_b = (1.0 - s0) / s1;
      between = {std::min(at_a, at_b), std::max(at_a, at_b)};
    }
    const Span cylinder =
        intersect(between, within_radius(from_a - s0 * axis, ray.dir - s1 * axis, radius));
    span = merge(span, cylinder);
  }
  return first_hit(span);
}

std::optional<double> ray_ground(const Ray& ray, double height, glm::dvec3 up) {
  return plane_t(ray, height * up, up);
}

std::optional<glm::dvec3> ray_plane(const Ray& ray, glm::dvec3 point, glm::dvec3 normal) {
  const std::optional<double> t = plane_t(ray, point, normal);
  if (!t) return std::nullopt;
  return ray.at(*t);
}

}  // namespace glance::render
