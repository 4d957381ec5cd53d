#pragma once
// The viewer's colours and the FLTK scheme, set once so every panel matches.

#include <FL/Enumerations.H>

class Fl_Button;

namespace glance::ui::theme {

inline constexpr Fl_Color panel = 0x2b2e3400;  // panels and bars (FLTK RGB: 0xRRGGBB00)
inline constexpr Fl_Color field = 0x3a3e4600;  // sliders, inputs, buttons
inline constexpr Fl_Color text = 0xdfe3ea00;   // light grey text
inline constexpr Fl_Color dim_text = 0x9aa3b000;
inline constexpr Fl_Color accent = 0xf2c94c00;  // the gaze yellow

// Sets the scheme and the default background/foreground colours (call before show()).
void apply();

// A push button in the panels' colours, with a tooltip (the widget belongs to the current
// group, as FLTK widgets do).
Fl_Button* button(int x, int y, int w, int h, const char* label, const char* tip,
                  int label_size = 13);

}  // namespace glance::ui::theme
