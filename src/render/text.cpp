#include "text.hpp"

#include <string>
#include <vector>

#include "canvas.hpp"

namespace keypose::render_detail {

namespace {

struct Run {
  std::string text;
  bool superscript = false;
};

std::vector<Run> split_runs(std::string_view text) {
  std::vector<Run> runs;
  while (!text.empty()) {
    const std::size_t open = text.find("^{");
    const std::size_t close = open == std::string_view::npos ? open : text.find('}', open);
    if (close == std::string_view::npos) {
      runs.push_back({std::string(text), false});
      break;
    }
    if (open > 0) runs.push_back({std::string(text.substr(0, open)), false});
    runs.push_back({std::string(text.substr(open + 2, close - open - 2)), true});
    text.remove_prefix(close + 1);
  }
  return runs;
}

constexpr double superscript_scale = 0.7;

void select(cairo_t* cr, Font font, bool superscript) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         font.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, superscript ? font.size * superscript_scale : font.size);
}

double run_width(cairo_t* cr, const Run& run, Font font) {
  select(cr, font, run.superscript);
  cairo_text_extents_t e;
  cairo_text_extents(cr, run.text.c_str(), &e);
  return e.x_advance;
}

}  // namespace

void apply_text_options(cairo_t* cr) {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

TextMeasure::TextMeasure()
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1)), cr_(cairo_create(surface_)) {
  apply_text_options(cr_);
}

TextMeasure::~TextMeasure() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

double text_width(cairo_t* cr, std::string_view text, Font font) {
  double w = 0;
  for (const Run& run : split_runs(text)) w += run_width(cr, run, font);
  return w;
}

void draw_text(cairo_t* cr, double x, double baseline, std::string_view text, Font font, Rgb colour, Align align) {
  const std::vector<Run> runs = split_runs(text);
  double width = 0;
  for (const Run& run : runs) width += run_width(cr, run, font);
  double pen = align == Align::left ? x : (align == Align::center ? x - width / 2 : x - width);
  set_colour(cr, colour);
  for (const Run& run : runs) {
    select(cr, font, run.superscript);
    cairo_move_to(cr, pen, run.superscript ? baseline - 0.4 * font.size : baseline);
    cairo_show_text(cr, run.text.c_str());
    pen += run_width(cr, run, font);
  }
  cairo_new_path(cr);
}

}  // namespace keypose::render_detail
