#include "ui/window/warnings_window.h"

#include "ui/window/theme.h"

namespace glance::ui {

WarningsWindow::WarningsWindow() : Fl_Double_Window(720, 260, "Glance warnings") {
  color(theme::panel);
  list_ = new Fl_Browser(8, 8, w() - 16, h() - 16);
  list_->format_char(0);  // messages are shown as they are, '@' included
  list_->textsize(12);
  list_->textfont(FL_COURIER);
  list_->color(theme::field);
  list_->textcolor(theme::text);
  end();
  resizable(list_);
}

void WarningsWindow::show_warnings(const std::vector<std::string>& warnings) {
  list_->clear();
  for (const std::string& w : warnings) list_->add(w.c_str());
  if (warnings.empty()) list_->add("No warnings.");
  show();
}

}  // namespace glance::ui
