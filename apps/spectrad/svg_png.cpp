#include "svg_png.h"

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <memory>

#include "cli_common.h"
#include "spectrad/error.h"

namespace spectrad::cli {

void write_svg_as_png(const std::string& path, const std::string& svg, bool force, double scale) {
  GError* err = nullptr;
  std::unique_ptr<RsvgHandle, void (*)(gpointer)> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &err), g_object_unref);
  if (!handle) {
    const std::string why = err ? err->message : "unknown";
    if (err) g_error_free(err);
    throw Error("plot: librsvg could not read the SVG: " + why);
  }
  gdouble w = 0.0, h = 0.0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &w, &h) || !(w > 0.0 && h > 0.0))
    throw Error("plot: the SVG has no size in pixels");
  const int W = static_cast<int>(std::ceil(w * scale)), H = static_cast<int>(std::ceil(h * scale));
  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H), cairo_surface_destroy);
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);  // an opaque white page, as the SVG is shown
  cairo_paint(cr.get());
  const RsvgRectangle viewport{0.0, 0.0, static_cast<double>(W), static_cast<double>(H)};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &err)) {
    const std::string why = err ? err->message : "unknown";
    if (err) g_error_free(err);
    throw Error("plot: librsvg could not render the SVG: " + why);
  }
  std::string png;
  const auto status = cairo_surface_write_to_png_stream(
      surface.get(),
      [](void* closure, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  if (status != CAIRO_STATUS_SUCCESS) throw Error(std::string("plot: cairo: ") + cairo_status_to_string(status));
  write_file_atomically(path, png, force);
}

}  // namespace spectrad::cli
