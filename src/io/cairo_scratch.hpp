// Private helper of the io pictures: text measured on a 1 x 1 scratch surface, before the
// picture's own size is known (a canvas as wide as its legend needs).
#pragma once

#include <cairo.h>

#include <utility>

namespace proxnav::io {

/// `measure(cr)` on a cairo context of a throw-away 1 x 1 surface; returns what it returns.
template <class F>
auto on_scratch_surface(F&& measure) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
  cairo_t* cr = cairo_create(surface);
  auto result = std::forward<F>(measure)(cr);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return result;
}

}  // namespace proxnav::io
