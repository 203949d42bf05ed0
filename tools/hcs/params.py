"""The paper's gas: geometry, inertia and contact parameters (doc/physics_reference.rst)."""
import math

# Rubio-Largo et al. 2016, Sections 3-4.
PAPER_N = 32768
PAPER_L = 2.0                 # m
ETA = 0.045                   # packing fraction
DENSITY = 2600.0              # kg/m^3
KN = 2.8e6                    # N/m
VP = ETA * PAPER_L**3 / PAPER_N   # particle volume, same for every xi (1.098633e-5 m^3)


def rod_radius_length(vp, xi):
    """Cap radius r and cylinder length l of a spherocylinder of volume vp and aspect ratio
    xi = (l + 2r) / (2r)."""
    if xi < 1.0:
        raise ValueError(f"aspect ratio xi = {xi} must be >= 1")
    r = (vp / (math.pi * (2.0 * xi - 2.0 / 3.0))) ** (1.0 / 3.0)
    return r, 2.0 * r * (xi - 1.0)


def volume(r, l):
    return math.pi * r * r * l + 4.0 / 3.0 * math.pi * r**3


def inertia_parallel(rho, r, l):
    return rho * math.pi * r**4 * (0.5 * l + 8.0 * r / 15.0)


def inertia_perpendicular(rho, r, l):
    return rho * math.pi * (l**3 * r**2 / 12.0 + l**2 * r**3 / 3.0 + 0.75 * l * r**4
                            + 8.0 * r**5 / 15.0)


def box_length(n, vp=VP, eta=ETA):
    """Periodic cube edge that gives packing fraction eta for n particles of volume vp."""
    return (n * vp / eta) ** (1.0 / 3.0)


def contact_time(m_r, kn=KN, en=1.0):
    """Duration of a linear spring-dashpot contact (elastic limit for en = 1)."""
    if en >= 1.0:
        return math.pi * math.sqrt(m_r / kn)
    le = math.log(en)
    return math.pi * math.sqrt(m_r / kn) * math.sqrt(1.0 + le * le / math.pi**2)


def gamma_n(m_r, kn, en):
    """Normal damping (kg/s) giving restitution en for reduced mass m_r."""
    if en >= 1.0:
        return 0.0
    le = -math.log(en)
    return 2.0 * math.sqrt(kn * m_r) * le / math.sqrt(math.pi**2 + le * le)


class Gas:
    """One case of the study: n rods of aspect ratio xi at the paper's eta, V_p, density."""

    def __init__(self, n, xi, vp=VP, eta=ETA, density=DENSITY, kn=KN):
        self.n, self.xi, self.vp, self.eta, self.density, self.kn = n, xi, vp, eta, density, kn
        self.r, self.l = rod_radius_length(vp, xi)
        self.mass = density * vp
        self.i_par = inertia_parallel(density, self.r, self.l)
        self.i_perp = inertia_perpendicular(density, self.r, self.l)
        self.box = box_length(n, vp, eta)
        self.number_density = n / self.box**3
        # the sphere of the same volume (Enskog reference, paper Eq. 2)
        self.sphere_diameter = 2.0 * (3.0 * vp / (4.0 * math.pi)) ** (1.0 / 3.0)
        self.t_c = contact_time(self.mass / 2.0, kn)
        self.dt = self.t_c / 50.0

    def __repr__(self):
        return (f"Gas(n={self.n}, xi={self.xi}, r={self.r:.6e}, l={self.l:.6e}, "
                f"m={self.mass:.6e}, L={self.box:.6e})")
