#include "ui/app/scene_picking.h"

#include <algorithm>

namespace glance::ui {

PickHit pick(const FrameCache& frames, const render::Ray& ray, PickWhat what) {
  PickHit best;
  auto consider = [&](double t, PickHit::Kind kind) {
    if (best.kind != PickHit::Kind::none && t >= best.t) return false;
    best.kind = kind;
    best.t = t;
    best.point = ray.at(t);
    return true;
  };
  if (what.objects && frames.count() > 0)
    for (const scene::ObjectView& o : frames.view(0).objects)
      if (auto t = render::ray_sphere(ray, o.center + frames.offset(0), o.radius))
        if (consider(*t, PickHit::Kind::object)) best.object = o.index;
  if (what.bones) {
    // Twice the drawn radius: bones are thin on screen.
    const double radius = 2.0 * frames.draw_scale().bone_radius;
    for (int v = 0; v < frames.count(); ++v) {
      const scene::FrameView& view = frames.view(v);
      const glm::dvec3 offset = frames.offset(v);
      for (std::size_t b = 0; b < view.pose.start.size(); ++b)
        if (auto t = render::ray_capsule(ray, view.pose.start[b] + offset,
                                         view.pose.end[b] + offset, radius))
          if (consider(*t, PickHit::Kind::bone)) best.bone = {view.character, static_cast<int>(b)};
    }
  }
  if (what.ground && best.kind == PickHit::Kind::none)
    if (auto t = render::ray_ground(ray)) consider(*t, PickHit::Kind::ground);
  return best;
}

}  // namespace glance::ui
