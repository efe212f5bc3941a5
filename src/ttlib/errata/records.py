r"""The records of :mod:`ttlib.errata`: one :class:`Erratum` per displayed formula or claim of the paper.

Each record's ``check`` is a function of :mod:`ttlib.errata.motion_checks`,
:mod:`ttlib.errata.separation_checks` or :mod:`ttlib.errata.numeric_claims`,
which returns an :class:`ttlib.errata.evaluation.Evidence`.  The reference for
the exact checks is the independent Kane derivation (:mod:`ttlib.kane`, via
:mod:`ttlib.errata.evaluation`) evaluated at exact rational states; polynomial
claims are checked with exact polynomial arithmetic (sympy), the Lagrange top
with its Lagrangian.  The tests (``tests/test_errata.py``) and the appendix of
the book read this list.
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from .evaluation import Evidence
from .motion_checks import (  # noqa: F401 - the checks of the records
    check_acc,
    check_axis_equation,
    check_comp,
    check_contact_velocity,
    check_deriverouth,
    check_e1,
    check_energy,
    check_frame_components,
    check_frame_derivatives,
    check_inertia_inverse,
    check_intro_energy_rate,
    check_intro_jellett,
    check_jellett,
    check_newton_euler,
    check_normal_force,
    check_omega,
    check_omega_dot_L,
    check_omega_ref,
    check_proof_adot,
    check_proof_energy_rate,
    check_proof_omega_inverse,
    check_prop1,
    check_prop2_D,
    check_prop2_E,
    check_routh,
    check_routh_Ddot,
    check_submanifold,
    check_vertical_constraint,
    comp1,
    comp2,
    comp3,
    phdd_paper,
    thdd_paper,
    w3d_paper,
)
from .separation_checks import (  # noqa: F401 - the checks of the records
    check_d_g_positive,
    check_list_a,
    check_list_b_g,
    check_list_b_motions,
    check_list_b_V,
    check_list_c_d2V,
    check_list_c_p_alpha,
    check_list_c_p_claims,
    check_list_c_pole,
    check_list_c_V,
    check_list_d_D,
    check_list_d_d2V,
    check_list_d_phidot,
    check_list_d_q_claims,
    check_list_d_V,
    check_list_f_cusps,
    check_list_f_hprime,
    check_list_f_hzero,
    check_list_f_iii,
    check_list_f_phidot,
    check_phidot,
    check_pole_ratio,
    check_separation,
    check_sepeq_g,
    check_sepeq_V,
    check_V_lines,
)
from .lagrange_checks import (  # noqa: F401 - the checks of the records
    check_lt_a,
    check_lt_b,
    check_lt_c,
    check_lt_e,
    check_lt_integrals,
    check_lt_kinds,
    check_lt_VLT,
)
from .numeric_claims import (  # noqa: F401 - the checks of the records
    check_atlas_above,
    check_atlas_f_g,
    check_atlas_lines_e_h,
    check_atlas_surface_precessions,
    check_final_stationary,
    check_list_f_iii_loops,
)

__all__ = ["Erratum", "VERDICTS", "ERRATA", "by_id", "check_all", "errata_only",
           "PAPER_TEX", "PAPER_EQUATION_LABELS", "paper_equation_labels"]

#: the verdicts of a record (a formula is "correct" or "wrong", a claim "holds" or "fails")
VERDICTS = ("correct", "wrong", "claim holds", "claim fails")

#: the paper's LaTeX source, kept unchanged in the repository's ``paper/`` folder
#: (override with the environment variable TTLIB_PAPER_TEX)
PAPER_TEX = Path(os.environ.get(
    "TTLIB_PAPER_TEX",
    Path(__file__).resolve().parents[3] / "paper" / "glad-petersson-rauch-wojciechowski-2007.tex"))

#: the equation labels of the paper (what :func:`paper_equation_labels` finds in the source)
PAPER_EQUATION_LABELS = frozenset({
    "eq:TTnewtondyn", "eq:TTnewton", "eq:TTdynamic", "submanifold", "eq:submanifold1",
    "eq:submanifold2", "eq:submanifold3", "eq:proprTT", "eq:eq2prop1", "eq:eq3prop1",
    "eq:firstcomp", "eq:secondcomp", "eq:thirdcomp", "eq:theequations", "eq:ttmacddtheta",
    "eq:ttmacddphi", "eq:ttmacdomega", "eq:deriverouth", "eq:constmotionrTT", "eq:routh",
    "eq:jellett", "eq:energy", "eq:sepeq", "eq:constmotionHST"})


@dataclass(frozen=True)
class Erratum:
    r"""One displayed formula or computable claim of the paper and its check.

    Attributes
    ----------
    id : str
        Short unique identifier (lower case, digits, hyphens); the appendix
        section of a wrong formula has the MyST label ``errata-<id>``.
    section : str
        Section of the paper (number and title).
    label : str
        Equation label(s), list case, or ``"inline"`` / ``"display"``.
    locator : str
        Where exactly (a few words).
    description : str
        What the formula says.
    printed : str
        LaTeX as printed.
    corrected : str or None
        Corrected LaTeX (None when the printed form is correct).
    verdict : str
        One of :data:`VERDICTS`.
    method : str
        How it was checked.
    check : callable
        ``check() -> Evidence``, recomputes the evidence.
    tex_labels : tuple of str
        The paper's ``\label`` names covered by this record.
    note : str
        Remarks (consequences, harmless slips).
    """

    id: str
    section: str
    label: str
    locator: str
    description: str
    printed: str
    corrected: str | None
    verdict: str
    method: str
    check: Callable[[], Evidence] = field(repr=False, compare=False)
    tex_labels: tuple[str, ...] = ()
    note: str = ""

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict: must be one of {VERDICTS}, got {self.verdict!r}")
        if not re.fullmatch(r"[a-z0-9]+(-[a-z0-9]+)*", self.id):
            raise ValueError(f"id: must be lower-case words joined by hyphens, got {self.id!r}")
        if (self.verdict in ("wrong", "claim fails")) != (self.corrected is not None):
            raise ValueError("corrected: required exactly for the verdicts 'wrong' and 'claim fails'")

    @property
    def is_erratum(self) -> bool:
        """True when the paper's formula or claim is wrong."""
        return self.verdict in ("wrong", "claim fails")


# =========================================================================== methods
EXACT = "exact rational arithmetic at 6 random states of the Kane derivation (ttlib.kane)"
EXACT_SQRT = ("exact arithmetic with square roots (compared to 50 digits) at 6 random states "
              "of the Kane derivation (ttlib.kane)")
POLY = "exact polynomial arithmetic (sympy) at random rational parameters"
LAGR = "from the Lagrangian with sympy, exact at 6 random rational states"
SLIDE = ("exact rational arithmetic with random sliding data (v_A, F) at 6 states, "
         "using the equations of motion (TTnewtondyn)")
NUM = ("double-precision numerics with ttlib.atlas (minimal surface, classification) for the "
       "default top and three other tops, (alpha, I3/(m R^2), gamma) = (0.1, 0.667, 0.95), (0.5, 0.333, 1.2), "
       "(0.8, 0.5, 0.6): the verdict holds on these sampled tops, all with an unfolded minimal surface "
       "(book chapter 9)")
NUM_SIM = NUM + ", and rolling simulations (DOP853 at 1e-13)"


# =========================================================================== the list
S1 = "1 Introduction"
S2 = "2 Vector equations of the rolling and sliding TT"
S3 = "3 Coordinate form of the rolling TT equations. Integrals of motion"
S4 = "4 Separation equations for rTT"
S5 = "5 Final remarks"

#: one :class:`Erratum` per displayed formula or computable claim of the paper (the errata list)
ERRATA: tuple[Erratum, ...] = (
    Erratum("intro-jellett", S1, "inline", "paragraph 5", "Jellett's integral in vector form",
            r"\lambda = -\boldsymbol L\cdot\boldsymbol a",
            r"\lambda = -\boldsymbol L\cdot\boldsymbol a/R",
            "wrong", EXACT, check_intro_jellett,
            note="The coordinate form the paper uses everywhere else is -L.a/R (a carries the factor R)."),
    Erratum("intro-energy-rate", S1, "inline", "paragraph 5", "energy decay of the sliding top",
            r"\dot E = \boldsymbol v_A\cdot\boldsymbol F_f(\boldsymbol v_A) < 0",
            None, "correct", SLIDE, check_intro_energy_rate,
            note="With a vertical reaction F_R = g_n zhat; with F_f = -mu g_n v_A it is -mu g_n |v_A|^2 <= 0."),
    Erratum("sec2-omega-ref", S2, "display", "angular velocity of the moving frame", "frame angular velocity",
            r"\boldsymbol\omega_{\rm ref} = -\dot\varphi\sin\theta\,\hat 1 + \dot\theta\,\hat 2 + \dot\varphi\cos\theta\,\hat 3",
            None, "correct", EXACT, check_omega_ref),
    Erratum("sec2-omega", S2, "display", "angular velocity of the top", "angular velocity of the body",
            r"\boldsymbol\omega = \boldsymbol\omega_{\rm ref} + \dot\psi\hat 3 = -\dot\varphi\sin\theta\,\hat 1 + \dot\theta\,\hat 2 + (\dot\psi + \dot\varphi\cos\theta)\hat 3",
            None, "correct", EXACT, check_omega),
    Erratum("sec2-frame-derivatives", S2, "display", "kinematic equations of the frame", "derivatives of the frame vectors",
            r"\dot{\hat 1} = \dot\varphi\cos\theta\,\hat 2 - \dot\theta\,\hat 3,\ \dot{\hat 2} = -\dot\varphi\cos\theta\,\hat 1 - \dot\varphi\sin\theta\,\hat 3,\ \dot{\hat 3} = \boldsymbol\omega\times\hat 3 = \dot\theta\,\hat 1 + \dot\varphi\sin\theta\,\hat 2",
            None, "correct", EXACT, check_frame_derivatives),
    Erratum("sec2-inertia-inverse", S2, "inline", "paragraph 1", "inverse inertia tensor",
            r"\hat{\mathbb I}^{-1} = \frac{1}{I_1}\Big\{\mathbb 1 - \frac{I_3 - I_1}{I_3}|\hat 3\rangle\langle\hat 3|\Big\}",
            None, "correct", EXACT, check_inertia_inverse),
    Erratum("eq-ttnewton-ttdynamic", S2, "(TTnewton), (TTdynamic)", "Newton and Euler equations",
            "motion of CM and rotation about CM under the contact force",
            r"m\dot{\boldsymbol v}_{\rm CM} = \boldsymbol F_R + \boldsymbol F_f - mg\hat z,\quad \dot{\boldsymbol L} = \boldsymbol a\times[\boldsymbol F_R + \boldsymbol F_f]",
            None, "correct", EXACT, check_newton_euler,
            tex_labels=("eq:TTnewtondyn", "eq:TTnewton", "eq:TTdynamic")),
    Erratum("eq-ttnewtondyn-axis", S2, "(TTnewtondyn) third line", "axis equation and its derivation",
            "the axis moves with the body",
            r"\dot{\hat 3} = \boldsymbol\omega\times\hat 3 = \hat{\mathbb I}^{-1}\boldsymbol L\times\hat 3 = \frac{1}{I_1}\Big\{\boldsymbol L - \frac{I_3-I_1}{I_3}(\boldsymbol L\hat 3)\hat 3\Big\}\times\hat 3 = \frac{1}{I_1}\boldsymbol L\times\hat 3",
            None, "correct", EXACT, check_axis_equation, tex_labels=("eq:TTnewtondyn",)),
    Erratum("sec2-vertical-constraint", S2, "display", "second derivative of the contact condition",
            "the sphere stays on the plane",
            r"0 = \hat z[\ddot{\boldsymbol s} + \tfrac{d}{dt}(\boldsymbol\omega\times\boldsymbol a)] = \hat z[\boldsymbol F_R + \boldsymbol F_f - mg\hat z + m\tfrac{d}{dt}(\boldsymbol\omega\times\boldsymbol a)] = \hat z[\boldsymbol F_R - mg\hat z + m\tfrac{d}{dt}(\boldsymbol\omega\times\boldsymbol a)]",
            None, "correct", EXACT, check_vertical_constraint,
            note="The second member is m times the first (a factor m is missing); both vanish, so the chain holds."),
    Erratum("sec2-contact-velocity", S2, "inline", "first derivative of the contact condition",
            "the contact velocity is horizontal",
            r"0 = \hat z[\dot{\boldsymbol s} + \dot{\boldsymbol a}] = \hat z[\dot{\boldsymbol s} + \boldsymbol\omega\times\boldsymbol a] = \hat z\boldsymbol v_A",
            None, "correct", EXACT, check_contact_velocity),
    Erratum("sec2-normal-force", S2, "inline", "after the contact condition", "vertical reaction",
            r"\hat z\boldsymbol F_R = mg - m\hat z(\boldsymbol\omega\times\boldsymbol a)\dot{}",
            None, "correct", EXACT, check_normal_force),
    Erratum("eq-submanifold", S2, "(submanifold1)-(submanifold3)", "equations for v_A, 3, L",
            "the equations rewritten for the contact velocity",
            r"m[\dot{\boldsymbol v}_A - (\boldsymbol\omega\times\boldsymbol a)\dot{}] = \boldsymbol F_R + \boldsymbol F_f - mg\hat z,\ \dot{\boldsymbol L} = \boldsymbol a\times[mg\hat z + m\dot{\boldsymbol v}_A - m(\boldsymbol\omega\times\boldsymbol a)\dot{}],\ \dot{\hat 3} = \boldsymbol\omega_{\rm ref}\times\hat 3 = \boldsymbol\omega\times\hat 3 = \tfrac{1}{I_1}\boldsymbol L\times\hat 3",
            None, "correct", EXACT, check_submanifold,
            tex_labels=("submanifold", "eq:submanifold1", "eq:submanifold2", "eq:submanifold3"),
            note="Checked on rolling motions (v_A = 0); the rewriting itself is algebra."),
    Erratum("eq-proprtt", S2, "Proposition 1, (eq2prop1), (eq3prop1)", "Proposition 1",
            "the closed rolling system and its contact force",
            r"(\hat{\mathbb I}\boldsymbol\omega)\dot{} = \boldsymbol a\times[mg\hat z - m(\boldsymbol\omega\times\boldsymbol a)\dot{}],\ \dot{\hat 3} = \boldsymbol\omega\times\hat 3,\ \boldsymbol F = -m(\boldsymbol\omega\times\boldsymbol a)\dot{} + mg\hat z",
            None, "correct", EXACT, check_prop1, tex_labels=("eq:proprTT", "eq:eq2prop1", "eq:eq3prop1")),
    Erratum("sec3-frame-components", S3, "inline", "first paragraph", "zhat, a and omega in the moving frame",
            r"\hat z = -\sin\theta\hat 1 + \cos\theta\hat 3,\ \boldsymbol a = R(\sin\theta\hat 1 + (\alpha-\cos\theta)\hat 3),\ \boldsymbol\omega = -\dot\varphi\sin\theta\hat 1 + \dot\theta\hat 2 + \omega_3\hat 3",
            None, "correct", EXACT, check_frame_components),
    Erratum("eq-firstcomp", S3, "(firstcomp)", "1-component of (eq2prop1)", "first component equation",
            r"I_3\omega_3\dot\theta - 2I_1\dot\varphi\dot\theta\cos\theta - I_1\ddot\varphi\sin\theta + mR^2(\alpha-\cos\theta)(\dots) = 0",
            None, "correct", EXACT, check_comp(comp1), tex_labels=("eq:firstcomp",)),
    Erratum("eq-secondcomp", S3, "(secondcomp)", "2-component of (eq2prop1)", "second component equation",
            r"I_1\ddot\theta - I_1\dot\varphi^2\sin\theta\cos\theta + I_3\omega_3\dot\varphi\sin\theta + \dots = -\alpha mgR\sin\theta",
            None, "correct", EXACT, check_comp(comp2), tex_labels=("eq:secondcomp",)),
    Erratum("eq-thirdcomp", S3, "(thirdcomp)", "3-component of (eq2prop1)", "third component equation",
            r"I_3\dot\omega_3 + mR^2\sin\theta(2\dot\varphi\dot\theta\cos\theta(\alpha-\cos\theta) + \ddot\varphi\sin\theta(\alpha-\cos\theta) + \dot\omega_3\sin\theta + \omega_3\dot\theta\cos\theta) = 0",
            None, "correct", EXACT, check_comp(comp3), tex_labels=("eq:thirdcomp",)),
    Erratum("eq-ttmacddtheta", S3, "(ttmacddtheta)", "(theequations), first line", "theta acceleration",
            r"\ddot\theta = \frac{\sin\theta}{I_1 + mR^2((\alpha-\cos\theta)^2 + \sin^2\theta)}[\dots - mR\alpha g]",
            None, "correct", EXACT, check_acc(thdd_paper, "thdd"), tex_labels=("eq:theequations", "eq:ttmacddtheta"),
            note="mR alpha g is mgR alpha."),
    Erratum("eq-ttmacddphi", S3, "(ttmacddphi)", "(theequations), second line", "phi acceleration",
            r"\ddot\varphi = \frac{\omega_3\dot\theta}{\sin\theta}\Big[\frac{I_3^2 + mR^2I_3(1-\alpha\cos\theta)}{I_1I_3 + mR^2I_1\sin^2\theta + mR^2I_3(\alpha-\cos\theta)^2}\Big] - \frac{2\dot\varphi\dot\theta\cos\theta}{\sin\theta}",
            None, "correct", EXACT, check_acc(phdd_paper, "phdd"), tex_labels=("eq:theequations", "eq:ttmacddphi")),
    Erratum("eq-ttmacdomega", S3, "(ttmacdomega)", "(theequations), third line", "omega3 rate",
            r"\dot\omega_3 = -\omega_3\dot\theta\sin\theta\Big[\frac{mR^2I_3(\alpha-\cos\theta) + mR^2I_1\cos\theta}{mR^2I_3(\alpha-\cos\theta)^2 + I_1I_3 + mR^2I_1\sin^2\theta}\Big]",
            None, "correct", EXACT, check_acc(w3d_paper, "w3d"), tex_labels=("eq:theequations", "eq:ttmacdomega")),
    Erratum("sec3-routh", S3, "display", "Routh integral with beta, gamma, d", "Routh's integral is conserved",
            r"D = I_3\omega_3[\gamma + \beta(\alpha-\cos\theta)^2 + \beta\gamma\sin^2\theta]^{1/2} = I_3\omega_3\sqrt{d(\theta)}",
            None, "correct", EXACT, check_routh),
    Erratum("sec3-jellett", S3, "display", "Jellett integral, coordinate form", "Jellett's integral is conserved",
            r"\lambda = I_1\dot\varphi\sin^2\theta - (\alpha-\cos\theta)I_3\omega_3",
            None, "correct", EXACT, check_jellett),
    Erratum("sec3-energy", S3, "display", "energy integral, coordinate form", "the energy in Euler angles",
            r"E = \tfrac12 mR^2[\dot\theta^2(\alpha-\cos\theta)^2 + \dots + \dot\theta^2\sin^2\theta] + \tfrac12[I_1\dot\varphi^2\sin^2\theta + I_1\dot\theta^2 + I_3\omega_3^2] + mgR(1-\alpha\cos\theta)",
            None, "correct", EXACT, check_energy),
    Erratum("prop2-d", S3, "Proposition 2, D", "vector and coordinate form", "Routh's integral in vector form",
            r"D = (\boldsymbol\omega\hat 3)[I_1I_3 + mR^2I_3(\alpha - \hat z\hat 3)^2 + mR^2I_1(1 - (\hat z\hat 3)^2)]^{1/2} = \omega_3[\dots]^{1/2}",
            None, "correct", EXACT, check_prop2_D),
    Erratum("prop2-lambda", S3, "Proposition 2, lambda", "vector form", "Jellett's integral in Proposition 2",
            r"\lambda = -\boldsymbol L\boldsymbol a = I_1\dot\varphi\sin^2\theta - (\alpha-\cos\theta)I_3\omega_3",
            r"\lambda = -\boldsymbol L\cdot\boldsymbol a/R = I_1\dot\varphi\sin^2\theta - (\alpha-\cos\theta)I_3\omega_3",
            "wrong", EXACT, check_intro_jellett),
    Erratum("prop2-e", S3, "Proposition 2, E", "vector and coordinate form", "the energy in vector form",
            r"E = \tfrac12 m\boldsymbol v_{CM}^2 + \tfrac12\boldsymbol\omega\boldsymbol L + mg\boldsymbol s\hat z = \dots",
            None, "correct", EXACT, check_prop2_E),
    Erratum("proof-jellett", S3, "proof of Prop. 2", "derivative of L.a", "the contact vector's rate in Jellett's proof",
            r"\dot{\boldsymbol a} = \alpha\dot{\hat 3} - R\dot{\hat z}",
            r"\dot{\boldsymbol a} = R(\alpha\dot{\hat 3} - \dot{\hat z}) = R\alpha\dot{\hat 3}",
            "wrong", EXACT, check_proof_adot,
            note="The chain's last members then carry the factor R; the conclusion (L.a)' = 0 is unaffected."),
    Erratum("proof-omega-inverse", S3, "proof of Prop. 2", "energy part", "omega from L",
            r"\boldsymbol\omega = \hat{\mathbb I}^{-1}\boldsymbol L = \frac{1}{I_1}\Big\{\mathbb 1 + \frac{I_3-I_1}{I_3}|\hat 3\rangle\langle\hat 3|\Big\}\boldsymbol L",
            r"\boldsymbol\omega = \hat{\mathbb I}^{-1}\boldsymbol L = \frac{1}{I_1}\Big\{\mathbb 1 - \frac{I_3-I_1}{I_3}|\hat 3\rangle\langle\hat 3|\Big\}\boldsymbol L",
            "wrong", EXACT, check_proof_omega_inverse,
            note="Section 2 prints the inverse correctly."),
    Erratum("proof-omega-dot-l", S3, "proof of Prop. 2", "energy part", "the identity used for dE/dt",
            r"\dot{\boldsymbol\omega}\boldsymbol L = \boldsymbol\omega\dot{\boldsymbol L}",
            None, "correct", EXACT, check_omega_dot_L),
    Erratum("proof-energy-rate", S3, "proof of Prop. 2", "energy part, display", "energy balance of the sliding top",
            r"\dot E = \dots = \boldsymbol F\boldsymbol v_A - (\boldsymbol\omega\times\boldsymbol a)\boldsymbol F - \boldsymbol F(\boldsymbol\omega\times\boldsymbol a) + mg(\dot{\boldsymbol s} + \boldsymbol\omega\times\boldsymbol a)\hat z - mg\boldsymbol v_A\hat z = \boldsymbol F\boldsymbol v_A",
            r"\dot E = \dots = \boldsymbol F\boldsymbol v_A - (\boldsymbol\omega\times\boldsymbol a)\boldsymbol F + \boldsymbol F(\boldsymbol\omega\times\boldsymbol a) + mg(\dot{\boldsymbol s} + \boldsymbol\omega\times\boldsymbol a)\hat z - mg\boldsymbol v_A\hat z = \boldsymbol F\boldsymbol v_A",
            "wrong", SLIDE, check_proof_energy_rate,
            note="omega.dL/dt = omega.(a x F) = +F.(omega x a); the result F.v_A is right."),
    Erratum("proof-routh-ddot", S3, "proof of Prop. 2", "Routh part, display", "time derivative of D",
            r"\dot D = I_3\Big[\frac{2(\dot{\boldsymbol\omega}\hat 3)d(\hat z\hat 3) + (\boldsymbol\omega\hat 3)d'(\hat z\hat 3)}{2\sqrt{d(\hat z\hat 3)}}\Big]",
            r"\dot D = I_3\Big[\frac{2(\dot{\boldsymbol\omega}\hat 3)d(\hat z\hat 3) + (\boldsymbol\omega\hat 3)d'(\hat z\hat 3)\,((\hat 3\times\hat z)\boldsymbol\omega)}{2\sqrt{d(\hat z\hat 3)}}\Big]",
            "wrong", EXACT, check_routh_Ddot,
            note="d' is the derivative in its argument; the chain factor (zhat.3)' = (3 x zhat).omega is missing "
                 "(it reappears in the paper's second line). The conclusion dD/dt = 0 holds (record sec3-routh)."),
    Erratum("eq-deriverouth", S3, "(deriverouth)", "proof of Prop. 2", "the 3-component used for dD/dt",
            r"(\dot{\boldsymbol\omega}\hat 3) = \tfrac{1}{I_3}(\hat 3\dot{\boldsymbol L}) = \beta[(\dot{\boldsymbol\omega}\hat 3)((\hat z\hat 3)\alpha - 1) - (\dot{\boldsymbol\omega}\hat z)(\alpha - \hat z\hat 3) + \alpha(\boldsymbol\omega\hat 3)((\hat 3\times\hat z)\boldsymbol\omega)]",
            None, "correct", EXACT, check_deriverouth, tex_labels=("eq:deriverouth",)),
    Erratum("proof-routh-e1", S3, "proof of Prop. 2", "Routh part", "1 in terms of 3 and zhat",
            r"\hat 1 = \frac{\hat 3(\hat z\hat 3) - \hat z}{\sqrt{1 - (\hat z\hat 3)^2}}",
            None, "correct", EXACT, check_e1),
    Erratum("eq-routh", S4, "(routh)", "(constmotionrTT)", "Routh's integral",
            r"D = \omega_3[I_1I_3 + mR^2I_3(\alpha-\cos\theta)^2 + mR^2I_1\sin^2\theta]^{1/2} = I_3\omega_3\sqrt{d(\theta)}",
            None, "correct", EXACT, check_prop2_D,
            tex_labels=("eq:constmotionrTT", "eq:routh")),
    Erratum("eq-jellett", S4, "(jellett)", "(constmotionrTT)", "Jellett's integral",
            r"\lambda = I_1\dot\varphi\sin^2\theta - (\alpha-\cos\theta)I_3\omega_3",
            None, "correct", EXACT, check_jellett, tex_labels=("eq:constmotionrTT", "eq:jellett")),
    Erratum("eq-energy", S4, "(energy)", "(constmotionrTT)", "energy integral",
            r"E = \tfrac12 mR^2[\dots] + \tfrac12[I_1\dot\varphi^2\sin^2\theta + I_1\dot\theta^2 + I_3\omega_3^2] + mgR(1-\alpha\cos\theta)",
            None, "correct", EXACT, check_energy, tex_labels=("eq:constmotionrTT", "eq:energy")),
    Erratum("sec4-phidot", S4, "inline", "after (constmotionrTT)", "phi_dot from Jellett's integral",
            r"\dot\varphi = \frac{\lambda + (\alpha-\cos\theta)I_3\omega_3}{I_1\sin^2\theta}",
            None, "correct", EXACT, check_phidot),
    Erratum("sec4-separation", S4, "display", "separated energy", "the energy separates",
            r"E = g(\cos\theta)\dot\theta^2 + V(\cos\theta, D, \lambda)",
            None, "correct", EXACT_SQRT, check_separation),
    Erratum("eq-sepeq-g", S4, "(sepeq), g", "first line", "kinetic coefficient g",
            r"g(\cos\theta) = \tfrac12 I_3(\beta((\alpha-\cos\theta)^2 + 1 - \cos^2\theta) + \gamma)",
            None, "correct", EXACT, check_sepeq_g, tex_labels=("eq:sepeq",)),
    Erratum("eq-sepeq-v", S4, "(sepeq), V", "second line", "effective potential V",
            r"V = mgR(1-\alpha z) + \frac{1}{2I_3d}\Big[\frac{(\lambda\sqrt d + (\alpha-z)D)^2(\beta(\alpha-z)^2+\gamma)}{\gamma^2(1-z^2)} + D^2(\beta(1-z^2)+1) + \frac{2D\beta(\alpha-z)(\lambda\sqrt d + (\alpha-z)D)}{\gamma}\Big]",
            None, "correct", EXACT_SQRT, check_sepeq_V, tex_labels=("eq:sepeq",)),
    Erratum("sec4-positivity", S4, "claim", "after (sepeq)", "g > 0 and d > 0 on [-1, 1]",
            r"g(z) > 0,\ d(z) > 0,\ z\in[-1,1]", None, "claim holds", POLY, check_d_g_positive),
    Erratum("sec4-pole-ratio", S4, "claim", "after (sepeq)", "V is finite at a pole only on the vertical-rotation ratio",
            r"V\to+\infty\ (\theta\to0,\pi)\ \text{if}\ \frac{D}{\lambda}\neq\frac{-1}{\alpha\pm1}(\gamma + \beta(\alpha\pm1)^2)^{1/2}",
            None, "claim holds", EXACT_SQRT, check_pole_ratio),
    Erratum("sec4-v-vertical-lines", S4, "display", "V on the lines of vertical rotations", "V for D/lambda on the vertical-rotation lines",
            r"\frac{\lambda^2}{2I_3d(\alpha\pm1)^2}\Big[(\gamma + \beta(\gamma\pm1)^2)(\beta(1-z^2)+1) + \frac{(\sqrt d - (\alpha-z)(\gamma + \beta(\gamma\pm1)^2)^{1/2})^2}{\gamma^2(1-z^2)} - \frac{\sqrt d(\alpha\pm1) - (\alpha-z)k_\pm}{\gamma}2\beta(\alpha-z)k_\pm\Big] + mgR(1-\alpha z),\ k_\pm = (\gamma+\beta(1\pm\alpha)^2)^{1/2}",
            r"\frac{\lambda^2}{2I_3d(\alpha\pm1)^2}\Big[k_\pm^2(\beta(1-z^2)+1) + \frac{(\sqrt d(\alpha\pm1) - (\alpha-z)k_\pm)^2(\beta(\alpha-z)^2+\gamma)}{\gamma^2(1-z^2)} - \frac{\sqrt d(\alpha\pm1) - (\alpha-z)k_\pm}{\gamma}2\beta(\alpha-z)k_\pm\Big] + mgR(1-\alpha z)",
            "wrong", EXACT_SQRT, check_V_lines,
            note="Three slips: (gamma ± 1) for (alpha ± 1) twice, the factor (alpha ± 1) of sqrt(d) and the factor "
                 "beta(alpha - z)^2 + gamma missing in the second term."),
    Erratum("lt-integrals", S4, "(constmotionHST)", "Lagrange top", "Lagrangian and integrals of the Lagrange top",
            r"L_3 = I_3\omega_3,\ L_z = I_1\dot\varphi\sin^2\theta + I_3\omega_3\cos\theta,\ E = \tfrac12I_1(\dot\theta^2 + \dot\varphi^2\sin^2\theta) + \tfrac12I_3\omega_3^2 + mgl\cos\theta",
            None, "correct", LAGR, check_lt_integrals, tex_labels=("eq:constmotionHST",)),
    Erratum("lt-vlt", S4, "inline", "Lagrange top", "effective potential of the Lagrange top",
            r"V_{LT} = \frac{(L_z - L_3\cos\theta)^2}{I_1^2\sin^2\theta} + \frac{2mgl}{I_1}\cos\theta",
            None, "correct", LAGR, check_lt_VLT,
            note="Normalised for theta_dot^2: theta_dot^2 + V_LT = (2/I1)(E - L3^2/(2 I3))."),
    Erratum("lt-a", S4, "LT list a)", "vertical rotations", "integrals of the vertical rotations",
            r"L_z = \pm L_3 = I_3(\dot\psi \pm \dot\varphi)",
            r"L_z = \pm L_3 = \pm I_3(\dot\psi \pm \dot\varphi)",
            "wrong", LAGR, check_lt_a,
            note="At theta = pi, L3 = I3(psi_dot - phi_dot) and Lz = -L3."),
    Erratum("lt-b", S4, "LT list b)", "planar pendulum", "L3 = Lz = 0 gives phi_dot = 0",
            r"L_3 = 0,\ L_z = 0\ \Rightarrow\ \omega_3 = \dot\varphi = 0", None, "claim holds", LAGR, check_lt_b),
    Erratum("lt-c", S4, "LT list c)", "spherical pendulum", "turning points of the spherical pendulum",
            r"E = \frac12\frac{L_z^2}{I_1\sin^2\theta} + mgl\cos\theta", None, "correct", LAGR, check_lt_c),
    Erratum("lt-e", S4, "LT list e)", "nutation", "turning points and precession rate of the Lagrange top",
            r"E = \frac{(L_z - L_3\cos\theta)^2}{2I_1\sin^2\theta} + \frac{L_3^2}{2I_3} + mgl\cos\theta,\ \dot\varphi = \frac{L_z - L_3\cos\theta}{I_1\sin^2\theta}",
            None, "correct", LAGR, check_lt_e),
    Erratum("lt-e-kinds", S4, "LT list e) (i)-(iii)", "nutation", "waves, cusps, loops",
            r"\tfrac{L_z}{L_3}\notin[\cos\theta_2,\cos\theta_1],\ =\cos\theta_1,\ \in]\cos\theta_2,\cos\theta_1[",
            None, "claim holds", "symbolic identity (sympy)", check_lt_kinds),
    Erratum("list-a-ratio", S4, "list a)", "vertical rotations", "D/lambda of the vertical rotations",
            r"\frac{D}{\lambda} = \frac{-1}{\alpha\mp1}(\gamma + \beta(\alpha\mp1)^2)^{1/2},\ \theta = 0,\pi",
            None, "correct", EXACT_SQRT, check_list_a),
    Erratum("list-b-g", S4, "list b)", "planar pendulum", "kinetic coefficient g",
            r"g(\cos\theta) = \tfrac12[I_1 + (\alpha-\cos\theta)^2 + 1 - \cos^2\theta]",
            r"g(\cos\theta) = \tfrac12[I_1 + mR^2((\alpha-\cos\theta)^2 + 1 - \cos^2\theta)]",
            "wrong", EXACT, check_list_b_g),
    Erratum("list-b-motions", S4, "list b)", "planar pendulum", "D = lambda = 0 motions",
            r"D = 0,\ \lambda = I_1\dot\varphi\sin^2\theta - (\alpha-\cos\theta)I_3\omega_3 = 0\ \Rightarrow\ \omega_3 = \dot\varphi = 0\ \text{or}\ \omega_3 = 0,\ \theta = 0,\pi",
            None, "claim holds", EXACT, check_list_b_motions),
    Erratum("list-b-v", S4, "list b)", "planar pendulum", "potential at D = lambda = 0",
            r"V(z, 0, 0) = mgR(1-\alpha\cos\theta)", None, "correct", EXACT, check_list_b_V),
    Erratum("list-c-v", S4, "list c)", "lambda = 0", "potential at lambda = 0",
            r"V(z,D,0) = \frac{D^2}{2I_3d}\Big[\beta(1-z^2) + 1 + \frac{(\alpha-z)^2}{\gamma^2(1-z^2)^2}(\beta(\alpha-z)^2+\gamma) + \frac{2\beta(\alpha-z)^2}{\gamma}\Big] + mgR(1-\alpha z)",
            r"V(z,D,0) = \frac{D^2}{2I_3d}\Big[\beta(1-z^2) + 1 + \frac{(\alpha-z)^2}{\gamma^2(1-z^2)}(\beta(\alpha-z)^2+\gamma) + \frac{2\beta(\alpha-z)^2}{\gamma}\Big] + mgR(1-\alpha z)",
            "wrong", EXACT, check_list_c_V),
    Erratum("list-c-pole", S4, "list c)", "lambda = 0", "V(z, D, 0) is infinite at the poles",
            r"V(z,D,0)\to+\infty,\ \theta\to0,\pi", None, "claim holds", POLY, check_list_c_pole),
    Erratum("list-c-d2v", S4, "list c)", "convexity", "second derivative of V(z, D, 0)",
            r"\frac{d^2V}{dz^2} = \frac{-2D^2\alpha}{I_3\gamma^2(1-z^2)}p(z)",
            r"\frac{d^2V}{dz^2} = \frac{-2D^2\alpha}{I_3\gamma^2(1-z^2)^3}p(z)",
            "wrong", POLY, check_list_c_d2V, note="The sign argument (p < 0 on (-1, 1)) is unaffected."),
    Erratum("list-c-p-alpha", S4, "list c)", "convexity", "value of p at its local maximum",
            r"p(z_1 = \alpha) = -\frac{1}{2\alpha}(\alpha^2 - 1) < 0",
            r"p(z_1 = \alpha) = -\frac{1}{2\alpha}(\alpha^2 - 1)^2 < 0",
            "wrong", POLY, check_list_c_p_alpha),
    Erratum("list-c-p-claims", S4, "list c)", "convexity", "p < 0 on (-1, 1), V(z, D, 0) convex",
            r"p(0) < 0,\ p'(z) = 3(z^2 - \tfrac{1+\alpha^2}{\alpha}z + 1),\ z_{1,2} = \alpha, \tfrac1\alpha,\ p\neq0\ \text{on}\ (-1,1)",
            None, "claim holds", POLY, check_list_c_p_claims),
    Erratum("list-d-d", S4, "list d)", "spherical pendulum", "Routh's integral in case d)",
            r"D = \omega_3\sqrt{d(\theta)} = 0", r"D = I_3\omega_3\sqrt{d(\theta)} = 0",
            "wrong", EXACT, check_list_d_D, note="Harmless: the conclusion omega3 = 0 is the same."),
    Erratum("list-d-phidot", S4, "list d)", "spherical pendulum", "phi_dot at D = 0",
            r"\dot\varphi = \frac{\lambda}{I_1\sin^2\theta}", None, "correct", EXACT, check_list_d_phidot),
    Erratum("list-d-v", S4, "list d)", "spherical pendulum", "potential at D = 0",
            r"V(z,0,\lambda) = \frac{\lambda^2}{2I_1(1-z^2)\theta}(mR^2(\alpha-z)^2 + I_1) + mgR(1-\alpha z)",
            r"V(z,0,\lambda) = \frac{\lambda^2}{2I_1^2(1-z^2)}(mR^2(\alpha-z)^2 + I_1) + mgR(1-\alpha z)",
            "wrong", EXACT_SQRT, check_list_d_V),
    Erratum("list-d-d2v", S4, "list d)", "convexity", "second derivative of V(z, 0, lambda)",
            r"\frac{d^2V}{dz^2} = -\frac{2\lambda^2mR^2\alpha}{I_1^2(1-z^2)^3}q(z)",
            None, "correct", POLY, check_list_d_d2V, note="Correct for the corrected V(z, 0, lambda)."),
    Erratum("list-d-q-claims", S4, "list d)", "convexity", "roots of q, convexity of V(z, 0, lambda)",
            r"q\ \text{has two complex roots and one real root} > 1;\ q < 0\ \text{on}\ (-1,1)",
            None, "claim holds", POLY, check_list_d_q_claims),
    Erratum("list-f-phidot", S4, "list f)", "general nutation", "phi_dot in terms of D and lambda",
            r"\dot\varphi = \frac{D}{I_1\sin^2\theta}\Big[\frac{\lambda}{D} + \frac{\alpha-\cos\theta}{\sqrt{d(\theta)}}\Big]",
            None, "correct", EXACT_SQRT, check_list_f_phidot),
    Erratum("list-f-hprime", S4, "list f)", "general nutation", "derivative of h(z) = (alpha - z)/sqrt(d)",
            r"\frac{dh}{dz} = \frac{\gamma(1+\beta-\beta\alpha z)}{d^{3/2}}",
            r"\frac{dh}{dz} = -\frac{\gamma(1+\beta-\beta\alpha z)}{d^{3/2}}",
            "wrong", EXACT_SQRT, check_list_f_hprime, note="The monotonicity argument is unaffected."),
    Erratum("list-f-hzero", S4, "list f)", "general nutation", "h' has no zero in (-1, 1)",
            r"\frac{dh}{dz} = 0\Rightarrow z = \frac1\alpha + \frac{1}{\alpha\beta} > 1",
            None, "claim holds", POLY, check_list_f_hzero,
            note="Holds exactly when alpha < 1 + I3/(mR^2) (so for every tippe top, alpha < 1): the zero is "
                 "z* = (1 + I3/(mR^2))/alpha. For alpha > 1 + I3/(mR^2) (a top on a rounded peg) h has a minimum "
                 "in (-1, 1), a ray can have two cusp latitudes, and the minimal surface folds (book chapter 9)."),
    Erratum("list-f-ii-cusps", S4, "list f) (ii)", "cusps", "the latitude of the cusps",
            r"\frac{\lambda}{D} + \frac{\alpha-\cos\theta}{\sqrt{d(\theta)}} = 0\ \text{for}\ \theta = \theta_1\ \text{(cusps at}\ \theta_1)",
            r"\frac{\lambda}{D} + \frac{\alpha-\cos\theta}{\sqrt{d(\theta)}} = 0\ \text{for}\ \theta = \theta_2\ \text{(cusps at}\ \theta_2)",
            "claim fails", EXACT_SQRT, check_list_f_cusps,
            note="theta_1 <= theta_2. Unlike the standing Lagrange top, whose cusps lie on the upper circle, the "
                 "rolling top's lie on the lower circle theta_2, where its centre of mass is highest. Proved for "
                 "every top (book chapter 2, the proposition on the axis at rest, and chapter 6): at theta_dot = phi_dot = 0 equation (2.2) gives theta_ddot = "
                 "-mgR alpha sin(theta)/(I1 + mR^2((alpha - cos theta)^2 + sin^2 theta)) < 0, so the cusp is a "
                 "maximum of theta; the same argument gives dV/dtheta = mgR alpha sin(theta) > 0 there, so no "
                 "precession has phi_dot = 0. The sampled states agree."),
    Erratum("list-f-iii-sign", S4, "list f) (iii)", "loops", "sign of phi_dot at the turning latitudes",
            r"\dot\varphi > 0\ \text{at}\ \theta_2,\ \dot\varphi < 0\ \text{at}\ \theta_1",
            r"\operatorname{sign}(D)\,\dot\varphi > 0\ \text{at}\ \theta_2,\ \operatorname{sign}(D)\,\dot\varphi < 0\ \text{at}\ \theta_1",
            "claim fails", EXACT_SQRT, check_list_f_iii,
            note="Holds as printed for D > 0; for D < 0 the signs are reversed."),
    Erratum("list-f-iii-loops", S4, "list f) (iii)", "loops", "the turning circle of the loops",
            r"\text{loops when touching the latitude circle}\ \theta_1",
            r"\text{loops when touching the latitude circle}\ \theta_2",
            "claim fails", NUM, check_list_f_iii_loops,
            note="Loops sit where phi_dot runs against the net precession per period; for the rolling top "
                 "that is the lower circle theta_2, as for its cusps (book chapter 6)."),
    Erratum("atlas-surface-precessions", S4, "Fig. 3 discussion", "minimal surface",
            "the points of the minimal surface are precessions",
            r"(D, \lambda, E_{\min}(D, \lambda)):\ \theta = \theta_0 = \text{const}",
            None, "claim holds", NUM_SIM, check_atlas_surface_precessions),
    Erratum("atlas-lines-e-h", S4, "Fig. 3 discussion", "vertical rotations",
            "the vertical rotations as lines of the minimal surface",
            r"\theta_0 = 0,\ \pi:\ \text{points on the lines e and h of the minimal surface}",
            r"\theta_0 = 0:\ \text{every spin};\quad \theta_0 = \pi:\ \text{only for}\ "
            r"\omega_3^2 \ge \frac{4mgR\alpha\,(I_1 + mR^2(1+\alpha)^2)}{(I_3 + mR^2(1+\alpha))^2}",
            "claim fails", NUM, check_atlas_lines_e_h,
            note="A slower inverted spin is a maximum of V on its line: its energy V(pi) lies above the "
                 "minimal surface, and its triple is shared with the nutation that approaches theta = pi "
                 "asymptotically (book chapter 6; the threshold is derived in chapter 7). The corrected "
                 "threshold holds for tops whose minimal surface does not fold at theta = pi (gamma < "
                 "fold_gamma(alpha, I3/(mR^2)), every tippe top that can invert); for folded tops the inverted "
                 "spin joins the surface only at the Maxwell point lambda_M > lambda_c (book chapter 9)."),
    Erratum("atlas-above", S4, "Fig. 3 discussion", "above the surface",
            "generic points above the minimal surface are nutations a, b, c",
            r"E > E_{\min}(D, \lambda),\ (D, \lambda)\ \text{generic}:\ \text{waves, cusps or loops}",
            None, "claim holds", NUM, check_atlas_above,
            note="Not generic, and not in the paper's list: on the half-planes D = r lambda of the vertical "
                 "rotations above V(pole) the axis passes through the vertical (book chapter 6)."),
    Erratum("atlas-f-g", S4, "Fig. 3 discussion", "f and g",
            "spherical-pendulum type above D = 0, planar-pendulum type above D = lambda = 0",
            r"\text{f above the line}\ D = 0,\ \text{g above the point}\ D = \lambda = 0",
            None, "claim holds", NUM, check_atlas_f_g),
    Erratum("final-stationary", S5, "Final remarks", "stationary motions",
            "the stationary motions with a vertical reaction force",
            r"\boldsymbol F \parallel \hat z\ \text{only for the vertical spins and the tumbling motions}",
            None, "claim holds", NUM, check_final_stationary,
            note="Checked for the reaction force. Their stability: the rolling top's vertical spins in "
                 "book chapter 7, the sliding top's asymptotic states in chapter 8."),
)


def by_id(id: str) -> Erratum:
    r"""The record with identifier ``id``.

    Parameters
    ----------
    id : str
        The record's identifier (e.g. ``"list-b-g"``).

    Returns
    -------
    Erratum
        The record with identifier ``id``.

    Raises
    ------
    ValueError
        If no record has it.

    Examples
    --------
    >>> by_id("list-b-g").verdict
    'wrong'
    """
    for r in ERRATA:
        if r.id == id:
            return r
    raise ValueError(f"id: no erratum {id!r}")


def errata_only() -> tuple[Erratum, ...]:
    r"""The records whose verdict is 'wrong' or 'claim fails'.

    Returns
    -------
    tuple of Erratum
        The records whose verdict is ``"wrong"`` or ``"claim fails"``, in the order of :data:`ERRATA`.

    Examples
    --------
    >>> all(r.verdict in ("wrong", "claim fails") for r in errata_only())
    True
    """
    return tuple(r for r in ERRATA if r.is_erratum)


def check_all() -> dict[str, Evidence]:
    r"""Run every check; ``{id: Evidence}``.

    Returns
    -------
    dict of str to Evidence
        ``{id: record.check()}`` for every record (slow: about a minute).
    """
    return {r.id: r.check() for r in ERRATA}


def paper_equation_labels(path: Path | str | None = None) -> set[str]:
    r"""The ``\label`` names inside equation environments of the paper's source.

    Labels of figures are excluded (everything labelled inside ``equation``,
    ``gather``, ``align``, ``multline`` and ``subequations`` counts).

    Parameters
    ----------
    path : path-like, optional
        The LaTeX source (default :data:`PAPER_TEX`).

    Returns
    -------
    set of str
        The labels.

    Raises
    ------
    ValueError
        If the file does not exist.

    Examples
    --------
    >>> paper_equation_labels() == PAPER_EQUATION_LABELS
    True
    """
    path = Path(PAPER_TEX if path is None else path)
    if not path.is_file():
        raise ValueError(f"path: the paper's source {path} does not exist")
    text = path.read_text()
    out = set()
    envs = r"(equation|gather|align|multline|subequations)\*?"
    for m in re.finditer(r"\\begin\{" + envs + r"\}(.*?)\\end\{\1\*?\}", text, re.S):
        out |= set(re.findall(r"\\label\{([^}]*)\}", m.group(0)))
    return out
