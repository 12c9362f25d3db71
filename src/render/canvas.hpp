// Internal: one cairo drawing surface (PNG in memory, or SVG into a string) that is written
// to its file atomically when finished. Units are pixels (SVG: user units of 1 px).
#pragma once

#include <string>

#include <cairo.h>

#include "keypose/core/error.hpp"
#include "keypose/render/image_format.hpp"
#include "keypose/render/palette.hpp"
#include "text.hpp"

namespace keypose::render_detail {

class Canvas {
 public:
  /// A width x height canvas painted white. Sizes are rounded up to whole pixels.
  Canvas(ImageFormat format, double width, double height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  [[nodiscard]] cairo_t* cr() const { return cr_; }

  /// Finishes drawing and writes the picture to `path` atomically; an error leaves no file.
  /// Call once.
  [[nodiscard]] Status save(const std::string& path);

 private:
  ImageFormat format_;
  std::string svg_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

void set_colour(cairo_t* cr, Rgb colour, double alpha = 1.0);

/// A chart written to `path` (PNG or SVG by its extension) in two passes: `lay_out(cr)` measures
/// its text on a scratch surface and returns a layout whose `frame` has the picture's width and
/// height, then `draw(cr, layout)` draws it on a canvas of that size.
template <class LayOut, class Draw>
Status render_laid_out(const std::string& path, LayOut lay_out, Draw draw) {
  Result<ImageFormat> format = image_format_for_path(path);
  if (!format) return std::move(format).error();
  const auto layout = [&] {
    TextMeasure measure;
    return lay_out(measure.cr());
  }();
  Canvas canvas(*format, layout.frame.width, layout.frame.height);
  draw(canvas.cr(), layout);
  return canvas.save(path);
}

}  // namespace keypose::render_detail
