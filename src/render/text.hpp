// Internal: labels with cairo's toy text API in DejaVu Sans (fonts-dejavu-core). A label may
// hold superscripts written "^{...}", e.g. "GV^{1/6}".
#pragma once

#include <string_view>

#include <cairo.h>

#include "keypose/render/palette.hpp"

namespace keypose::render_detail {

enum class Align { left, center, right };

struct Font {
  double size = 13;  ///< Pixels (em size).
  bool bold = false;
};

/// Advance width of `text` in pixels.
[[nodiscard]] double text_width(cairo_t* cr, std::string_view text, Font font);

/// Draws `text` with its baseline at y, aligned on x.
void draw_text(cairo_t* cr, double x, double baseline, std::string_view text, Font font, Rgb colour,
               Align align = Align::left);

/// Font options every context uses, so that a layout measured with TextMeasure matches
/// what a canvas draws (metrics unhinted on PNG and SVG alike).
void apply_text_options(cairo_t* cr);

/// A context for measuring text before any canvas exists (layouts are computed from it).
class TextMeasure {
 public:
  TextMeasure();
  ~TextMeasure();
  TextMeasure(const TextMeasure&) = delete;
  TextMeasure& operator=(const TextMeasure&) = delete;
  [[nodiscard]] cairo_t* cr() const { return cr_; }

 private:
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

/// The baseline that centres a line of `font` vertically on y.
[[nodiscard]] inline double centred_baseline(double y, Font font) { return y + 0.36 * font.size; }

}  // namespace keypose::render_detail
