#pragma once
// A synthetic "shear cell" with known continuum fields: a simple cubic lattice of
// spacing a in uniform shear u_x = gdot z, whose contacts carry a prescribed stress
// (sigma_xx = sigma_yy = sigma_zz = P, sigma_xz = tau): a z-contact carries
// (tau, 0, P) a^2, an x-contact (P, 0, tau) a^2, a y-contact (0, P, 0) a^2.
// The particle masses are made 1e6 times lighter than the material density says: the
// mean shear inside the kernel otherwise adds a kinetic stress rho gdot^2 <dz^2>_W
// (~1 % of P at I = 0.45) that would blur the prescribed stress. I uses the material
// density from /domain, so it is unaffected.
#include <cmath>

#include "synthetic_frames.hpp"

#include "dilatant/common/constants.hpp"

namespace dilatant::analysis::test {

struct LatticeCell {
  double diameter = 0.8e-3;
  double phi = 0.55;  // sets the spacing: phi = pi/6 (d/a)^3
  double gdot = 10.0;
  double pressure = 100.0;
  double shear_stress = 40.0;
  int nxy = 12;
  int nz = 40;
  double spacing() const { return diameter * std::cbrt(pi / 6.0 / phi); }
};

inline io::Domain lattice_domain(const LatticeCell& cell) {
  const double a = cell.spacing();
  return box_domain(cell.nxy * a, cell.nxy * a, cell.nz * a, {1, 1, 0});
}

// `scale` multiplies all forces: frames with different scales give nonzero standard errors.
inline io::Frame lattice_frame(const LatticeCell& cell, std::int64_t step, double scale = 1.0) {
  const double a = cell.spacing();
  const int n = cell.nxy;
  io::Frame f;
  f.step = step;
  f.time = static_cast<double>(step) * 1e-6;
  auto index = [n](int i, int j, int k) { return static_cast<std::int64_t>((k * n + j) * n + i); };
  for (int k = 0; k < cell.nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double z = (k + 0.5) * a;
        add_particle(f, {(i + 0.5) * a, (j + 0.5) * a, z}, {cell.gdot * z, 0.0, 0.0}, cell.diameter / 2, 2500.0e-6);
      }
  const double p = scale * cell.pressure * a * a, t = scale * cell.shear_stress * a * a;
  for (int k = 0; k < cell.nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        // Neighbours at +x and +y across the periodic boundary: branch -a e (x_i - x_j).
        add_contact(f, index(i, j, k), index((i + 1) % n, j, k), {-p, 0, -t}, {-a, 0, 0});
        add_contact(f, index(i, j, k), index(i, (j + 1) % n, k), {0, -p, 0}, {0, -a, 0});
        if (k > 0) add_contact(f, index(i, j, k), index(i, j, k - 1), {t, 0, p}, {0, 0, a});
      }
  return f;
}

inline void write_lattice_run(const std::string& path, const LatticeCell& cell, int frames) {
  io::RunMetadata meta;
  meta.scenario = "lattice_shear_cell";
  meta.domain = lattice_domain(cell);
  io::FrameWriter writer(path, meta);
  for (int k = 0; k < frames; ++k) writer.append(lattice_frame(cell, 1000 * k, 1.0 + 0.01 * (k - 1)));
}

}  // namespace dilatant::analysis::test
