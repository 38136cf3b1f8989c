#include "widgets/camera/camera_images.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dojo::widgets {
namespace {

// Key colours of the depth map at t = 0, 0.25, 0.5, 0.75, 1 (viridis' published anchor values).
constexpr std::array<std::array<double, 3>, 5> kDepthStops = {{{0.267, 0.005, 0.329},
                                                               {0.229, 0.322, 0.546},
                                                               {0.128, 0.567, 0.551},
                                                               {0.369, 0.789, 0.383},
                                                               {0.993, 0.906, 0.144}}};

bool sized(const core::CameraFrame& frame, std::size_t perPixel, std::size_t have) {
  return frame.width > 0 && frame.height > 0 &&
         have >= perPixel * static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height);
}

}  // namespace

QColor depthColor(double t) {
  // Linear interpolation between the two stops around t.
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0);
  const double scaled = t * static_cast<double>(kDepthStops.size() - 1);
  const auto low = std::min<std::size_t>(static_cast<std::size_t>(scaled), kDepthStops.size() - 2);
  const double f = scaled - static_cast<double>(low);
  const auto& a = kDepthStops[low];
  const auto& b = kDepthStops[low + 1];
  return QColor::fromRgbF(static_cast<float>(a[0] + f * (b[0] - a[0])), static_cast<float>(a[1] + f * (b[1] - a[1])),
                          static_cast<float>(a[2] + f * (b[2] - a[2])));
}

QColor maskColor(int index) {
  if (index < 0) return QColor(0, 0, 0);
  // Hues 137.5° apart, so consecutive drawables never look alike.
  const double hue = std::fmod(static_cast<double>(index) * 0.381966, 1.0);
  return QColor::fromHsvF(static_cast<float>(hue), 0.7f, 0.95f);
}

QImage depthImage(const core::CameraFrame& frame) {
  if (!sized(frame, 1, frame.depth.size())) return {};
  QImage image(frame.width, frame.height, QImage::Format_RGB32);
  const double range = std::max(1e-9, static_cast<double>(frame.farPlane - frame.nearPlane));
  for (int y = 0; y < frame.height; ++y) {
    auto* row = reinterpret_cast<QRgb*>(image.scanLine(y));
    for (int x = 0; x < frame.width; ++x) {
      const float d = frame.depth[static_cast<std::size_t>(y * frame.width + x)];
      row[x] = !std::isfinite(d) || d >= frame.farPlane
                   ? qRgb(0, 0, 0)
                   : depthColor((static_cast<double>(d) - frame.nearPlane) / range).rgb();
    }
  }
  return image;
}

QImage rgbImage(const core::CameraFrame& frame) {
  if (!sized(frame, 3, frame.rgb.size())) return {};
  QImage image(frame.width, frame.height, QImage::Format_RGB32);
  for (int y = 0; y < frame.height; ++y) {
    auto* row = reinterpret_cast<QRgb*>(image.scanLine(y));
    const std::uint8_t* p = frame.rgb.data() + static_cast<std::size_t>(3 * y * frame.width);
    for (int x = 0; x < frame.width; ++x) row[x] = qRgb(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
  }
  return image;
}

QImage maskImage(const core::CameraFrame& frame) {
  if (!sized(frame, 1, frame.mask.size())) return {};
  QImage image(frame.width, frame.height, QImage::Format_RGB32);
  for (int y = 0; y < frame.height; ++y) {
    auto* row = reinterpret_cast<QRgb*>(image.scanLine(y));
    for (int x = 0; x < frame.width; ++x)
      row[x] = maskColor(frame.mask[static_cast<std::size_t>(y * frame.width + x)]).rgb();
  }
  return image;
}

QImage depthLegend(int width, int height) {
  QImage image(std::max(1, width), std::max(1, height), QImage::Format_RGB32);
  for (int x = 0; x < image.width(); ++x) {
    const QRgb c = depthColor(image.width() > 1 ? static_cast<double>(x) / (image.width() - 1) : 0.0).rgb();
    for (int y = 0; y < image.height(); ++y) image.setPixel(x, y, c);
  }
  return image;
}

}  // namespace dojo::widgets
