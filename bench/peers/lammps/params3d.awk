# The 3D peer rock (a sandstone sphere, bench/peers/sphere.toml and sphere.in) at about N particles.
# usage: awk -v N=20000 -f params3d.awk
# prints: dx count yc c s00 dt kwall linkcut dtcrit yc_sphfrac
#   dx      spacing of both codes' cubic lattice: (4/3 pi R^3 / N)^(1/3)
#   count   particles of LAMMPS's sc lattice (a point at the centre) in the sphere
#   yc      LAMMPS sphere centre: its lowest particle 50 um clear of contact (as the disc)
#   c       PMB micromodulus in 3D, the LAMMPS manual's c = 18 K / (pi delta^4), delta = 3 dx
#   s00     critical stretch = sphfrac's flaw activation strain (k V)^(-1/m) at V = dx^3 (the disc's reading)
#   dt      0.8 x the Silling & Askari (2005) stable step dtcrit over the 3D bonds
#   kwall   fix wall/harmonic K giving sphfrac's plate spring (K + 4G/3) dx per particle
#   linkcut 1.5 dx
#   yc_sphfrac  sphfrac sphere centre with its lowest particle 50 um clear: sphfrac's cubic lattice
#           is centred (sim/geometry/lattice.cpp: offset dx/2 on an axis when round(2R/dx) is even)
BEGIN {
  R = 0.05; rho = 2300; K = 12.2e9; G = 2.67e9; k = 1e22 * 1e6; m = 9; gap = 50e-6
  pi = atan2(0, -1)
  dx = (4 / 3 * pi * R ^ 3 / N) ^ (1 / 3)
  delta = 3.0015 * dx
  c = 18 * K / (pi * delta ^ 4)
  s00 = (k * dx ^ 3) ^ (-1 / m)
  S = 0; n = 0; ri = int(R / dx) + 1
  for (i = -3; i <= 3; i++) for (j = -3; j <= 3; j++) for (l = -3; l <= 3; l++) {
    r2 = i * i + j * j + l * l; if (r2 > 0 && sqrt(r2) <= 3.0015) S += 1 / sqrt(r2)
  }
  for (i = -ri; i <= ri; i++) for (j = -ri; j <= ri; j++) for (l = -ri; l <= ri; l++)
    if ((i * i + j * j + l * l) * dx * dx <= R * R) n++
  dtcrit = sqrt(2 * rho / (c * dx ^ 3 * S / dx))
  dt = 0.8 * dtcrit
  yc = int(R / dx + 1e-9) * dx + dx / 2 + gap
  kwall = (K + 4 * G / 3) / (2 * dx * dx)
  # sphfrac: per axis offset phi (0 or 1/2); the lowest particle is the lowest lattice row whose
  # nearest point to the axis, at x^2 + z^2 = 2 (phi dx)^2, lies inside the sphere
  phi = (int(2 * R / dx + 0.5) % 2 == 0) ? 0.5 : 0
  for (j = -ri - 1; ; j++) { y = (j + phi) * dx; if (y * y + 2 * (phi * dx) ^ 2 < R * R * (1 - 1e-9)) break }
  yc_s = -y + dx / 2 + gap
  printf "%.9g %d %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", dx, n, yc, c, s00, dt, kwall, 1.5 * dx, dtcrit, yc_s
}
