#include "ui/window/event_recording.h"

#include <cstdlib>
#include <sstream>

#include <FL/Fl.H>

#include "ui/window/main_window.h"

namespace glance::ui {

namespace {

struct Name {
  int event;
  const char* word;
};
constexpr Name kNames[] = {
    {FL_PUSH, "push"}, {FL_DRAG, "drag"}, {FL_RELEASE, "release"}, {FL_MOVE, "move"}};
struct Modifier {
  int state;
  const char* word;
};
constexpr Modifier kModifiers[] = {{FL_CTRL, "ctrl"}, {FL_SHIFT, "shift"}, {FL_ALT, "alt"}};

bool parse_int(const std::string& w, int& out) {
  char* end = nullptr;
  const long v = std::strtol(w.c_str(), &end, 10);
  if (w.empty() || *end || v < -100000 || v > 100000) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace

std::string format_event(const RecordedEvent& e) {
  std::string s;
  for (const Name& n : kNames)
    if (n.event == e.event) s = n.word;
  s += " " + std::to_string(e.x) + " " + std::to_string(e.y);
  for (const Modifier& m : kModifiers)
    if (e.state & m.state) s += std::string(" ") + m.word;
  return s;
}

Expected<EventRecording> parse_event_recording(std::string_view text, const std::string& file) {
  EventRecording rec;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_no = 0, frame = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.empty()) continue;
    if (w[0] == "frame") {
      if (w.size() != 2 || !parse_int(w[1], frame) || frame < 0)
        return Error{file, line_no, "expected 'frame <n>' with n >= 0"};
      continue;
    }
    RecordedEvent e;
    e.frame = frame;
    for (const Name& n : kNames)
      if (w[0] == n.word) e.event = n.event;
    if (e.event == 0)
      return Error{file, line_no,
                   "unknown event '" + w[0] +
                       "' (expected push, drag, release, "
                       "move or frame)"};
    if (w.size() < 3 || !parse_int(w[1], e.x) || !parse_int(w[2], e.y))
      return Error{file, line_no, "expected '" + w[0] + " <x> <y> [ctrl] [shift] [alt]'"};
    for (std::size_t i = 3; i < w.size(); ++i) {
      int state = 0;
      for (const Modifier& m : kModifiers)
        if (w[i] == m.word) state = m.state;
      if (!state) return Error{file, line_no, "unknown modifier '" + w[i] + "'"};
      e.state |= state;
    }
    rec.events.push_back(e);
  }
  return rec;
}

void replay_event(MainWindow& win, const RecordedEvent& e) {
  Fl::e_x = win.viewport()->x() + e.x;
  Fl::e_y = win.viewport()->y() + e.y;
  Fl::e_x_root = win.x_root() + Fl::e_x;
  Fl::e_y_root = win.y_root() + Fl::e_y;
  const bool held = e.event == FL_PUSH || e.event == FL_DRAG;
  Fl::e_state = e.state | (held ? FL_BUTTON1 : 0);
  Fl::e_keysym = FL_Button + FL_LEFT_MOUSE;
  Fl::e_is_click = 0;
  Fl::handle(e.event, &win);
}

}  // namespace glance::ui
