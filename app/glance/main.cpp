// glance: the desktop viewer and editor. Everything lives in ui/window.

#include "ui/window/app.h"

int main(int argc, char** argv) { return glance::ui::run_app(argc, argv); }
