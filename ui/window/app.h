#pragma once
// The `glance` program: command line, demo scene lookup, the main window and the benchmark
// mode. app/glance/main.cpp only calls run_app().

#include <string>
#include <vector>

namespace glance::ui {

// The bundled demo scene (skeleton, motion, environment), found next to the executable
// (<exe>/../../assets/demo, <exe>/../share/glance/demo) or in the source tree; empty when
// absent.
std::vector<std::string> demo_scene_files();

// Runs `glance [FILES...] [--benchmark-frames N] [--copies C] [--model M] [--fps F]
// [--print-status]
// [--width W --height H]`; returns the exit status (2 on bad usage).
int run_app(int argc, char** argv);

}  // namespace glance::ui
