#!/usr/bin/env python3
"""LAMMPS parameters that reproduce chute's settle-case laws (bench/README.md "Peers: LAMMPS").

Prints `-var NAME VALUE` pairs for bench/lammps/settle_*.in from the settle case's material
(R = 5 mm, rho = 2500 kg/m^3, E = 5 MPa, nu = 0.3, e = 0.3, mu = 0.5, mu_r = 0.3).

chute's Hertz (docs/dem/, LIGGGHTS' form): F_n = 4/3 E* a delta + gamma v_n with a = sqrt(R* delta)
and gamma = 2 sqrt(5/6) |beta| sqrt(2 E* a m*), beta = ln e / sqrt(ln^2 e + pi^2).
- LAMMPS `granular hertz/material ... damping tsuji`: the same elastic term, gamma = alpha
  sqrt(m* 4/3 E* a) with alpha = Tsuji's polynomial of the restitution given. So the same law
  when alpha = sqrt(5) |beta(e)|: the restitution LAMMPS is given (E_TSUJI) solves that.
  Mindlin: k_t = 8 G* a in both; LAMMPS' tangential damping is x_gamma_t times the normal one,
  chute's is sqrt(4 G*/E*) times it (XGT).
- LAMMPS `gran/hertz/history Kn Kt gamma_n gamma_t`: F = a (Kn delta + m* gamma_n v_n): the same
  elastic law with Kn = 4/3 E*, Kt = 8 G*, but a dashpot growing with a instead of sqrt(a), so
  gamma_n is matched to give e = 0.3 in a head-on collision at V_REF (the restitution then rises
  slowly at lower speeds, falls at higher ones); gamma_t = XGT gamma_n.
- LAMMPS `rolling sds k_roll gamma_roll mu_roll` against chute's EPSD2 (k_r = k_t R*^2 torque
  per radian, |M| <= mu_r R* F_n): LAMMPS' torque is R* times a rolling force of stiffness
  k_roll on R* times the angle, so k_roll = k_t at the dense bed's mean contact (the hydrostatic
  load at half depth) and mu_roll = mu_r; EPSD2 has no rolling dashpot, gamma_roll = 0.
"""
import math

E, NU, E_REST, MU, MU_R = 5.0e6, 0.3, 0.3, 0.5, 0.3
R, RHO, G = 0.005, 2500.0, 9.81
V_REF = 1.0  # [m/s], a typical relative speed of the collapse
BED_HEIGHT, SOLID_FRACTION = 0.22, 0.6

E_star = E / (2.0 * (1.0 - NU * NU))
G_star = E / (2.0 * (1.0 + NU)) / (2.0 * (2.0 - NU))
R_star = R / 2.0
m_star = 4.0 / 3.0 * math.pi * R ** 3 * RHO / 2.0
beta = math.log(E_REST) / math.sqrt(math.log(E_REST) ** 2 + math.pi ** 2)
alpha_needed = math.sqrt(5.0) * abs(beta)
xgt = math.sqrt(4.0 * G_star / E_star)


def tsuji_alpha(e):
    c = [1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218]
    return sum(ci * e ** i for i, ci in enumerate(c))


def bisect(f, lo, hi, n=200):
    flo = f(lo)
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


e_tsuji = bisect(lambda e: tsuji_alpha(e) - alpha_needed, 0.01, 0.99)


def restitution_classic(gamma_n, v0, kn):
    # m* delta'' = -a (kn delta + m* gamma_n delta'), a = sqrt(R* delta); RK4 to separation.
    def acc(d, v):
        a = math.sqrt(R_star * max(d, 0.0))
        return -a * (kn * d + m_star * gamma_n * v) / m_star
    d, v = 0.0, v0
    t_c = 2.87 * (m_star ** 2 / (R_star * (kn * 0.75) ** 2 * v0)) ** 0.2
    h = t_c / 4000.0
    for _ in range(40000):
        k1d, k1v = v, acc(d, v)
        k2d, k2v = v + 0.5 * h * k1v, acc(d + 0.5 * h * k1d, v + 0.5 * h * k1v)
        k3d, k3v = v + 0.5 * h * k2v, acc(d + 0.5 * h * k2d, v + 0.5 * h * k2v)
        k4d, k4v = v + h * k3v, acc(d + h * k3d, v + h * k3v)
        d += h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d)
        v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if d <= 0.0:
            return -v / v0
    return 0.0  # over-damped: it does not come apart within ten contact times


kn = 4.0 / 3.0 * E_star
kt = 8.0 * G_star
gamma_n = math.exp(bisect(lambda lg: restitution_classic(math.exp(lg), V_REF, kn) - E_REST,
                          math.log(1.0), math.log(1.0e9), 60))

# EPSD2's stiffness at the dense bed's mean contact: hydrostatic pressure at half depth over a
# sphere's cross-section (about four contacts carry it).
p_half = SOLID_FRACTION * RHO * G * 0.5 * BED_HEIGHT
f_contact = p_half * math.pi * R * R / 4.0 * 4.0 / math.pi  # one (2R)^2 cell per contact
delta = (f_contact / (kn * math.sqrt(R_star))) ** (2.0 / 3.0)
k_roll = kt * math.sqrt(R_star * delta)

for name, value in [("E", E), ("NU", NU), ("MU", MU), ("MU_R", MU_R), ("E_TSUJI", e_tsuji),
                    ("XGT", xgt), ("KN", kn), ("KT", kt), ("GN", gamma_n), ("GT", xgt * gamma_n),
                    ("KROLL", k_roll)]:
    print(f"-var {name} {value:.9g}", end=" ")
print()
