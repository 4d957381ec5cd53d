#pragma once
// The warnings log: a window listing what the loaded files warn about, one "file:line:
// message" per row (View > Warnings; the status bar shows how many there are).

#include <string>
#include <vector>

#include <FL/Fl_Browser.H>
#include <FL/Fl_Double_Window.H>

namespace glance::ui {

class WarningsWindow : public Fl_Double_Window {
 public:
  WarningsWindow();
  // Lists `warnings` ("No warnings." when there are none).
  void show_warnings(const std::vector<std::string>& warnings);
  Fl_Browser* list() { return list_; }

 private:
  Fl_Browser* list_ = nullptr;
};

}  // namespace glance::ui
