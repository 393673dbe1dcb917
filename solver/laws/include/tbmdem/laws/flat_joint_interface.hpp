#pragma once
// The notional interface of a flat joint (Potyondy 2012, "A flat-jointed
// bonded-particle material for hard rock", ARMA 12-501): a disc of radius R in the
// contact plane, split into N_r rings × N_α sectors of equal angle. Element k is the
// annular sector between radii R·a/N_r and R·(a+1)/N_r and angles 2π·b/N_α and
// 2π·(b+1)/N_α (k = a·N_α + b); its forces act at its centroid. Kept for R = 1: a
// pair scales the centroids by R and the areas by R².

#include <cstdint>
#include <vector>

namespace tbmdem::dem {

class FlatJointInterface {
 public:
  static constexpr int kMinRadial = 1, kMaxRadial = 3;
  static constexpr int kMinAround = 3, kMaxAround = 8;
  static constexpr int kMaxElements = kMaxRadial * kMaxAround;

  /// N_r in [1, 3], N_α in [3, 8] (checked by the law's validate).
  FlatJointInterface(int radial, int around);

  int radial() const { return radial_; }
  int around() const { return around_; }
  int elements() const { return radial_ * around_; }
  /// Centroid of element k in the interface's frame (e1, e2), for R = 1.
  double centroid_x(int k) const { return x_[k]; }
  double centroid_y(int k) const { return y_[k]; }
  /// Area of element k over the disc's area π R².
  double area_fraction(int k) const { return fraction_[k]; }
  /// The element at the mirror image of k across the e1 axis (angle φ → −φ): where
  /// k's material sits once the pair's sides swap (n → −n, e2 → −e2).
  int mirrored(int k) const;

 private:
  int radial_, around_;
  std::vector<double> x_, y_, fraction_;
};

}  // namespace tbmdem::dem
