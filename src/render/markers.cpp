#include "markers.hpp"

#include "canvas.hpp"

namespace keypose::render_detail {

Rgb keypose_colour(KeyposeKind kind) {
  switch (kind) {
    case KeyposeKind::maximum: return okabe_ito::vermillion;
    case KeyposeKind::minimum: return okabe_ito::blue;
    case KeyposeKind::key: break;
  }
  return okabe_ito::reddish_purple;
}

void draw_keypose_marker(cairo_t* cr, double x, double y, KeyposeKind kind, double size) {
  const double s = size;
  cairo_new_path(cr);
  switch (kind) {
    case KeyposeKind::maximum:  // apex up; the centroid sits on (x, y)
      cairo_move_to(cr, x, y - 1.2 * s);
      cairo_line_to(cr, x + s, y + 0.6 * s);
      cairo_line_to(cr, x - s, y + 0.6 * s);
      break;
    case KeyposeKind::minimum:
      cairo_move_to(cr, x, y + 1.2 * s);
      cairo_line_to(cr, x + s, y - 0.6 * s);
      cairo_line_to(cr, x - s, y - 0.6 * s);
      break;
    case KeyposeKind::key:
      cairo_move_to(cr, x, y - 1.1 * s);
      cairo_line_to(cr, x + 0.85 * s, y);
      cairo_line_to(cr, x, y + 1.1 * s);
      cairo_line_to(cr, x - 0.85 * s, y);
      break;
  }
  cairo_close_path(cr);
  set_colour(cr, keypose_colour(kind));
  cairo_fill_preserve(cr);
  set_colour(cr, greys::white);
  cairo_set_line_width(cr, 1.2);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_stroke(cr);
}

}  // namespace keypose::render_detail
