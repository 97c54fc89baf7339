/// @file kinect/image.hpp
/// A small image type over Eigen arrays and the binary-image operations the IR marker tracker
/// needs: 16-bit IR normalisation to [0, 1], thresholding, 3x3 erosion and dilation, and
/// 8-connected components with area, bounding box, plain and intensity-weighted centroids and
/// roundness, all restricted to a rectangle so that a tracker can look only where it searches.
///
/// Pixel (u, v) is column u, row v; (0, 0) is the top-left pixel and its centre has
/// coordinates (0, 0) (the camera convention of camera.hpp).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "gaitkin/error.hpp"

namespace gaitkin {

/// A row-major image of `T`: `pixels(v, u)` is column u of row v.
template <typename T>
struct Image {
  Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> pixels;

  Image() = default;
  /// A width x height image filled with `fill`.
  Image(int width, int height, T fill = T{}) : pixels(height, width) { pixels.setConstant(fill); }
  /// Number of columns.
  int width() const noexcept { return static_cast<int>(pixels.cols()); }
  /// Number of rows.
  int height() const noexcept { return static_cast<int>(pixels.rows()); }
  /// True when (u, v) is inside the image.
  bool contains(int u, int v) const noexcept {
    return u >= 0 && v >= 0 && u < width() && v < height();
  }
  /// Pixel at column u, row v (unchecked).
  T& operator()(int u, int v) { return pixels(v, u); }
  /// Pixel at column u, row v (unchecked).
  const T& operator()(int u, int v) const { return pixels(v, u); }
  /// Resizes (contents undefined) unless the size already matches.
  void resize(int width, int height) {
    if (this->width() != width || this->height() != height) pixels.resize(height, width);
  }
};

/// 16-bit image (Kinect IR and depth).
using ImageU16 = Image<std::uint16_t>;
/// Single-precision image (normalised IR).
using ImageF = Image<float>;
/// Binary mask (0 or 1).
using Mask = Image<std::uint8_t>;

/// A rectangle of pixels [u0, u1) x [v0, v1).
struct PixelRect {
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  /// True when it holds no pixel.
  bool empty() const noexcept { return u1 <= u0 || v1 <= v0; }
  /// Number of pixels.
  long area() const noexcept { return empty() ? 0 : long(u1 - u0) * long(v1 - v0); }
  /// The part inside a width x height image.
  PixelRect clipped(int width, int height) const noexcept {
    return {std::max(u0, 0), std::max(v0, 0), std::min(u1, width), std::min(v1, height)};
  }
  /// True when the two share a pixel.
  bool overlaps(const PixelRect& o) const noexcept {
    return !empty() && !o.empty() && u0 < o.u1 && o.u0 < u1 && v0 < o.v1 && o.v0 < v1;
  }
  /// The smallest rectangle holding both.
  PixelRect united(const PixelRect& o) const noexcept {
    return {std::min(u0, o.u0), std::min(v0, o.v0), std::max(u1, o.u1), std::max(v1, o.v1)};
  }
};

/// The whole image as a rectangle.
template <typename T>
PixelRect full_rect(const Image<T>& im) {
  return {0, 0, im.width(), im.height()};
}

/// Normalises 16-bit IR to [0, 1] inside `roi`: out = min(in / white, 1). `white` is the raw
/// value that counts as full brightness (65535: the whole 16-bit range, as the thesis's alpha
/// is defined). `out` must have the size of `in`.
inline void normalize_ir(const ImageU16& in, ImageF& out, PixelRect roi, float white = 65535.0f) {
  roi = roi.clipped(in.width(), in.height());
  const float scale = 1.0f / white;
  for (int v = roi.v0; v < roi.v1; ++v)
    for (int u = roi.u0; u < roi.u1; ++u) out(u, v) = std::min(float(in(u, v)) * scale, 1.0f);
}

/// mask = (image > alpha) inside `roi` (the thesis's alpha > 0.5 on the normalised IR image).
inline void threshold(const ImageF& image, float alpha, Mask& mask, PixelRect roi) {
  roi = roi.clipped(image.width(), image.height());
  for (int v = roi.v0; v < roi.v1; ++v)
    for (int u = roi.u0; u < roi.u1; ++u) mask(u, v) = image(u, v) > alpha ? 1 : 0;
}

/// Binary erosion (3x3 square) of `in` into `out` inside `roi`; pixels outside the image or
/// the roi count as background.
inline void erode3x3(const Mask& in, Mask& out, PixelRect roi) {
  roi = roi.clipped(in.width(), in.height());
  for (int v = roi.v0; v < roi.v1; ++v)
    for (int u = roi.u0; u < roi.u1; ++u) {
      std::uint8_t m = 1;
      for (int dv = -1; dv <= 1 && m; ++dv)
        for (int du = -1; du <= 1 && m; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < roi.u0 || vv < roi.v0 || uu >= roi.u1 || vv >= roi.v1 || !in(uu, vv)) m = 0;
        }
      out(u, v) = m;
    }
}

/// Binary dilation (3x3 square) of `in` into `out` inside `roi`.
inline void dilate3x3(const Mask& in, Mask& out, PixelRect roi) {
  roi = roi.clipped(in.width(), in.height());
  for (int v = roi.v0; v < roi.v1; ++v)
    for (int u = roi.u0; u < roi.u1; ++u) {
      std::uint8_t m = 0;
      for (int dv = -1; dv <= 1 && !m; ++dv)
        for (int du = -1; du <= 1 && !m; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu >= roi.u0 && vv >= roi.v0 && uu < roi.u1 && vv < roi.v1 && in(uu, vv)) m = 1;
        }
      out(u, v) = m;
    }
}

/// A connected component of a mask.
struct Blob {
  int area = 0;                       ///< pixels
  PixelRect bbox;                     ///< bounding box [u0, u1) x [v0, v1)
  Eigen::Vector2d centroid;           ///< mean pixel centre
  Eigen::Vector2d centroid_weighted;  ///< intensity-weighted mean pixel centre
  double intensity_sum = 0.0;         ///< sum of the normalised intensity
  double peak = 0.0;                  ///< brightest pixel
  double roundness = 1.0;             ///< sqrt(minor / major) of the second moments, in [0, 1]
  /// Radius of a disk of the same area (px).
  double equivalent_radius() const { return std::sqrt(area / 3.14159265358979323846); }
};

/// What a blob must be to count as a marker.
struct BlobFilter {
  int min_area = 1;            ///< px; removes single-pixel specks when 2
  int max_area = 2000;         ///< px
  double min_roundness = 0.0;  ///< 0 accepts any shape
  /// True when `b` passes.
  bool accepts(const Blob& b) const {
    return b.area >= min_area && b.area <= max_area && b.roundness >= min_roundness;
  }
};

/// 8-connected components with a reusable workspace (no allocation once warmed up).
class BlobDetector {
 public:
  /// Appends to `out` the 8-connected components of `mask` inside `roi` that `filter`
  /// accepts; the intensity image gives the weighted centroid and the peak. Components are
  /// cut at the roi's border.
  void find(const Mask& mask, const ImageF& intensity, PixelRect roi, const BlobFilter& filter,
            std::vector<Blob>& out) {
    roi = roi.clipped(mask.width(), mask.height());
    if (roi.empty()) return;
    visited_.resize(mask.width(), mask.height());
    for (int v = roi.v0; v < roi.v1; ++v)
      for (int u = roi.u0; u < roi.u1; ++u) visited_(u, v) = 0;
    for (int v = roi.v0; v < roi.v1; ++v)
      for (int u = roi.u0; u < roi.u1; ++u) {
        if (!mask(u, v) || visited_(u, v)) continue;
        Blob b = flood(mask, intensity, roi, u, v);
        if (filter.accepts(b)) out.push_back(b);
      }
  }

 private:
  Blob flood(const Mask& mask, const ImageF& intensity, const PixelRect& roi, int u0, int v0) {
    stack_.clear();
    stack_.push_back({u0, v0});
    visited_(u0, v0) = 1;
    double n = 0, su = 0, sv = 0, suu = 0, svv = 0, suv = 0, w = 0, wu = 0, wv = 0, peak = 0;
    PixelRect box{u0, v0, u0 + 1, v0 + 1};
    while (!stack_.empty()) {
      const auto [u, v] = stack_.back();
      stack_.pop_back();
      const double I = intensity(u, v);
      n += 1;
      su += u;
      sv += v;
      suu += double(u) * u;
      svv += double(v) * v;
      suv += double(u) * v;
      w += I;
      wu += I * u;
      wv += I * v;
      peak = std::max(peak, I);
      box = box.united({u, v, u + 1, v + 1});
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < roi.u0 || vv < roi.v0 || uu >= roi.u1 || vv >= roi.v1) continue;
          if (!mask(uu, vv) || visited_(uu, vv)) continue;
          visited_(uu, vv) = 1;
          stack_.push_back({uu, vv});
        }
    }
    Blob b;
    b.area = static_cast<int>(n);
    b.bbox = box;
    b.centroid = Eigen::Vector2d(su / n, sv / n);
    b.centroid_weighted = w > 0 ? Eigen::Vector2d(wu / w, wv / w) : b.centroid;
    b.intensity_sum = w;
    b.peak = peak;
    // Second central moments plus the 1/12 of a unit pixel, so that one pixel is round.
    const double cuu = suu / n - b.centroid.x() * b.centroid.x() + 1.0 / 12.0;
    const double cvv = svv / n - b.centroid.y() * b.centroid.y() + 1.0 / 12.0;
    const double cuv = suv / n - b.centroid.x() * b.centroid.y();
    const double mean = 0.5 * (cuu + cvv);
    const double d = std::sqrt(std::max(0.0, 0.25 * (cuu - cvv) * (cuu - cvv) + cuv * cuv));
    b.roundness = mean + d > 0 ? std::sqrt(std::max(0.0, mean - d) / (mean + d)) : 1.0;
    return b;
  }

  struct P {
    int u, v;
  };
  Mask visited_;
  std::vector<P> stack_;
};

}  // namespace gaitkin
