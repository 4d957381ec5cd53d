#include "ui/window/theme.h"

#include <FL/Fl.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Tooltip.H>

namespace glance::ui::theme {

void apply() {
  Fl::scheme("gtk+");
  // A dark UI so the viewport's colours stand out; FL_BACKGROUND_COLOR and friends feed
  // every widget that does not set its own colour (menus, dialogs, file choosers).
  Fl::background(0x2b, 0x2e, 0x34);
  Fl::background2(0x3a, 0x3e, 0x46);
  Fl::foreground(0xdf, 0xe3, 0xea);
  Fl::set_color(FL_SELECTION_COLOR, 0x4a, 0x6f, 0xa5);
  Fl_Tooltip::color(0xf4f1de00);
  Fl_Tooltip::textcolor(FL_BLACK);
}

Fl_Button* button(int x, int y, int w, int h, const char* label, const char* tip, int label_size) {
  auto* b = new Fl_Button(x, y, w, h, label);
  b->labelsize(label_size);
  b->color(field);
  b->labelcolor(text);
  b->tooltip(tip);
  return b;
}

}  // namespace glance::ui::theme
