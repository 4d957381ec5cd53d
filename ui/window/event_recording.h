#pragma once
// Mouse events of the viewport as text, so that a real drag can be recorded once
// (glance --record-events) and replayed as often as wanted (glance --benchmark-drag, tests):
//   # comment
//   frame <n>                              the frame shown (0-based) from here on
//   <push|drag|release|move> <x> <y> [ctrl] [shift] [alt]
// x and y are viewport pixels from its top-left corner; the button is the left one.

#include <string>
#include <string_view>
#include <vector>

#include "core/util/error.h"

namespace glance::ui {

class MainWindow;

struct RecordedEvent {
  int event = 0;  // FL_PUSH, FL_DRAG, FL_RELEASE or FL_MOVE
  int x = 0, y = 0;
  int state = 0;  // FL_CTRL, FL_SHIFT, FL_ALT
  int frame = 0;  // the frame shown when it came
};

struct EventRecording {
  std::vector<RecordedEvent> events;
};

// One event line (no newline; its frame goes on a "frame" line of its own).
std::string format_event(const RecordedEvent& e);
// Parses a recording; fails with file:line on an unknown word or a bad number.
Expected<EventRecording> parse_event_recording(std::string_view text, const std::string& file);

// Delivers `e` to the window through Fl::handle(), as the X event loop would (the left button
// held for push and drag).
void replay_event(MainWindow& win, const RecordedEvent& e);

}  // namespace glance::ui
