// The per-frame gaze path allocates nothing: global operator new is counted while a solver
// steps through a real clip with eight moving objects. (This file replaces the global
// operator new/delete of the test executable, except under AddressSanitizer; they forward to
// malloc/free.)

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "core/gaze/solver_factory.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_track.h"
#include "tests/core/support/shared_data.h"

// AddressSanitizer owns operator new (and pairs it with its own delete): counting is done only
// in builds without it.
#if !defined(__SANITIZE_ADDRESS__)
#define GLANCE_COUNT_NEW 1
namespace {
std::atomic<long> g_allocations{0};
}

// Not inlined, so that GCC does not pair an inlined free() with a visible `new` expression
// (-Wmismatched-new-delete in sanitizer builds).
[[gnu::noinline]] void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace glance {
namespace {

TEST(GazeAllocation, SteppingTheThesisModelAllocatesNothing) {
  auto s = load_asf(test::shared_path("mocap/135-martialArts.asf"));
  ASSERT_TRUE(s);
  auto m = load_amc(test::shared_path("mocap/135_06-martialArts.amc"), *s);
  ASSERT_TRUE(m);
  auto head = build_head_frame(*s, GazeParams{});
  ASSERT_TRUE(head);
  Environment env;
  for (int o = 0; o < 8; ++o) {
    EnvironmentObject obj;
    obj.name = "o";
    obj.name += std::to_string(o);  // (GCC 12 -Wrestrict misfires on "o" + std::string)
    for (int f = 0; f < m->frame_count(); f += 25) {
      const double a = 0.02 * f + o;
      obj.keys.push_back(
          {m->frame_numbers[f], {25 * std::cos(a), 10.0 + 2 * o, 25 * std::sin(a)}, 1.0 + o});
    }
    env.objects.push_back(obj);
  }
  const EnvironmentTrack objects = sample_environment(env, m->frame_numbers, 120.0);
  auto solver = make_gaze_solver(*s, *head, GazeParams{}, m->angle_scale());
  ASSERT_TRUE(solver);
  GazeFrame g;
  int fixated = 0;
#ifdef GLANCE_COUNT_NEW
  const long before = g_allocations.load();
#endif
  (*solver)->reset();
  for (int f = 0; f < m->frame_count(); ++f) {
    (*solver)->step(m->frame(f), objects.frame(f), g);
    fixated += g.state == GazeState::fixated;
  }
#ifdef GLANCE_COUNT_NEW
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  {
    std::vector<int> probe(3);  // the counter does see allocations
    EXPECT_EQ(probe.size(), 3u);
  }
  EXPECT_EQ(g_allocations.load() - after, 1);
#endif
  EXPECT_GT(fixated, 100);  // the fixated path (head rewrite, eyes) ran too
  EXPECT_LT(fixated, m->frame_count());
}

// Resampling one object in place (an editor dragging it) allocates nothing either.
TEST(GazeAllocation, ResamplingOneObjectInPlaceAllocatesNothing) {
  Environment env;
  EnvironmentObject obj;
  obj.name = "moving";
  for (int f = 1; f <= 3000; f += 7) obj.keys.push_back({f, {0.01 * f, 1.0, -0.02 * f}, 1.0});
  env.objects.push_back(obj);
  obj.name = "carried";
  obj.keys.clear();
  obj.attachment = EnvironmentAttachment{};
  env.objects.push_back(obj);
  std::vector<int> numbers(3000);
  for (int f = 0; f < 3000; ++f) numbers[f] = f + 1;
  EnvironmentTrack track = sample_environment(env, numbers, 120.0);
  env.objects[0].keys[10].position.y = 5.0;
#ifdef GLANCE_COUNT_NEW
  const long before = g_allocations.load();
#endif
  sample_environment_object(env, 0, numbers, 120.0, track);
  sample_environment_object(env, 1, numbers, 120.0, track);
  fill_object_velocity(track, 0, numbers, 120.0);
#ifdef GLANCE_COUNT_NEW
  EXPECT_EQ(g_allocations.load() - before, 0);
#endif
  EXPECT_EQ(track.frame(70).position[0].y, 5.0);  // AMC frame 71 is key 10's
}

}  // namespace
}  // namespace glance
