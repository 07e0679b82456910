# The LAMMPS disc's parameters for about N particles (README.md derives each one).
# usage: awk -v N=2029 -f params.awk
# prints: dx count yc c s00 dt kwall linkcut dtcrit
#   dx      sc lattice spacing whose disc holds the count nearest N (searched within +-2 %)
#   count   particles in that disc;  yc: disc centre, lowest particle 50 um clear of contact
#   c       PMB micromodulus of a one-layer (plane-strain) body matching K + G/3
#   s00     critical stretch = sphfrac's flaw activation strain (k V)^(-1/m) at V = dx^3
#   dt      0.8 x the Silling & Askari (2005) stable step dtcrit
#   kwall   fix wall/harmonic K giving sphfrac's plate spring (K + 4G/3) dx per particle
#   linkcut 1.5 dx, the cluster/atom cut-off (= sphfrac analyze's default link length)
BEGIN {
  R = 0.05; rho = 2300; K = 12.2e9; G = 2.67e9; k = 1e22 * 1e6; m = 9; gap = 50e-6; tend = 1e-3
  pi = atan2(0, -1)
  # smallest count difference over spacings near sqrt(pi R^2 / N)
  dx0 = sqrt(pi * R * R / N); best = -1
  for (f = 0.98; f <= 1.02; f += 0.0005) {
    d = dx0 * f; n = count(R / d)
    if (best < 0 || abs(n - N) < abs(best - N)) { best = n; dx = d }
  }
  M2 = K + G / 3                       # plane-strain areal bulk modulus lambda + mu
  delta = 3.0015 * dx
  c = 12 * M2 / (pi * dx * delta ^ 3)  # 2D PMB, layer thickness dx
  s00 = (k * dx ^ 3) ^ (-1 / m)        # sphfrac's activation strain (k per cm^3, V = dx^3)
  S = 0
  for (i = -3; i <= 3; i++) for (j = -3; j <= 3; j++) { r2 = i * i + j * j; if (r2 > 0 && sqrt(r2) <= 3.0015) S += 1 / sqrt(r2) }
  dtcrit = sqrt(2 * rho / (c * dx ^ 3 * S / dx))   # Silling & Askari (2005) eq. 30
  dt = 0.8 * dtcrit
  yc = int(R / dx + 1e-9) * dx + dx / 2 + gap
  kwall = (K + 4 * G / 3) / (2 * dx * dx)    # F/V = (K+4G/3) dx * overlap / dx^3 = 2 kwall overlap
  printf "%.9g %d %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", dx, best, yc, c, s00, dt, kwall, 1.5 * dx, dtcrit
}
function abs(x) { return x < 0 ? -x : x }
function count(r,   i, j, n, ri) { n = 0; ri = int(r) + 1; for (i = -ri; i <= ri; i++) for (j = -ri; j <= ri; j++) if (i * i + j * j <= r * r) n++; return n }
