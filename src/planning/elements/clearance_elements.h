// SPDX-License-Identifier: BSD-3-Clause
// Internal: the keep-out constraints at each point: bases outside the static regions (Eq. 18)
// and the moving obstacles, cables clear of the furniture (beyond the paper).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "mcdpr/model/geometry.h"
#include "mcdpr/planning/keep_out_region.h"
#include "mcdpr/wrench/cable.h"
#include "point_layout.h"

namespace mcdpr::detail {

// A base outside every keep-out region (Eq. 18), one row per base and point: the soft minimum
// (sum_k rho_k^-Q)^(-1/Q) >= 1 of the regions' radii. It lies below min_k rho_k, so it is
// conservative, and equals it near a single region; one row instead of one per region keeps the
// KKT system small (IPOPT's cost per iteration grows with its rows).
template <PointLayout L>
struct ClearanceElement : PerPointBase<L> {
  using PerPointBase<L>::layout, PerPointBase<L>::Point, PerPointBase<L>::Base;
  static constexpr int kVars = 2;
  static constexpr double kSoftMinExponent = 16;    // Q
  std::vector<std::vector<KeepOutRegion>> regions;  // per base
  std::vector<double> lower;                        // per element: 1, or more for a margin
  int rows_per_element() const { return 1; }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 2; ++a) index[a] = layout.BaseVar(Point(e), Base(e), a);
  }
  void RowBounds(int e, int, double* lo, double* hi) const { *lo = lower[e], *hi = nlp::kInfinity; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    using std::pow;
    T sum = T(0.0);
    for (const KeepOutRegion& r : regions[Base(e)])
      sum = sum + pow(r.Radius(v[0], v[1]), -kSoftMinExponent);
    out[0] = pow(sum, -1.0 / kSoftMinExponent);
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": base " + std::to_string(Base(e) + 1) +
           " clear of every table and obstacle";
  }
};

// A base clear of every moving obstacle where the obstacle is at the point's time (beyond the
// paper): |b_j - c_m(t_q)|^2 / R^2 >= lower, R = r_m + the base's inflation. The centre c_m(t_q)
// is a constant of the row (the points' times are fixed), so a row is a quadratic in the base's
// position; one row per point, base and moving obstacle.
template <PointLayout L>
struct MovingClearanceElement {
  static constexpr int kVars = 2;
  L layout;
  std::vector<std::string> names;       // per obstacle
  std::vector<Eigen::Vector2d> center;  // per (point, obstacle): c_m(t_q)
  std::vector<double> radius;           // per (base, obstacle): R
  std::vector<double> lower;            // per element
  int obstacles() const { return static_cast<int>(names.size()); }
  int num_elements() const { return layout.num_points() * layout.bases() * obstacles(); }
  int rows_per_element() const { return 1; }
  int Point(int e) const { return e / (layout.bases() * obstacles()); }
  int Base(int e) const { return (e / obstacles()) % layout.bases(); }
  int Obstacle(int e) const { return e % obstacles(); }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 2; ++a) index[a] = layout.BaseVar(Point(e), Base(e), a);
  }
  void RowBounds(int e, int, double* lo, double* hi) const { *lo = lower[e], *hi = nlp::kInfinity; }
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    const Eigen::Vector2d& c = center[Point(e) * obstacles() + Obstacle(e)];
    const double r = radius[Base(e) * obstacles() + Obstacle(e)];
    const T dx = (v[0] - c.x()) * (1.0 / r), dy = (v[1] - c.y()) * (1.0 / r);
    out[0] = dx * dx + dy * dy;
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": base " + std::to_string(Base(e) + 1) +
           " clear of moving obstacle " + names[Obstacle(e)];
  }
};

// Cable j clear of every table and obstacle volume (beyond the paper, which only asks it of the
// bases; CASPR and WireX check it), one row per point and cable. Along the cable from the
// platform P to its exit point A, the part below a volume's top H is the first
// lambda_H = (H - P_z) / (A_z - P_z) of it; kSamples + 1 points spread over that part (lambda_H
// smoothed from above, so that they cover it) must each be outside the volume's footprint or
// above its top:  g = smooth max(rho(S_xy) - 1, (S_z - H) / a) >= 0, a the footprint's smaller
// semi-axis. The row is a soft minimum over volumes and samples, -log(sum exp(-k g)) / k, below
// the true minimum by at most log(terms) / k.
template <PointLayout L>
struct CableClearanceElement : PerPointBase<L> {
  using PerPointBase<L>::layout, PerPointBase<L>::Point, PerPointBase<L>::Base;
  static constexpr int kVars = 5;
  static constexpr int kSamples = 4;
  // A moving obstacle may be as tall as the cable (a person): 16 samples along a 2.5 m cable are
  // 16 cm apart, and a cable passing between two of them enters a 30 cm disc by under 1 cm.
  static constexpr int kMovingSamples = 16;
  static constexpr double kSharpness = 50;  // k
  static constexpr double kSmoothing = 1e-3;
  struct Volume {
    KeepOutRegion footprint;
    double height;
  };
  std::vector<Volume> volumes;
  // The moving obstacles where they are at each point's time: per (point, obstacle).
  std::vector<Volume> moving;
  int moving_per_point = 0;
  std::vector<double> exit_height;  // per base
  int rows_per_element() const { return 1; }
  void Variables(int e, int* index) const {
    for (int a = 0; a < 3; ++a) index[a] = layout.PlatformVar(Point(e), a);
    for (int a = 0; a < 2; ++a) index[3 + a] = layout.BaseVar(Point(e), Base(e), a);
  }
  void RowBounds(int, int, double* lo, double* hi) const { *lo = 0, *hi = nlp::kInfinity; }
  // The terms of the soft minimum, volume by volume and sample by sample; `wanted` (one flag per
  // term, or null: all) leaves the others out of the result.
  template <class T>
  std::vector<T> Terms(int e, const T* v, const std::vector<char>* wanted) const {
    using std::sqrt;
    const double az = exit_height[Base(e)];
    const T dx = v[3] - v[0], dy = v[4] - v[1], dz = T(az) - v[2];
    std::vector<T> g;
    int term = 0;
    auto clear_of = [&](const Volume& f, int samples) {
      if (wanted && std::none_of(wanted->begin() + term, wanted->begin() + term + samples + 1,
                                 [](char w) { return w != 0; })) {
        term += samples + 1;
        return;
      }
      // The smooth upper bound 0.5 (c + sqrt(c^2 + eps^2)) of max(c, 0).
      const T c = (T(f.height) - v[2]) / dz;
      T lambda = 0.5 * (c + sqrt(c * c + kSmoothing * kSmoothing));
      if (f.height >= az) {
        // A volume as tall as the exit point (a person) covers the whole cable: the samples stop
        // at A (a smooth min(lambda, 1)), not past it.
        const T over = lambda - 1.0;
        lambda = 0.5 * (lambda + 1.0 - sqrt(over * over + kSmoothing * kSmoothing));
      }
      const double scale = f.footprint.semi_axes.minCoeff();
      for (int m = 0; m <= samples; ++m, ++term) {
        if (wanted && !(*wanted)[term]) continue;
        const T at = lambda * (static_cast<double>(m) / samples);
        const T x = v[0] + at * dx, y = v[1] + at * dy, z = v[2] + at * dz;
        // (rho^q - 1) / q: the sign of rho - 1 and its slope at the boundary, smooth everywhere.
        const T outside = (f.footprint.RadiusPower(x, y) - 1.0) * (1.0 / f.footprint.exponent);
        const T above = (z - f.height) * (1.0 / scale);
        const T d = outside - above;
        g.push_back(0.5 * (outside + above + sqrt(d * d + kSmoothing * kSmoothing) - kSmoothing));
      }
    };
    for (const Volume& f : volumes) clear_of(f, kSamples);
    for (int m = 0; m < moving_per_point; ++m)
      clear_of(moving[Point(e) * moving_per_point + m], kMovingSamples);
    return g;
  }
  // A term with k (g - min g) above this weighs under e^-50 = 2e-22 in the soft minimum: leaving
  // it out changes neither the value nor any derivative in double precision, so derivatives are
  // taken of the terms near the minimum only.
  static constexpr double kNegligible = 50;
  template <class T>
  void Evaluate(int e, const T* v, T* out) const {
    using std::exp;
    using std::log;
    std::vector<T> g;
    if constexpr (std::is_same_v<T, double>) {
      g = Terms(e, v, nullptr);
    } else {
      std::array<double, kVars> plain;
      for (int k = 0; k < kVars; ++k) plain[k] = ad::Value(v[k]);
      const std::vector<double> values = Terms(e, plain.data(), nullptr);
      const double least = *std::min_element(values.begin(), values.end());
      std::vector<char> wanted(values.size());
      for (std::size_t t = 0; t < values.size(); ++t) {
        wanted[t] = kSharpness * (values[t] - least) <= kNegligible;
      }
      g = Terms(e, v, &wanted);
    }
    // Shifted by the smallest term, which leaves the value and its derivatives as they are and
    // keeps exp from underflowing to a zero sum.
    const T low = *std::min_element(
        g.begin(), g.end(), [](const T& a, const T& b) { return ad::Value(a) < ad::Value(b); });
    T sum = T(0.0);
    for (const T& t : g) sum = sum + exp((t - low) * (-kSharpness));
    out[0] = low - log(sum) * (1.0 / kSharpness);
  }
  std::string Label(int e, int) const {
    return layout.PointName(Point(e)) + ": cable " + std::to_string(Base(e) + 1) +
           " clear of every table and obstacle" +
           (moving_per_point ? ", moving ones included" : "");
  }
};

}  // namespace mcdpr::detail
