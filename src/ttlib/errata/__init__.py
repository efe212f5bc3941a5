r"""Every displayed formula of the paper, checked: the errata list as data.

One :class:`Erratum` record per displayed formula (or computable claim) of
Glad, Petersson and Rauch-Wojciechowski, *Phase space of rolling solutions of
the tippe top*, SIGMA 3 (2007) 041.  Each record carries the formula as
printed, the corrected formula where it is wrong, the verdict, how it was
checked, and a ``check`` function that recomputes the evidence
(:class:`ttlib.errata.evaluation.Evidence`).

The package, one subject per module:

* :mod:`ttlib.errata.records` — the records, :data:`ERRATA`, and the look-ups;
* :mod:`ttlib.errata.evaluation` — exact states of the Kane derivation
  (:mod:`ttlib.kane`) and the comparison of a printed formula with a reference;
* :mod:`ttlib.errata.states` — helpers shared by the exact checks;
* :mod:`ttlib.errata.motion_checks` — exact checks of sections 1–3 of the paper;
* :mod:`ttlib.errata.separation_checks` — exact checks of section 4 and of the
  special motions (polynomial claims by exact sympy arithmetic);
* :mod:`ttlib.errata.lagrange_checks` — exact checks of the statements on the Lagrange top;
* :mod:`ttlib.errata.numeric_claims` — claims about the whole admissible set,
  decided numerically with :mod:`ttlib.atlas` and simulations.

Verdicts: ``"correct"``, ``"wrong"`` (a corrected form is given and agrees),
``"claim holds"``, ``"claim fails"`` (a corrected claim is given and holds).
"""
from .records import (  # noqa: F401 - the public API of ttlib.errata
    ERRATA, PAPER_EQUATION_LABELS, PAPER_TEX, VERDICTS, Erratum, by_id, check_all, errata_only,
    paper_equation_labels,
)
from .evaluation import Evidence  # noqa: F401

__all__ = ["Erratum", "VERDICTS", "ERRATA", "by_id", "check_all", "errata_only",
           "PAPER_TEX", "PAPER_EQUATION_LABELS", "paper_equation_labels", "Evidence"]
