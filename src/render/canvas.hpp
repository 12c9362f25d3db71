// Internal: one cairo drawing surface (PNG in memory, or SVG into a string) that is written
// to its file atomically when finished. Units are pixels (SVG: user units of 1 px).
#pragma once

#include <string>

#include <cairo.h>

#include "keypose/core/error.hpp"
#include "keypose/render/image_format.hpp"
#include "keypose/render/palette.hpp"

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

}  // namespace keypose::render_detail
