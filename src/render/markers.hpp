// Internal: the marker shapes of keyposes, shared by the curve plot and its legend.
#pragma once

#include <cairo.h>

#include "keypose/core/keypose.hpp"
#include "keypose/render/palette.hpp"

namespace keypose::render_detail {

/// Colour of a keypose kind: maxima vermillion, minima blue, plain keys reddish purple.
[[nodiscard]] Rgb keypose_colour(KeyposeKind kind);

/// A filled marker centred on (x, y) with a white rim: triangle up (maximum), triangle
/// down (minimum), diamond (key). `size` is the half width in pixels.
void draw_keypose_marker(cairo_t* cr, double x, double y, KeyposeKind kind, double size);

}  // namespace keypose::render_detail
