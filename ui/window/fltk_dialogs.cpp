#include <FL/Fl_Native_File_Chooser.H>
#include <FL/fl_ask.H>

#include "ui/app/dialogs.h"

namespace glance::ui {

Dialogs fltk_dialogs() {
  fl_message_title_default("Glance");  // every question and alert is titled "Glance"
  Dialogs d;
  d.alert = [](const std::string& message) { fl_alert("%s", message.c_str()); };
  d.confirm = [](const std::string& question) {
    // fl_choice returns the index of the button pressed: 0 "No", 1 "Yes".
    return fl_choice("%s", "No", "Yes", nullptr, question.c_str()) == 1;
  };
  d.choose_file = [](const std::string& title, const std::string& pattern, bool save) {
    Fl_Native_File_Chooser chooser;
    chooser.title(title.c_str());
    chooser.filter(pattern.c_str());
    // Overwrites are confirmed by the viewer itself (which also refuses inputs).
    chooser.type(save ? Fl_Native_File_Chooser::BROWSE_SAVE_FILE
                      : Fl_Native_File_Chooser::BROWSE_FILE);
    if (chooser.show() != 0 || !chooser.filename()) return std::string();
    return std::string(chooser.filename());
  };
  d.ask_text = [](const std::string& question,
                  const std::string& initial) -> std::optional<std::string> {
    const char* answer = fl_input("%s", initial.c_str(), question.c_str());
    if (!answer) return std::nullopt;
    return std::string(answer);
  };
  return d;
}

}  // namespace glance::ui
