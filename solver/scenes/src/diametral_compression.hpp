#pragma once
// Closed-form elastic field of a disc under diametral compression (plane stress;
// Flamant's solution superposed, Frocht 1948; Jaeger & Cook §10.5): radius R,
// thickness t, opposite point loads P at (0, ±R) in the x–z plane, compression
// positive in P, tension positive in σ. Per unit load P and unit modulus E:
//   σx = −2/(πt)·[x²(R−z)/r1⁴ + x²(R+z)/r2⁴ − 1/(2R)],
//   σz = −2/(πt)·[(R−z)³/r1⁴ + (R+z)³/r2⁴ − 1/(2R)],
// r1, r2 the distances from (0, R) and (0, −R). At the centre σx = 2P/(πDt),
// σz = −6P/(πDt). Used to read Young's modulus off the Brazilian set-up.

namespace tbmdem::dem {

class DiametralCompression {
 public:
  DiametralCompression(double radius, double thickness) : radius_(radius), thickness_(thickness) {}

  /// σx and σz per unit load at (x, z), 1/m².
  void unit_stress(double x, double z, double& sigma_x, double& sigma_z) const;

  /// ∫₀ˣ σx(s, z) ds and ∫₀ˣ σz(s, z) ds per unit load, 1/m: the horizontal
  /// displacement is u_x(x, z) = (P/E)·(Ix − ν·Iz) (u_x = 0 on the loaded diameter).
  void unit_displacement_integrals(double x, double z, double& integral_x, double& integral_z) const;

 private:
  double radius_, thickness_;
};

}  // namespace tbmdem::dem
