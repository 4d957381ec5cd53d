#pragma once
// Paths of the bundled demo scene, for the viewer and scene-builder tests.

#include <string>

namespace glance::test {

inline std::string demo(const char* name) {
  return std::string(GLANCE_SOURCE_DIR) + "/assets/demo/" + name;
}
inline std::string demo_asf() { return demo("glance-demo.asf"); }
inline std::string demo_amc() { return demo("stick-swing.amc"); }
inline std::string demo_env() { return demo("stick-ball.environment"); }

}  // namespace glance::test
