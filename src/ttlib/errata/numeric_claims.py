r"""The numeric checks of :mod:`ttlib.errata`: statements about the whole admissible set (the
atlas discussion of Fig. 3 and the final remarks), decided with :mod:`ttlib.atlas` in double
precision and with rolling simulations."""
from __future__ import annotations

from .evaluation import claim


# --------------------------------------------------------------------------- the atlas (Fig. 3)
# These statements are about the whole admissible set; they are decided numerically with
# ttlib.atlas (double precision) and rolling simulations, for the default top and a fixed set
# of other tops.

def _atlas_tops():
    from ..top import DEFAULT_TOP, TippeTop
    m, R = 0.05, 0.03
    others = [TippeTop.from_ratios(m=m, R=R, alpha=a, beta=b, gamma=g)
              for a, b, g in ((0.1, 1.5, 0.95), (0.5, 3.0, 1.2), (0.8, 2.0, 0.6))]
    return [DEFAULT_TOP] + others


def _atlas_plane(top, n=7):
    import numpy as np
    s = np.sqrt(top.I3 * top.mgR)
    D, lam = np.meshgrid(np.linspace(-3, 3, n) * s, np.linspace(-2, 2, n) * s)
    return D.ravel(), lam.ravel()


def check_atlas_surface_precessions():
    r"""Simulations started on the minimal surface (theta_dot = 0 at theta_min) keep theta constant.

    Used by the record ``atlas-surface-precessions``.

    Returns
    -------
    Evidence
    """
    import numpy as np
    from .. import atlas, separation
    from ..simulation import simulate
    worst, n = 0.0, 0
    for top in _atlas_tops():
        D, lam = (x[::3] for x in _atlas_plane(top, 3))     # three points of the plane per top
        E, th = atlas.minimal_surface(top, D, lam)
        for Dk, lk, Ek, tk in zip(D, lam, E, th):
            if tk in (0.0, np.pi):
                continue
            y0 = separation.state_from_integrals(top, Dk, lk, Ek, tk)
            y0[3] = 0.0
            tr = simulate(top, y0, np.linspace(0.0, 20 * np.sqrt(top.R / top.g), 200))
            worst, n = max(worst, float(np.ptp(tr.theta))), n + 1
    return claim(worst < 1e-8, None, n, f"largest variation of theta over 20 sqrt(R/g) from a point of the "
                 f"minimal surface: {worst:.1e} rad (rolling simulations, DOP853 at 1e-13)")


def check_atlas_lines_e_h():
    r"""Is every vertical rotation a point of the minimal surface?

    Used by the record ``atlas-lines-e-h``.

    Returns
    -------
    Evidence
    """
    import numpy as np
    from .. import atlas
    printed, corrected, n, parts = True, True, 0, []
    for top in _atlas_tops():
        lc = atlas.pole_threshold(top, -1)
        lam = np.array([0.25, 0.5, 0.9, 1.1, 2.0, 4.0]) * lc
        for pole in (1, -1):
            vr = atlas.vertical_rotations(top, pole, np.concatenate([lam, -lam]))
            E_min, _ = atlas.minimal_surface(top, vr.D, vr.lam)
            on = np.isclose(E_min, vr.E, rtol=1e-12, atol=0)
            printed &= bool(np.all(on))
            expect = np.ones_like(on) if pole == 1 else np.abs(vr.lam) >= lc
            corrected &= bool(np.array_equal(on, expect))
            n += on.size
        parts.append(f"{abs(atlas.vertical_rotations(top, -1, lc).omega3):.4g}")
    return claim(printed, corrected, n,
                 "theta = 0: on the surface for every spin; theta = pi: only for |lambda| >= lambda_c "
                 f"(|omega3_c| = {', '.join(parts)} rad/s for the four tops); below it V(pi) > E_min")


def check_atlas_above():
    r"""Generic triples above the surface are nutations with waves, cusps or loops.

    Used by the record ``atlas-above``.

    Returns
    -------
    Evidence
    """
    import numpy as np
    from .. import atlas
    kinds, n = set(), 0
    for top in _atlas_tops():
        D, lam = _atlas_plane(top)
        E_min, _ = atlas.minimal_surface(top, D, lam)
        for f in (0.05, 0.3, 1.0):
            c = atlas.classify(top, D, lam, E_min + f * top.mgR)
            generic = c.family == "generic"
            kinds |= set(c.kind[generic])
            n += int(generic.sum())
    return claim(kinds <= {"waves", "cusps", "loops"}, None, n,
                 f"kinds found at generic triples above the surface: {sorted(kinds)}; on the half-planes "
                 "D = r lambda above V(pole) (not generic) the axis passes through the vertical instead")


def check_atlas_f_g():
    r"""Above D = 0: spherical-pendulum type (phi_dot of one sign); above D = lambda = 0: planar.

    Used by the record ``atlas-f-g``.

    Returns
    -------
    Evidence
    """
    import numpy as np
    from .. import atlas
    ok, n = True, 0
    for top in _atlas_tops():
        s = np.sqrt(top.I3 * top.mgR)
        lam = np.array([-2, -0.5, 0.5, 2]) * s
        E_min, _ = atlas.minimal_surface(top, 0.0, lam)
        c = atlas.classify(top, 0.0, lam, E_min + 0.2 * top.mgR)
        ok &= bool(np.all(c.kind == "waves") and np.all(c.family == "D = 0"))
        g = atlas.classify(top, 0.0, 0.0, top.mgR * np.array([1.0, 1.2, 2.0]))
        ok &= bool(np.all(g.kind == "planar") and np.all(g.family == "D = lambda = 0"))
        n += lam.size + 3
    return claim(ok, None, n, "classify: D = 0 above the surface gives waves of the family D = 0; "
                 "D = lambda = 0 gives the planar kind at every energy above mgR(1 - alpha)")


def check_list_f_iii_loops():
    r"""Which turning circle do the loops touch?

    Used by the record ``list-f-iii-loops``.

    Returns
    -------
    Evidence
    """
    import numpy as np
    from .. import atlas
    at, n = set(), 0
    for top in _atlas_tops():
        D, lam = _atlas_plane(top, 9)
        cs = atlas.cusp_surface(top, D, lam)
        E_min, _ = atlas.minimal_surface(top, D, lam)
        ok = cs.exists & (cs.E > E_min)
        c = atlas.classify(top, D[ok], lam[ok], cs.E[ok] + 0.5 * (cs.E[ok] - E_min[ok]))
        loops = c.kind == "loops"
        at |= set(c.at[loops])
        n += int(loops.sum())
    return claim(at == {"theta1"}, at == {"theta2"}, n,
                 f"classify above the cusp surface: loops at {sorted(at)} (the circle where phi_dot runs "
                 "against the net precession per period, atlas.net_precession)")


def check_final_stationary():
    r"""Among the rolling precessions and vertical spins, the contact force is vertical only for the
    vertical spins and the tumbling motions (centre of mass at rest).

    Used by the record ``final-stationary``.

    Returns
    -------
    Evidence
    """
    import numpy as np
    from .. import friction, special, stability
    ok, n = True, 0
    for top in _atlas_tops():
        for th0 in (0.6, 1.2, 2.0):
            tumble = abs(stability.tumbling_phi_dot(top, th0))
            rates = tumble * np.array([0.5, 0.9, 1.0, 1.1, 2.0])
            for sgn in (1, -1):
                for pd in sgn * rates:
                    try:
                        w3 = special.precession_omega3(top, th0, pd)
                    except ValueError:
                        continue
                    mu = float(friction.precession_friction_need(top, th0, pd, w3))
                    is_tumbling = np.isclose(abs(pd), tumble, rtol=1e-12) and np.isclose(
                        w3, -pd * (top.alpha - np.cos(th0)), rtol=1e-9)
                    ok &= (mu < 1e-12) == bool(is_tumbling)
                    n += 1
        for pole in (1, -1):
            ok &= float(friction.friction_need(top, *_vertical_triple(top, pole)).mu_need) < 1e-12
            n += 1
    return claim(ok, None, n, "mu_need = |F_t|/F_n of the steady precessions vanishes exactly at the tumbling "
                 "rate, and at the vertical spins; every other precession needs friction")


def _vertical_triple(top, pole):
    from .. import special
    y = special.vertical_rotation(top, 60.0, pole)
    from ..integrals import integrals
    return integrals(top, y[0], y[3], y[4], y[5])
