#include "widgets/grid_map_images.hpp"

#include "widgets/color_map.hpp"

namespace adit::widgets {
namespace {

template <class F>
QImage paint(const core::GridMap& map, QImage::Format format, F colourOf) {
  QImage img(map.width, map.height, format);
  for (int j = 0; j < map.height; ++j) {
    auto* line = reinterpret_cast<QRgb*>(img.scanLine(j));
    const int y = map.height - 1 - j;
    for (int x = 0; x < map.width; ++x) line[x] = colourOf(map.at(x, y));
  }
  return img;
}

}  // namespace

QImage occupancyImage(const core::GridMap& map) {
  const QRgb unknown = kUnknownCell.rgb();
  return paint(map, QImage::Format_RGB32, [unknown](std::int8_t v) {
    if (v < 0) return unknown;
    const int g = 255 - (255 * std::min<int>(v, 100) + 50) / 100;
    return qRgb(g, g, g);
  });
}

QImage probabilityImage(const core::GridMap& map) {
  return paint(map, QImage::Format_ARGB32, [](std::int8_t v) {
    if (v < 0) return qRgba(0, 0, 0, 0);
    const Rgb c = colorAt(ColorMapKind::Turbo, std::min<int>(v, 100) / 100.0);
    return qRgb(c.r, c.g, c.b);
  });
}

QImage overlayImage(const core::GridMap& map, const QColor& colour, int threshold) {
  const QRgb on = colour.rgba();
  return paint(map, QImage::Format_ARGB32,
               [on, threshold](std::int8_t v) { return v >= threshold ? on : qRgba(0, 0, 0, 0); });
}

QTransform imageToWorld(const core::GridMap& map) {
  const double r = map.resolution;
  // pixel (i, j) -> (ox + i r, oy + (H - j) r)
  return QTransform(r, 0, 0, -r, map.origin.x, map.origin.y + map.height * r);
}

}  // namespace adit::widgets
