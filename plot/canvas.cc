#include "plot/canvas.h"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

namespace ukemi::plot {

namespace {

// The font: FreeType opens kPlotFontFile itself and cairo draws its outlines unhinted, with
// grey anti-aliasing and unhinted metrics. Matching "DejaVu Sans" through fontconfig (cairo's
// toy API) would make the pixels depend on the machine's fonts.conf (another match, hinting,
// sub-pixel settings), so a PNG would not be the same bytes on another machine.
struct Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  cairo_font_face_t* cairo = nullptr;
  cairo_font_options_t* options = nullptr;
};

/// Loaded once and kept for the process (cairo locks the face while it uses it).
const Font& PlotFont() {
  static const Font* font = [] {
    auto* f = new Font;
    if (FT_Init_FreeType(&f->library) != 0) {
      delete f;
      throw std::runtime_error("plot: cannot initialise FreeType");
    }
    if (FT_New_Face(f->library, kPlotFontFile, 0, &f->face) != 0) {
      FT_Done_FreeType(f->library);
      delete f;
      throw std::runtime_error(std::string("plot: cannot load the font ") + kPlotFontFile +
                               " (Debian package fonts-dejavu-core)");
    }
    f->cairo = cairo_ft_font_face_create_for_ft_face(f->face, FT_LOAD_NO_HINTING);
    f->options = cairo_font_options_create();
    cairo_font_options_set_antialias(f->options, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(f->options, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(f->options, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_subpixel_order(f->options, CAIRO_SUBPIXEL_ORDER_DEFAULT);
    return f;
  }();
  return *font;
}

/// The font at `size` px with an identity device transform, for measuring.
struct ScaledFont {
  explicit ScaledFont(double size) {
    const Font& f = PlotFont();
    cairo_matrix_t font_matrix, ctm;
    cairo_matrix_init_scale(&font_matrix, size, size);
    cairo_matrix_init_identity(&ctm);
    font = cairo_scaled_font_create(f.cairo, &font_matrix, &ctm, f.options);
    if (cairo_scaled_font_status(font) != CAIRO_STATUS_SUCCESS) {
      cairo_scaled_font_destroy(font);
      throw std::runtime_error("plot: cannot scale the font");
    }
  }
  ~ScaledFont() { cairo_scaled_font_destroy(font); }
  ScaledFont(const ScaledFont&) = delete;
  ScaledFont& operator=(const ScaledFont&) = delete;
  cairo_scaled_font_t* font = nullptr;
};

void SetColor(cairo_t* cr, Rgb c, double opacity = 1.0) {
  cairo_set_source_rgba(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, opacity);
}

void SetDash(cairo_t* cr, const std::vector<double>& dash) {
  cairo_set_dash(cr, dash.empty() ? nullptr : dash.data(), static_cast<int>(dash.size()), 0.0);
}

}  // namespace

double TextWidth(const std::string& text, double size) {
  ScaledFont f(size);
  cairo_text_extents_t e;
  cairo_scaled_font_text_extents(f.font, text.c_str(), &e);
  return e.x_advance;
}

FontMetrics Metrics(double size) {
  ScaledFont f(size);
  cairo_font_extents_t e;
  cairo_scaled_font_extents(f.font, &e);
  return {e.ascent, e.descent};
}

struct Canvas::Impl {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  int width = 0, height = 0;
};

Canvas::Canvas(int width, int height, Rgb background) : impl_(std::make_unique<Impl>()) {
  impl_->width = std::max(1, width);
  impl_->height = std::max(1, height);
  impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, impl_->width, impl_->height);
  impl_->cr = cairo_create(impl_->surface);
  if (cairo_status(impl_->cr) != CAIRO_STATUS_SUCCESS) {
    cairo_destroy(impl_->cr);
    cairo_surface_destroy(impl_->surface);
    throw std::runtime_error("plot: cannot create a " + std::to_string(width) + " x " +
                             std::to_string(height) + " cairo surface");
  }
  cairo_set_antialias(impl_->cr, CAIRO_ANTIALIAS_GRAY);
  cairo_set_line_join(impl_->cr, CAIRO_LINE_JOIN_ROUND);
  SetColor(impl_->cr, background);
  cairo_paint(impl_->cr);
}

Canvas::~Canvas() {
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
}

int Canvas::width() const { return impl_->width; }
int Canvas::height() const { return impl_->height; }

void Canvas::Clip(double x, double y, double w, double h) {
  cairo_reset_clip(impl_->cr);
  cairo_rectangle(impl_->cr, x, y, w, h);
  cairo_clip(impl_->cr);
}

void Canvas::ResetClip() { cairo_reset_clip(impl_->cr); }

void Canvas::Polyline(const std::vector<Point>& points, Rgb color, double width,
                      const std::vector<double>& dash, bool round_caps) {
  if (points.empty()) return;
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x, points[0].y);
  for (size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  if (points.size() == 1) cairo_close_path(cr);  // a dot (round caps)
  SetColor(cr, color);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, round_caps && dash.empty() ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  SetDash(cr, dash);
  cairo_stroke(cr);
  SetDash(cr, {});
}

void Canvas::Line(Point a, Point b, Rgb color, double width, const std::vector<double>& dash,
                  bool round_caps) {
  Polyline({a, b}, color, width, dash, round_caps);
}

void Canvas::FillRect(double x, double y, double w, double h, Rgb color, double opacity) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_rectangle(cr, x, y, w, h);
  SetColor(cr, color, opacity);
  cairo_fill(cr);
}

void Canvas::StrokeRect(double x, double y, double w, double h, Rgb color, double width) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_rectangle(cr, x, y, w, h);
  SetColor(cr, color);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void Canvas::FillPolygon(const std::vector<Point>& points, Rgb color) {
  if (points.size() < 3) return;
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x, points[0].y);
  for (size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  cairo_close_path(cr);
  SetColor(cr, color);
  cairo_fill(cr);
}

void Canvas::FillSector(Point c, double r0, double r1, double a0, double a1, Rgb color,
                        double outline, Rgb edge) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  // y is down on the image: an angle a counter-clockwise with y up is -a in cairo's frame.
  cairo_arc_negative(cr, c.x, c.y, r1, -a0, -a1);
  if (r0 > 0)
    cairo_arc(cr, c.x, c.y, r0, -a1, -a0);
  else
    cairo_line_to(cr, c.x, c.y);
  cairo_close_path(cr);
  SetColor(cr, color);
  if (outline > 0) {
    cairo_fill_preserve(cr);
    SetColor(cr, edge);
    cairo_set_line_width(cr, outline);
    cairo_stroke(cr);
  } else {
    cairo_fill(cr);
  }
}

void Canvas::StrokeCircle(Point c, double r, Rgb color, double width,
                          const std::vector<double>& dash) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_arc(cr, c.x, c.y, r, 0, 2 * std::numbers::pi);
  SetColor(cr, color);
  cairo_set_line_width(cr, width);
  SetDash(cr, dash);
  cairo_stroke(cr);
  SetDash(cr, {});
}

void Canvas::Text(double x, double y, const std::string& text, double size, Rgb color, HAlign h,
                  VAlign v, double angle) {
  if (text.empty()) return;
  const Font& f = PlotFont();
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_set_font_face(cr, f.cairo);
  cairo_set_font_size(cr, size);
  cairo_set_font_options(cr, f.options);
  cairo_translate(cr, x, y);
  if (angle != 0.0) cairo_rotate(cr, -angle);
  cairo_text_extents_t te;
  cairo_text_extents(cr, text.c_str(), &te);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  const double dx = h == HAlign::kLeft     ? 0.0
                    : h == HAlign::kCenter ? -te.x_advance / 2
                                           : -te.x_advance;
  const double dy = v == VAlign::kTop      ? fe.ascent
                    : v == VAlign::kMiddle ? (fe.ascent - fe.descent) / 2
                    : v == VAlign::kBottom ? -fe.descent
                                           : 0.0;
  cairo_new_path(cr);
  cairo_move_to(cr, dx, dy);
  SetColor(cr, color);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

void Canvas::EditPixels(int x0, int y0, int x1, int y1,
                        const std::function<void(int x, int y, Rgb& color)>& edit) {
  cairo_surface_flush(impl_->surface);
  unsigned char* data = cairo_image_surface_get_data(impl_->surface);
  const int stride = cairo_image_surface_get_stride(impl_->surface);
  x0 = std::max(0, x0);
  y0 = std::max(0, y0);
  x1 = std::min(impl_->width - 1, x1);
  y1 = std::min(impl_->height - 1, y1);
  for (int y = y0; y <= y1; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = x0; x <= x1; ++x) {
      const std::uint32_t p = row[x];
      Rgb c{static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8),
            static_cast<std::uint8_t>(p)};
      const Rgb before = c;
      edit(x, y, c);
      if (c != before)
        row[x] = (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | std::uint32_t{c[2]};
    }
  }
  cairo_surface_mark_dirty(impl_->surface);
}

Image Canvas::ToImage() const {
  cairo_surface_flush(impl_->surface);
  const unsigned char* data = cairo_image_surface_get_data(impl_->surface);
  const int stride = cairo_image_surface_get_stride(impl_->surface);
  Image image(impl_->width, impl_->height, Rgb{0, 0, 0});
  for (int y = 0; y < impl_->height; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    std::uint8_t* out = image.at(0, y);
    for (int x = 0; x < impl_->width; ++x) {
      const std::uint32_t p = row[x];
      out[3 * x] = static_cast<std::uint8_t>(p >> 16);
      out[3 * x + 1] = static_cast<std::uint8_t>(p >> 8);
      out[3 * x + 2] = static_cast<std::uint8_t>(p);
    }
  }
  return image;
}

}  // namespace ukemi::plot
