#pragma once
// The viewer's questions to the user, as replaceable functions: the window installs FLTK
// dialogs, tests install functions that record the message and answer without blocking.

#include <functional>
#include <optional>
#include <string>

namespace glance::ui {

struct Dialogs {
  // Shows an error; returns when the user has seen it.
  std::function<void(const std::string& message)> alert;
  // Asks a yes/no question; true means yes (go ahead).
  std::function<bool(const std::string& question)> confirm;
  // Asks for a file to open (save = false) or to write (save = true); "" when cancelled.
  std::function<std::string(const std::string& title, const std::string& pattern, bool save)>
      choose_file;
  // Asks for a line of text, starting from `initial`; nullopt when cancelled.
  std::function<std::optional<std::string>(const std::string& question, const std::string& initial)>
      ask_text;
};

// Dialogs built on fl_alert, fl_choice and Fl_Native_File_Chooser.
Dialogs fltk_dialogs();

}  // namespace glance::ui
